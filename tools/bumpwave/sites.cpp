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

// A shipped scenario's site, in the file's order.
ordered_json site_of(const std::string& file) {
  std::ifstream in(file);
  std::stringstream content;
  content << in.rdbuf();
  if (!in) throw std::invalid_argument(file + ": cannot read the site");
  parse_json_refusing_duplicates(content.str(), file);
  return ordered_json::parse(content.str()).at("site");
}

}  // namespace

// The named sites are those of the shipped scenarios (defined once, there).
Site named_site(const std::string& name, const std::filesystem::path& source) {
  const std::filesystem::path scenarios = source / "tools/scenarios";
  if (name == "reference")
    return {site_of((scenarios / "reference.json").string()),
            "homogeneous half-space: c_s 200 m/s, nu 1/3, rho 1800 kg/m3, damping 2 %"};
  if (name == "layered")
    return {site_of((scenarios / "layered-reference.json").string()),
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
