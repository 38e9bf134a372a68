#include "sites.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/json_object.h"

namespace bumpwave::driver {
namespace {

using nlohmann::ordered_json;

// Numbers as jq writes them (the report's site lines were made with jq): shortest round trip.
std::string text(double value) {
  return fmt::format("{}", value);
}

std::string material(const ordered_json& m) {
  for (const char* key : {"cs", "nu", "rho", "damping"})
    if (!m.is_object() || !m.contains(key) || !m[key].is_number())
      throw std::invalid_argument("needs a number");
  return fmt::format("c_s {} m/s (nu {}, rho {}, damping {} %)", text(m["cs"]),
                     text(std::round(m["nu"].get<double>() * 1000) / 1000), text(m["rho"]),
                     text(std::round(m["damping"].get<double>() * 1000) / 10));
}

// The layered site: 3 m of slow ground over faster ground, each layer its own damping.
// (tools/scenarios/two-layer-site.json is another site: 2 m of 140 m/s over 260 m/s.)
constexpr const char* layered_site = R"({
  "layers": [{"thickness": 3, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.03}],
  "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0.02}})";

}  // namespace

Site named_site(const std::string& name, const std::filesystem::path& source) {
  if (name == "reference") {
    const std::string file = (source / "tools/scenarios/reference.json").string();
    std::ifstream in(file);
    std::stringstream content;
    content << in.rdbuf();
    if (!in) throw std::invalid_argument(file + ": cannot read the reference site");
    parse_json_refusing_duplicates(content.str(), file);
    const ordered_json scenario = ordered_json::parse(content.str());  // in the file's order
    return {scenario.at("site"),
            "homogeneous half-space: c_s 200 m/s, nu 1/3, rho 1800 kg/m3, damping 2 %"};
  }
  if (name == "layered")
    return {ordered_json::parse(layered_site),
            "3 m of c_s 150 m/s (nu 1/3, rho 1800, damping 3 %) over a half-space of c_s 250 "
            "m/s (nu 1/3, rho 1900, damping 2 %)"};
  throw std::invalid_argument(
      "--site must be reference or layered (or a scenario file's own site), got '" + name + "'");
}

std::string describe_site(const ordered_json& site, const std::string& file) {
  try {
    std::string layers;
    if (site.contains("layers"))
      for (const ordered_json& layer : site["layers"]) {
        if (!layer.is_object() || !layer.contains("thickness") || !layer["thickness"].is_number())
          throw std::invalid_argument("needs a number");
        layers += fmt::format("{}{} m of {}", layers.empty() ? "" : " over ",
                              text(layer["thickness"]), material(layer));
      }
    const std::string halfspace =
        "a half-space of " + material(site.contains("halfspace") ? site["halfspace"] : nullptr);
    return layers.empty() ? halfspace : layers + " over " + halfspace;
  } catch (const std::exception&) {
    throw std::invalid_argument(file + ": site: needs a halfspace with cs, nu, rho, damping");
  }
}

}  // namespace bumpwave::driver
