#include "study_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "gnuplot_png.h"
#include "io/atomic_output_file.h"
#include "io/csv_file.h"
#include "processes.h"

namespace bumpwave::driver {
namespace {

namespace fs = std::filesystem;

// A number as C's printf writes it (the tables' format is awk's and bash's printf).
std::string printf_text(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

struct Row {
  const StudyCase* of;
  std::string distance, ppv, ppv_z;  // as ppv.csv holds them
};

std::vector<Row> gather(const std::vector<StudyCase>& cases, const fs::path& out) {
  std::vector<Row> rows;
  for (const StudyCase& c : cases) {
    CsvReader in((out / c.name / "soil/ppv.csv").string(), "PPV file");
    std::size_t distance = 0, ppv = 0, ppv_z = 0;
    for (bool first = true; in.next(); first = false) {
      if (first)
        distance = in.column("distance_m"), ppv = in.column("ppv_m_s"),
        ppv_z = in.column("ppv_z_m_s");
      rows.push_back({&c, in.fields().at(distance), printf_text("%.4f", 1e3 * in.number(ppv)),
                      printf_text("%.4f", 1e3 * in.number(ppv_z))});
    }
  }
  return rows;
}

double value(const std::string& text) {
  return std::strtod(text.c_str(), nullptr);
}

void write_tables(const std::vector<StudyCase>& cases, const std::vector<Row>& rows,
                  const fs::path& out, long seconds) {
  AtomicOutputFile table((out / "ppv.csv").string()), summary((out / "summary.md").string());
  table.stream() << "scenario,shape,height_m,speed_kmh,distance_m,ppv_mm_s,ppv_z_mm_s\n";
  for (const Row& r : rows)
    table.stream() << fmt::format("{},{},{},{},{},{},{}\n", r.of->name, r.of->shape, r.of->height,
                                  r.of->speed, r.distance, r.ppv, r.ppv_z);
  std::vector<double> distances;
  for (const Row& r : rows) distances.push_back(value(r.distance));
  std::sort(distances.begin(), distances.end());
  distances.erase(std::unique(distances.begin(), distances.end()), distances.end());
  std::ostream& md = summary.stream();
  md << "# Sensitivity study\n\n"
     << "PPV [mm/s] (peak of the velocity vector) by scenario (shape, bump height [m], speed "
        "[km/h])\n"
     << fmt::format("and distance from the road [m]; {} s on {} cores.\n\n", seconds, cores());
  md << "| scenario |";
  for (const double d : distances) md << " " << printf_text("%g", d) << " m |";
  md << "\n|---|";
  for (std::size_t i = 0; i < distances.size(); ++i) md << "---|";
  md << "\n";
  for (const StudyCase& c : cases) {
    md << fmt::format("| {}, {} m, {} km/h |", c.shape, c.height, c.speed);
    for (const double d : distances)
      for (const Row& r : rows)
        if (r.of == &c && value(r.distance) == d)
          md << " " << printf_text("%.3f", value(r.ppv)) << " |";
    md << "\n";
  }
  md << "\n![PPV against distance](ppv_distance.png)\n";
  commit_together({&table, &summary});
}

void plot(const std::vector<StudyCase>& cases, const std::vector<Row>& rows, const fs::path& out) {
  std::string plots;
  std::vector<fs::path> data;
  for (const StudyCase& c : cases) {
    data.push_back(out / ("." + c.name + ".dat"));
    std::ofstream points(data.back());
    for (const Row& r : rows)
      if (r.of == &c) points << r.distance << " " << r.ppv << "\n";
    plots +=
        fmt::format("{}'{}' using 1:2 with linespoints lw 1.5 pt 7 title '{}, {} m, {} km/h'",
                    plots.empty() ? "" : ",", data.back().string(), c.shape, c.height, c.speed);
  }
  plot_png(out / "ppv_distance.png",
           fmt::format("set grid; set logscale xy; set key noenhanced\n"
                       "set title 'Peak particle velocity against distance from the road'\n"
                       "set xlabel 'distance [m]'; set ylabel 'PPV [mm/s]'\n"
                       "set xrange [1:*]\nplot {}\n",
                       plots),
           data);
}

}  // namespace

void write_summary(const std::vector<StudyCase>& cases, const fs::path& out, long seconds) {
  const std::vector<Row> rows = gather(cases, out);
  write_tables(cases, rows, out, seconds);
  plot(cases, rows, out);
}

}  // namespace bumpwave::driver
