#include "check.h"

#include <fmt/format.h>

#include <cstdlib>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "sites.h"
#include "soil_run_file.h"

namespace bumpwave::driver {
namespace {

const std::regex unsigned_number(R"([0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?)");
const std::regex signed_decimal(R"(-?[0-9]*\.?[0-9]+)");

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument(message);
}

// "--speed (or its field in my.json)" when a scenario file was read.
std::string named(const std::string& option, const PredictOptions& o, const std::string& field) {
  return o.scenario.empty() ? option : fmt::format("{} ({} in {})", option, field, o.scenario);
}

// LOW < VALUE <= HIGH, VALUE a plain number.
void within(const std::string& name, const std::string& value, const std::string& low,
            const std::string& high, const PredictOptions& o) {
  const double v = std::strtod(value.c_str(), nullptr);
  if (!std::regex_match(value, unsigned_number) || !(v > std::strtod(low.c_str(), nullptr)) ||
      !(v <= std::strtod(high.c_str(), nullptr)))
    fail(fmt::format("{} must be a number in ({}, {}], got '{}'", named(name, o, "or its field"),
                     low, high, value));
}

std::string join(const std::vector<std::string>& names, const char* separator) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : separator) + n;
  return list;
}

std::string bump_of(const PredictOptions& o) {
  if (!o.bump.empty()) return o.bump;
  if (o.shape == "trapezoid") return "trapezoid:height=" + o.height + ",length=1.7,ramp=0.4,at=3";
  if (o.shape == "halfsine" || o.shape == "arc" || o.shape == "cleat")
    return o.shape + ":height=" + o.height + ",length=1.7,at=3";
  fail("--shape must be trapezoid, halfsine, arc or cleat");
}

// The distances of "2, 4, 8, 16", each without its spaces.
std::vector<std::string> distances_of(const std::string& list) {
  std::vector<std::string> distances;
  std::stringstream in(list);
  for (std::string d; std::getline(in, d, ',');) {
    std::erase(d, ' ');
    distances.push_back(d);
  }
  return distances;
}

}  // namespace

Prediction check(const PredictOptions& o, const Programs& programs) {
  Prediction p;
  p.given = o;
  const std::vector<std::string> vehicles = built_vehicles(programs.source);
  if (std::find(vehicles.begin(), vehicles.end(), o.vehicle) == vehicles.end())
    fail(fmt::format("{} must be one of: {}, got '{}'",
                     named("--vehicle", o, "or the vehicle field"), join(vehicles, ", "),
                     o.vehicle));
  within("--speed", o.speed, "0", "250", o);
  within("--height", o.height, "0", "0.5", o);
  within("--fmax", o.fmax, "0", "200", o);
  within("--radius", o.radius, "0", "500", o);
  if (!o.duration.empty()) within("--duration", o.duration, "0", "60", o);
  if (!o.domain.empty() && o.domain != "box" && o.domain != "hemisphere")
    fail(fmt::format("{} must be box or hemisphere, got '{}'",
                     named("--domain", o, "or soil.domain"), o.domain));
  if (!o.centre.empty() && !std::regex_match(o.centre, signed_decimal))
    fail("--centre must be a number, got '" + o.centre + "'");
  if (!o.coarsening.empty()) {
    const double depth = std::strtod(o.coarsening.c_str(), nullptr);
    if (!std::regex_match(o.coarsening, unsigned_number) || !(depth >= 0) ||
        !(depth < std::strtod(o.radius.c_str(), nullptr) / 2))
      fail(fmt::format("{} must be a number in [0, R/2) m (0: no coarser cells), got '{}'",
                       named("--coarsening-depth", o, "or soil.coarsening_depth"), o.coarsening));
  }
  if (!o.receivers_x.empty() && !std::regex_match(o.receivers_x, signed_decimal))
    fail("--receivers-x must be a number, got '" + o.receivers_x + "'");
  if (o.receivers_json.is_null()) {  // (a scenario's receivers: soilfe's validator checks them)
    p.distances = distances_of(o.distances);
    if (p.distances.empty()) fail("--distances needs at least one distance");
    for (const std::string& d : p.distances) within("--distances (each)", d, "0", o.radius, o);
  }
  p.bump = bump_of(o);
  if (o.site == "scenario" && !o.site_json.is_null()) {
    p.site = o.site_json, p.site_text = o.site_text;
  } else {
    const Site site = named_site(o.site, programs.source);
    p.site = site.json, p.site_text = site.text;
  }
  const std::string stages[] = {"all", "vehicle", "soil", "report", "soil-run", "check"};
  if (std::find(std::begin(stages), std::end(stages), o.stage) == std::end(stages))
    fail("--stage must be all, vehicle, soil, report, soil-run or check, got '" + o.stage + "'");
  check_soil_run(p);
  return p;
}

}  // namespace bumpwave::driver
