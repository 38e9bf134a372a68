#include "vehicle_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/csv_file.h"
#include "io/json_object.h"

namespace bumpwave::driver {

SoilWindow soil_window(const std::string& loads_csv) {
  CsvReader in(loads_csv, "load file");
  std::map<std::string, double> start;  // each tyre's first load
  double last_unsettled = 0, end = 0;
  std::size_t t = 0, wheel = 0, fz = 0;
  for (bool first = true; in.next(); first = false) {
    if (first) t = in.column("t"), wheel = in.column("wheel"), fz = in.column("fz");
    const double f = in.number(fz);
    const double f0 = start.try_emplace(in.fields().at(wheel), f).first->second;
    if (std::abs(f - f0) > 0.05 * f0) last_unsettled = in.number(t);
    end = in.number(t);
  }
  return {std::min(std::max(last_unsettled + 0.5, 1.5), end), end};
}

std::string window_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", seconds);
  return text;
}

std::string window_text(const SoilWindow& w) {
  const std::string text = window_text(w.settled);
  // Where the loads have not settled by the file's end, the window is the file: rounded up it
  // would outlast the loads (soilfe refuses that), so rounded down.
  return std::stod(text) <= w.file_end ? text : window_text(std::floor(w.file_end * 100) / 100);
}

std::string settled_window(const std::string& loads_csv) {
  return window_text(soil_window(loads_csv));
}

std::optional<double> placed_middle(const std::string& record_json) {
  std::ifstream in(record_json);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(record_json + ": cannot read the vehicle's record");
  const nlohmann::json record = parse_json_refusing_duplicates(text.str(), record_json);
  const nlohmann::json road = record.value("road", nlohmann::json::object());
  if (!road.contains("placed_from_m") || !road.contains("placed_to_m")) return {};
  return (road.at("placed_from_m").get<double>() + road.at("placed_to_m").get<double>()) / 2;
}

}  // namespace bumpwave::driver
