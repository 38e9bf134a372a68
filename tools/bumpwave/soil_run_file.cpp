#include "soil_run_file.h"

#include <cstdlib>

#include "setup/run_description.h"

namespace bumpwave::driver {
namespace {

using nlohmann::ordered_json;

std::string inline_text(const ordered_json& j) {
  std::string text;
  if (j.is_object()) {
    for (const auto& [key, value] : j.items())
      text += (text.empty() ? "" : ", ") + ordered_json(key).dump() + ": " + inline_text(value);
    return "{" + text + "}";
  }
  if (j.is_array()) {
    for (const auto& value : j) text += (text.empty() ? "" : ", ") + inline_text(value);
    return "[" + text + "]";
  }
  return j.dump();
}

}  // namespace

ordered_json number_json(const std::string& text) {
  const ordered_json j = ordered_json::parse(text, nullptr, false);
  return j.is_number() ? j : ordered_json(std::strtod(text.c_str(), nullptr));
}

ordered_json soil_run(const Prediction& p, const ordered_json& load, const std::string& duration,
                      std::optional<double> placed_middle) {
  const PredictOptions& o = p.given;
  ordered_json domain = {{"radius", number_json(o.radius)}};
  if (!o.domain.empty()) domain["shape"] = o.domain;
  if (!o.centre.empty()) domain["centre"] = {number_json(o.centre), 0};
  ordered_json resolution = {{"fmax", number_json(o.fmax)}};
  if (!o.coarsening.empty()) resolution["coarsening_depth"] = number_json(o.coarsening);
  ordered_json receivers = o.receivers_json;
  if (receivers.is_null()) {
    ordered_json distances = ordered_json::array();
    for (const std::string& d : p.distances) distances.push_back(number_json(d));
    const ordered_json x = !o.receivers_x.empty() ? number_json(o.receivers_x)
                                                  : ordered_json(placed_middle.value_or(3.85));
    receivers = {{"line", {{"x", x}, {"distances", distances}}}};
  }
  return {{"site", p.site},
          {"domain", domain},
          {"resolution", resolution},
          {"time", {{"duration", number_json(duration)}}},
          {"load", load},
          {"receivers", receivers}};
}

std::string run_file_text(const ordered_json& run) {
  std::string text;
  for (const auto& [key, value] : run.items())
    text +=
        (text.empty() ? "{\n  " : ",\n  ") + ordered_json(key).dump() + ": " + inline_text(value);
  return text + "\n}\n";
}

void check_soil_run(const Prediction& p) {
  const std::string duration = p.given.duration.empty() ? "1.5" : p.given.duration;
  const ordered_json run = soil_run(p, {{"file", "../loads.csv"}}, duration);
  const std::string file = p.given.scenario.empty() ? "the soil run" : p.given.scenario;
  soil::parse_run_description(run_file_text(run), file);
}

}  // namespace bumpwave::driver
