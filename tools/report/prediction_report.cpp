// Writes the prediction's short report (Markdown): what was run (from the load file's
// header), the axle loads, and per receiver the PPV with its dominant frequency, assessed
// against DIN 4150-3, BS 7385-2 and BS 5228-2 (vibration_criteria.h).
// Usage: prediction_report --loads LOADS.csv --axles AXLE_LOADS.csv --soil SOIL_DIR
//        --site TEXT --out REPORT.md
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "atomic_output_file.h"
#include "vibration_criteria.h"

namespace {

using Row = std::vector<double>;

// A CSV file's numeric rows after its header (comment lines skipped).
std::vector<Row> read_table(const std::string& path, std::string* header = nullptr) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  std::vector<Row> rows;
  std::string line;
  bool seen_header = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    if (!seen_header) {
      seen_header = true;
      if (header) *header = line;
      continue;
    }
    Row row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      try {
        row.push_back(std::stod(cell));
      } catch (const std::exception&) {
        row.push_back(0);  // a name column
      }
    }
    rows.push_back(row);
  }
  if (rows.empty()) throw std::invalid_argument(path + ": no rows");
  return rows;
}

std::vector<std::string> comment_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line) && line.starts_with("#")) lines.push_back(line.substr(2));
  return lines;
}

// The frequency (>= 1 Hz) of the largest amplitude in the receiver's spectrum of component c
// (1 = x, 2 = y, 3 = z in spectra.csv's columns after the frequency).
double dominant_frequency(const std::vector<Row>& spectra, int receiver, int component) {
  double best = -1, frequency = 0;
  for (const Row& r : spectra)
    if (static_cast<int>(r[0]) == receiver && r[1] >= 1 && r[1 + component] > best)
      best = r[1 + component], frequency = r[1];
  return frequency;
}

void write_axles(std::ostream& out, const std::string& path) {
  std::string header;
  const auto rows = read_table(path, &header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  out << "## Axle loads\n\n| axle | static [kN] | peak [kN] | minimum [kN] | peak / static |\n"
         "|---|---|---|---|---|\n";
  for (std::size_t c = 1; c < names.size(); ++c) {
    double peak = rows[0][c], low = rows[0][c];
    for (const Row& r : rows) peak = std::max(peak, r[c]), low = std::min(low, r[c]);
    out << fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {:.2f} |\n",
                       names[c].substr(0, names[c].find("_kN")), rows[0][c], peak, low,
                       peak / rows[0][c]);
  }
  out << "\n![axle loads](axle_loads.png)\n![axle load spectra](axle_spectra.png)\n\n";
}

// The soil model as soilfe reported it (its log beside the results), verbatim.
void write_soil_model(std::ostream& out, const std::string& soil) {
  std::ifstream log(soil + "/soilfe.log");
  if (!log) return;
  out << "## Soil model\n\n```\n";
  for (std::string line; std::getline(log, line);)
    if (!line.starts_with("wrote")) out << line << "\n";
  out << "```\n\n";
}

void write_ppv(std::ostream& out, const std::string& soil) {
  const auto ppv = read_table(soil + "/ppv.csv");
  const auto spectra = read_table(soil + "/spectra.csv");
  out << "## Peak particle velocity\n\n"
         "| distance [m] | PPV x [mm/s] | PPV y [mm/s] | PPV z [mm/s] | PPV [mm/s] | dominant "
         "f [Hz] |\n|---|---|---|---|---|---|\n";
  struct Assessed {
    double distance, ppv, frequency;
  };
  std::vector<Assessed> assessed;
  for (const Row& r : ppv) {
    // The dominant frequency of the component with the largest peak.
    const int c = static_cast<int>(std::max_element(r.begin() + 4, r.begin() + 7) - r.begin()) - 3;
    const double f = dominant_frequency(spectra, static_cast<int>(r[0]), c);
    out << fmt::format("| {:.1f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.1f} |\n", r[3],
                       1e3 * r[4], 1e3 * r[5], 1e3 * r[6], 1e3 * r[7], f);
    assessed.push_back({r[3], 1e3 * r[7], f});
  }
  out << "\n![PPV against distance](soil/ppv_distance.png)\n"
         "![velocity history](soil/velocity_history.png)\n"
         "![velocity spectrum](soil/velocity_spectrum.png)\n\n"
         "## Assessment\n\nGuide values at each receiver's dominant frequency, and the share of "
         "each that the PPV uses.\n\n"
         "| distance [m] | PPV [mm/s] | f [Hz] | DIN 4150-3 line 1 | line 2 (dwellings) | line 3 "
         "(sensitive) | BS 7385-2 line 2 | BS 5228-2 (people) |\n"
         "|---|---|---|---|---|---|---|---|\n";
  auto share = [](double ppv, double limit) {
    return fmt::format("{:.1f} mm/s ({:.0f} %)", limit, 100 * ppv / limit);
  };
  for (const Assessed& a : assessed)
    out << fmt::format(
        "| {:.1f} | {:.3f} | {:.1f} | {} | {} | {} | {}{} | {} |\n", a.distance, a.ppv, a.frequency,
        share(a.ppv, report::din4150_guide_value(1, a.frequency)),
        share(a.ppv, report::din4150_guide_value(2, a.frequency)),
        share(a.ppv, report::din4150_guide_value(3, a.frequency)),
        share(a.ppv, report::bs7385_guide_value(2, a.frequency)),
        a.frequency < 4 ? " (below 4 Hz: 4 Hz value)" : "", report::bs5228_perception(a.ppv));
  out << "\nDIN 4150-3 and BS 7385-2 values apply to the foundation of a building; these are "
         "free-field predictions, without the building's own response.\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string loads, axles, soil, site, out_path;
  CLI::App app{"prediction_report: the prediction's Markdown report with its assessment"};
  app.set_version_flag("--version", "prediction_report (Bumpwave " BUMPWAVE_VERSION ")");
  app.add_option("--loads", loads, "the vehicle's load file")->required();
  app.add_option("--axles", axles, "axle loads (tools/plots/axle-loads' axle_loads.csv)")
      ->required();
  app.add_option("--soil", soil, "soilfe's output directory")->required();
  app.add_option("--site", site, "a line describing the site")->required();
  app.add_option("--out", out_path, "report file (Markdown)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    bumpwave::AtomicOutputFile file(out_path);
    std::ostream& out = file.stream();
    out << "# Bumpwave prediction\n\n## Run\n\n";
    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    out << "- report: Bumpwave " BUMPWAVE_VERSION ", " << date << "\n";
    for (const std::string& line : comment_lines(loads))
      if (!line.starts_with("units") && !line.starts_with("bumpwave") &&
          !line.starts_with("written by"))
        out << "- " << line << "\n";
    out << "- site: " << site << "\n\n";
    write_axles(out, axles);
    write_soil_model(out, soil);
    write_ppv(out, soil);
    file.commit();
    std::cout << "prediction_report: wrote " << out_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "prediction_report: error: " << e.what() << "\n";
    return 1;
  }
}
