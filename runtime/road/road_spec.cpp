#include "road/road_spec.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "parameter_overrides.h"
#include "road/iso8608_roughness.h"
#include "road/measured_profile.h"
#include "road/profile_shapes.h"

namespace bumpwave {
namespace {

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == by) parts.push_back(s.substr(start, i - start)), start = i + 1;
  return parts;
}

class Fields {
 public:
  Fields(const std::string& kind, const std::string& text, const std::set<std::string>& allowed)
      : kind_(kind) {
    if (text.empty()) return;
    for (const std::string& field : split(text, ',')) {
      const auto equals = field.find('=');
      const std::string key = field.substr(0, equals);
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw std::invalid_argument(
            fmt::format("road '{}': unknown field '{}' (expected {})", kind, key, list));
      }
      if (equals == std::string::npos)
        throw std::invalid_argument(fmt::format("road '{}': field '{}' needs a value", kind, key));
      if (!values_.emplace(key, field.substr(equals + 1)).second)
        throw std::invalid_argument(fmt::format("road '{}': field '{}' given twice", kind, key));
    }
  }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string text(const std::string& key) const {
    if (!has(key))
      throw std::invalid_argument(fmt::format("road '{}': missing field '{}'", kind_, key));
    return values_.at(key);
  }
  double number(const std::string& key) const {
    return parse_number(text(key), fmt::format("road '{}': field '{}'", kind_, key));
  }
  double number(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  // A bump's or pothole's height: within +-0.5 m (a tyre's radius; speed bumps are < 0.15 m).
  double height(const std::string& key = "height") const {
    const double h = number(key);
    if (!(std::abs(h) <= 0.5))
      throw std::invalid_argument(fmt::format(
          "road '{}': {} must lie within -0.5 to 0.5 m (about a tyre's radius), got {} m", kind_,
          key, h));
    return h;
  }
  // A whole number in [0, 2^32 - 1], or the fallback.
  unsigned seed(const std::string& key, unsigned fallback) const {
    if (!has(key)) return fallback;
    const double v = number(key);
    if (!(v >= 0 && v <= 4294967295.0 && v == std::floor(v)))
      throw std::invalid_argument(
          fmt::format("road '{}': {} must be a whole number from 0 to 4294967295, got {}", kind_,
                      key, text(key)));
    return static_cast<unsigned>(v);
  }
  double length(const std::string& key) const {
    const double v = number(key);
    if (!(v > 0))
      throw std::invalid_argument(
          fmt::format("road '{}': {} must be positive, got {}", kind_, key, v));
    return v;
  }

 private:
  std::string kind_;
  std::map<std::string, std::string> values_;
};

// width=W[,y=Y][,side=S]: the shape becomes a lateral one, off the tracks' full-width part.
void limit_across(const std::string& kind, const Fields& f, RoadSpec& r) {
  if (!f.has("width")) {
    if (f.has("y") || f.has("side"))
      throw std::invalid_argument(
          fmt::format("road '{}': y and side limit a shape across the road: give its width", kind));
    return;
  }
  LateralShape s{r.profile, f.number("y", 0.0), f.length("width"), f.number("side", 0.0)};
  if (!(s.side >= 0 && 2 * s.side <= s.width))
    throw std::invalid_argument(
        fmt::format("road '{}': side must lie within 0 to half the width ({} m), got {} m", kind,
                    s.width / 2, s.side));
  if (!(std::abs(s.centre) <= 10))
    throw std::invalid_argument(
        fmt::format("road '{}': y must lie within -10 to 10 m, got {} m", kind, s.centre));
  r.lateral.push_back(s);
  r.profile = std::make_shared<FlatRoad>();
}

RoadSpec part(const std::string& text, double default_start) {
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw std::invalid_argument("road: empty profile (expected e.g. trapezoid:height=0.054,...)");
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon),
                    rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  RoadSpec r;
  r.text = text;
  if (kind == "flat") {
    Fields f(kind, rest, {});
    r.profile = std::make_shared<FlatRoad>();
    return r;
  }
  const std::set<std::string> across = {"width", "y", "side"};
  auto with_across = [&](std::set<std::string> fields) {
    fields.insert(across.begin(), across.end());
    return fields;
  };
  if (kind == "trapezoid") {
    const Fields f(
        kind, rest,
        with_across({"height", "length", "ramp", "ramp_up", "ramp_down", "plateau", "at"}));
    const double h = f.height(), at = f.number("at", default_start);
    const double up = f.has("ramp_up") ? f.length("ramp_up") : f.length("ramp");
    const double down = f.has("ramp_down") ? f.length("ramp_down") : f.length("ramp");
    const double plateau = f.has("plateau") ? f.number("plateau") : f.length("length") - up - down;
    if (plateau < 0)
      throw std::invalid_argument(
          fmt::format("road 'trapezoid': the ramps ({} m) are longer than the bump", up + down));
    r.profile = std::make_shared<TrapezoidBump>(at, h, up, plateau, down);
    r.start = at, r.end = at + up + plateau + down;
    limit_across(kind, f, r);
  } else if (kind == "halfsine" || kind == "arc" || kind == "cleat") {
    const Fields f(kind, rest, with_across({"height", "length", "at"}));
    const double h = f.height(), l = f.length("length"), at = f.number("at", default_start);
    if (kind == "arc" && !(std::abs(h) <= 0.5 * l))
      throw std::invalid_argument(fmt::format(
          "road 'arc': the height ({} m) exceeds half the chord ({} m): no circular arc", h, l));
    if (kind == "halfsine") r.profile = std::make_shared<HalfSineBump>(at, h, l);
    if (kind == "arc") r.profile = std::make_shared<CircularHump>(at, h, l);
    if (kind == "cleat") r.profile = std::make_shared<StepOrCleat>(at, h, l);
    r.start = at, r.end = at + l;
    limit_across(kind, f, r);
  } else if (kind == "step") {
    const Fields f(kind, rest, with_across({"height", "at"}));
    const double at = f.number("at", default_start);
    r.profile = std::make_shared<StepOrCleat>(at, f.height(), 0.0);
    r.start = at, r.end = at;
    limit_across(kind, f, r);
  } else if (kind == "profile") {
    const Fields f(kind, rest, {"file", "at"});
    auto p = std::make_shared<MeasuredProfile>(
        MeasuredProfile::from_file(f.text("file"), f.number("at", default_start)));
    r.profile = p;
    r.start = p->first(), r.end = p->last();
  } else if (kind == "iso8608") {
    const Fields f(kind, rest, {"class", "seed", "at", "length"});
    const std::string c = f.text("class");
    if (c.size() != 1)
      throw std::invalid_argument("road 'iso8608': class must be one of A, B, C, D, E");
    const double at = f.number("at", default_start),
                 l = f.has("length") ? f.length("length") : 100.0;
    r.profile = std::make_shared<Iso8608Roughness>(c[0], f.seed("seed", 1), at, at + l);
    r.start = at, r.end = at + l;
  } else {
    throw std::invalid_argument(
        fmt::format("road: unknown profile kind '{}' (expected trapezoid, halfsine, arc, step, "
                    "cleat, profile, iso8608, flat)",
                    kind));
  }
  return r;
}

}  // namespace

RoadSpec parse_road(const std::string& text, double default_start) {
  const std::vector<std::string> parts = split(text, '+');
  if (parts.size() == 1) return part(parts[0], default_start);
  auto sum = std::make_shared<ProfileSum>();
  RoadSpec total;
  total.text = text;
  bool first = true;
  for (const std::string& p : parts) {
    RoadSpec r = part(p, default_start);
    sum->add(r.profile);
    total.lateral.insert(total.lateral.end(), r.lateral.begin(), r.lateral.end());
    if (r.start == r.end) continue;
    total.start = first ? r.start : std::min(total.start, r.start);
    total.end = first ? r.end : std::max(total.end, r.end);
    first = false;
  }
  total.profile = sum;
  return total;
}

}  // namespace bumpwave
