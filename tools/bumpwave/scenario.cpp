#include "scenario.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/json_object.h"
#include "sites.h"

namespace bumpwave::driver {
namespace {

using nlohmann::ordered_json;

// The file parsed twice: once refusing a key given twice, once keeping its order (the site
// and receivers go on to the soil run file as written).
ordered_json parse(const std::string& file) {
  if (!std::filesystem::is_regular_file(file))
    throw std::invalid_argument(file + ": no such scenario file");
  std::ifstream in(file);
  std::stringstream content;
  content << in.rdbuf();
  parse_json_refusing_duplicates(content.str(), file);
  const ordered_json j = ordered_json::parse(content.str());
  if (!j.is_object()) throw std::invalid_argument(file + ": must be a JSON object");
  return j;
}

// A number field as text, written as jq writes it (shortest round trip); empty when absent.
std::string number(const JsonObject& o, const std::string& key) {
  if (!o.has(key)) return "";
  const auto& v = o.at(key);
  if (!v.is_number()) o.fail(key, "must be a number, got " + v.dump());
  return v.is_number_float() ? fmt::format("{}", v.get<double>()) : v.dump();
}

std::string text(const JsonObject& o, const std::string& key) {
  return o.has(key) ? o.text(key) : "";
}

void set_if_given(std::string& option, const std::string& value) {
  if (!value.empty()) option = value;
}

}  // namespace

void read_scenario(PredictOptions& o, const std::string& file) {
  const ordered_json ordered = parse(file);
  const nlohmann::json j = parse_json_refusing_duplicates(ordered.dump(), file);
  o.scenario = file;
  const JsonObject root(j, "", file,
                        {"vehicle", "speed_kmh", "road", "site", "receivers", "soil", "description",
                         "study", "traffic"});
  set_if_given(o.vehicle, text(root, "vehicle"));
  set_if_given(o.speed, number(root, "speed_kmh"));
  if (root.has("road")) {
    const JsonObject road = root.object("road", {"bump", "shape", "height", "receivers_x"});
    set_if_given(o.bump, text(road, "bump"));
    set_if_given(o.shape, text(road, "shape"));
    set_if_given(o.height, number(road, "height"));
    set_if_given(o.receivers_x, number(road, "receivers_x"));
  }
  if (root.has("soil")) {
    const JsonObject soil = root.object("soil", {"fmax", "radius", "domain", "duration", "centre",
                                                 "coarsening_depth", "without_features"});
    set_if_given(o.fmax, number(soil, "fmax"));
    set_if_given(o.radius, number(soil, "radius"));
    set_if_given(o.domain, text(soil, "domain"));
    set_if_given(o.duration, number(soil, "duration"));
    set_if_given(o.centre, number(soil, "centre"));
    set_if_given(o.coarsening, number(soil, "coarsening_depth"));
    if (soil.has("without_features")) {
      if (!soil.at("without_features").is_boolean())
        soil.fail("without_features", "must be true or false");
      o.without_features = soil.at("without_features").get<bool>();
    }
  }
  if (o.without_features && !(root.has("site") && ordered["site"].contains("features") &&
                              !ordered["site"]["features"].empty()))
    root.fail("soil",
              "without_features compares a site with features to one without: give site.features");
  // The site and the receivers in soilfe's own format, checked by soilfe's validators (check.h).
  if (root.has("site")) {
    if (!ordered["site"].is_object()) root.fail("site", "must be an object (layers, halfspace)");
    o.site = "scenario";
    o.site_json = ordered["site"];
    o.site_text = describe_site(o.site_json, file);
  }
  if (root.has("receivers")) o.receivers_json = ordered["receivers"];
}

StudyAxes read_study_axes(const std::string& file) {
  const nlohmann::json j = parse_json_refusing_duplicates(parse(file).dump(), file);
  StudyAxes axes;
  if (!j.contains("study")) return axes;
  const JsonObject study(j.at("study"), "study", file, {"shapes", "heights", "speeds"});
  auto axis = [&](const std::string& key) {
    std::string list;
    if (!study.has(key)) return list;
    if (!study.at(key).is_array()) study.fail(key, "must be a list");
    for (const auto& v : study.at(key)) {
      if (!list.empty()) list += ' ';
      list += v.is_string()         ? v.get<std::string>()
              : v.is_number_float() ? fmt::format("{}", v.get<double>())
                                    : v.dump();
    }
    return list;
  };
  axes.shapes = axis("shapes"), axes.heights = axis("heights"), axes.speeds = axis("speeds");
  return axes;
}

}  // namespace bumpwave::driver
