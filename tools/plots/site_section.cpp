// Reads a soilfe run's record (run_record.json) and its PPV file and writes, for plotting, the
// site's cross-section across the road (y, z up): the surface (an embankment's or cutting's
// trapezoid, else flat), the layers' interfaces, the features (blocks, trenches, pavement
// strips) as outlines, and the receivers on the surface with their distances.
// Usage: site_section RUN_RECORD.json PPV.csv PREFIX  (writes PREFIX.surface, PREFIX.lines,
// PREFIX.receivers and PREFIX.range: "y_min y_max z_min z_max")
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/csv_file.h"

namespace {

using nlohmann::json;

struct Shape {  // the record's mesh.topography (null: flat)
  bool embankment = false, flat = true;
  double height = 0, half_top = 0, half_foot = 0, centre = 0;

  double surface(double y) const {
    if (flat) return 0;
    const double r = std::abs(y - centre), z = embankment ? height : -height;
    if (r <= half_top) return z;
    return r >= half_foot ? 0 : z * (half_foot - r) / (half_foot - half_top);
  }
};

Shape shape_of(const json& mesh) {
  Shape s;
  const json t = mesh.value("topography", json());
  if (!t.is_object()) return s;
  s.flat = false;
  s.embankment = t.at("kind") == "embankment";
  s.height = t.at(s.embankment ? "height_m" : "depth_m").get<double>();
  s.half_top = 0.5 * t.at(s.embankment ? "crest_width_m" : "bottom_width_m").get<double>();
  s.half_foot = t.at("foot_half_width_m").get<double>();
  s.centre = t.at("centre_y_m").get<double>();
  return s;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: site_section RUN_RECORD.json PPV.csv PREFIX\n";
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw std::runtime_error(std::string(argv[1]) + ": cannot open");
    const json record = json::parse(in);
    const json& mesh = record.at("mesh");
    const Shape shape = shape_of(mesh);
    const bumpwave::CsvTable ppv = bumpwave::read_csv_table(argv[2]);
    const std::vector<double> ys = ppv.numbers("y_m"), distances = ppv.numbers("distance_m");
    // Across the receivers and the ground shaped, a margin each side; down past the features.
    double lo = std::min(-2.0, shape.centre - shape.half_foot - 2), hi = -lo, deepest = 4;
    for (double y : ys) lo = std::min(lo, y - 2), hi = std::max(hi, y + 2);
    std::string lines;
    for (const auto& f : mesh.value("features", json::array())) {
      const double y0 = f.at("y_m")[0], y1 = f.at("y_m")[1], d0 = f.at("depth_m")[0],
                   d1 = f.at("depth_m")[1];
      lines += fmt::format("{} {}\n{} {}\n{} {}\n{} {}\n{} {}\n\n", y0, -d0, y1, -d0, y1, -d1, y0,
                           -d1, y0, -d0);
      deepest = std::max(deepest, d1 + 2);
    }
    // Interfaces at the receivers' x (the first's): a dipping one's depth varies along y.
    const double x = ppv.numbers("x_m").front();
    double top = 0;
    for (const auto& l : record.at("site").at("layers")) {
      top += l.at("thickness_m").get<double>();
      double gx = 0, gy = 0;
      if (l.contains("bottom_gradient")) gx = l["bottom_gradient"][0], gy = l["bottom_gradient"][1];
      lines += fmt::format("{} {}\n{} {}\n\n", lo, -(top + gx * x + gy * lo), hi,
                           -(top + gx * x + gy * hi));
    }
    deepest = std::max(deepest, std::min(top + 3, 30.0));
    if (!shape.flat) deepest = std::max(deepest, 3 * shape.height);
    std::string surface;
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      const double y = lo + (hi - lo) * i / n;
      surface += fmt::format("{} {}\n", y, shape.surface(y));
    }
    std::string receivers;
    for (std::size_t k = 0; k < ys.size(); ++k)
      receivers += fmt::format("{} {} \"{:g} m\"\n", ys[k], shape.surface(ys[k]), distances[k]);
    const std::string prefix = argv[3];
    write(prefix + ".surface", surface);
    write(prefix + ".lines", lines.empty() ? "nan nan\n" : lines);
    write(prefix + ".receivers", receivers);
    write(prefix + ".range", fmt::format("{} {} {} {}\n", lo, hi, -deepest,
                                         std::max(1.0, 1.5 * std::max(0.0, shape.height))));
  } catch (const std::exception& e) {
    std::cerr << "site_section: " << e.what() << "\n";
    return 1;
  }
}
