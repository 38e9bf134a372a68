#include "traffic_population.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "io/json_object.h"

namespace bumpwave::driver {
namespace {

using nlohmann::json;

// mt19937_64's output is fixed by the standard, its distributions are not: these are ours.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : random_(seed) {}
  double uniform() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {  // Box-Muller, one of the pair
    const double u = 1 - uniform(), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }
  // An index drawn with probability share / sum of shares.
  template <class Item>
  const Item& pick(const std::vector<Item>& items) {
    double total = 0;
    for (const Item& i : items) total += i.share;
    double u = uniform() * total;
    for (const Item& i : items)
      if ((u -= i.share) < 0) return i;
    return items.back();
  }

 private:
  std::mt19937_64 random_;
};

double share_of(const JsonObject& o) {
  return o.has("share") ? o.positive("share") : 1.0;
}

SpeedDistribution speed_of(const JsonObject& v) {
  const JsonObject s = v.object("speed_kmh", {"min", "max", "mean", "sd"});
  SpeedDistribution d{s.positive("min"), s.positive("max"), {}, {}};
  if (d.max > 250) s.fail("max", fmt::format("must be at most 250 km/h (got {})", d.max));
  if (d.max < d.min) s.fail("max", fmt::format("must be at least min ({} km/h)", d.min));
  if (s.has("mean") != s.has("sd")) s.fail(s.has("mean") ? "sd" : "mean", "missing (give both)");
  if (s.has("mean")) {
    d.mean = s.number("mean"), d.sd = s.positive("sd");
    if (*d.mean < d.min || *d.mean > d.max) s.fail("mean", "must lie within [min, max]");
    // Cut to [min, max] by drawing again: the share kept must not be tiny.
    if (*d.sd > 10 * (d.max - d.min) && d.max > d.min)
      s.fail("sd", "is more than 10 times max - min: give a uniform spread (no mean, no sd)");
  }
  return d;
}

std::vector<VehicleShare> vehicles_of(const JsonObject& t, const std::string& file,
                                      const std::vector<std::string>& known) {
  if (!t.has("vehicles") || !t.at("vehicles").is_array() || t.at("vehicles").empty())
    t.fail("vehicles", "must be a list of at least one {vehicle, share, speed_kmh}");
  std::vector<VehicleShare> all;
  for (std::size_t i = 0; i < t.at("vehicles").size(); ++i) {
    const JsonObject v(t.at("vehicles")[i], fmt::format("{}.vehicles[{}]", t.path(), i), file,
                       {"vehicle", "share", "speed_kmh"});
    VehicleShare s{v.text("vehicle"), share_of(v), speed_of(v)};
    if (std::find(known.begin(), known.end(), s.vehicle) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      v.fail("vehicle", fmt::format("must be one of: {}, got '{}'", list, s.vehicle));
    }
    all.push_back(s);
  }
  return all;
}

std::vector<BumpShare> bumps_of(const JsonObject& t, const std::string& file,
                                const std::string& default_bump) {
  if (!t.has("bumps")) return {{"bump", default_bump, 1}};
  if (!t.at("bumps").is_array() || t.at("bumps").empty())
    t.fail("bumps", "must be a list of at least one {name, bump, share}");
  std::vector<BumpShare> all;
  for (std::size_t i = 0; i < t.at("bumps").size(); ++i) {
    const JsonObject b(t.at("bumps")[i], fmt::format("{}.bumps[{}]", t.path(), i), file,
                       {"name", "bump", "share"});
    BumpShare s{b.has("name") ? b.text("name") : fmt::format("bump{}", i + 1), b.text("bump"),
                share_of(b)};
    if (!std::all_of(s.name.begin(), s.name.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '-';
        }))
      b.fail("name",
             "must be letters, digits and '-' only (it names folders), got '" + s.name + "'");
    for (const BumpShare& earlier : all)
      if (earlier.name == s.name) b.fail("name", "is given twice: '" + s.name + "'");
    all.push_back(s);
  }
  return all;
}

std::vector<RoughnessShare> roughness_of(const JsonObject& t, const std::string& file) {
  if (!t.has("roughness")) return {};
  if (!t.at("roughness").is_array()) t.fail("roughness", "must be a list of {class, seeds, share}");
  std::vector<RoughnessShare> all;
  for (std::size_t i = 0; i < t.at("roughness").size(); ++i) {
    const JsonObject r(t.at("roughness")[i], fmt::format("{}.roughness[{}]", t.path(), i), file,
                       {"class", "seeds", "share"});
    const std::string c = r.text("class");
    RoughnessShare s{c == "smooth" ? '\0' : c.empty() ? '?' : c[0], {}, share_of(r)};
    if (c != "smooth" && (c.size() != 1 || c[0] < 'A' || c[0] > 'E'))
      r.fail("class", "must be one of A, B, C, D, E or smooth, got '" + c + "'");
    if (r.has("seeds")) {
      if (!r.at("seeds").is_array() || r.at("seeds").empty())
        r.fail("seeds", "must be a list of whole numbers");
      for (const json& seed : r.at("seeds")) {
        if (!seed.is_number_unsigned() || seed.get<std::uint64_t>() > 4294967295u)
          r.fail("seeds", "must be whole numbers from 0 to 4294967295, got " + seed.dump());
        s.seeds.push_back(seed.get<unsigned>());
      }
    }
    if (s.seeds.empty()) s.seeds.push_back(1);
    all.push_back(s);
  }
  return all;
}

double count_of(const JsonObject& t, const std::string& key) {
  if (!t.has(key)) return 0;
  const JsonObject period = t.object(key, {"passages"});
  const double n = period.number("passages");
  if (n < 0) period.fail("passages", "must not be negative");
  return n;
}

}  // namespace

Population read_population(const std::string& file, const std::string& default_bump,
                           const std::vector<std::string>& known_vehicles) {
  std::ifstream in(file);
  std::stringstream content;
  content << in.rdbuf();
  const json root = parse_json_refusing_duplicates(content.str(), file);
  if (!root.is_object() || !root.contains("traffic"))
    throw std::invalid_argument(file +
                                ": traffic: missing (the population: docs/traffic-format.md)");
  const JsonObject t(root.at("traffic"), "traffic", file,
                     {"vehicles", "bumps", "roughness", "rough_from", "rough_length", "passages",
                      "seed", "day", "night"});
  Population p;
  p.vehicles = vehicles_of(t, file, known_vehicles);
  p.bumps = bumps_of(t, file, default_bump);
  p.roughness = roughness_of(t, file);
  if (t.has("rough_from")) p.rough_from = t.number("rough_from");
  if (t.has("rough_length"))
    p.rough_length = t.in_range("rough_length", 2.0001, 1000, "must be in (2, 1000) m");
  if (t.has("passages")) {
    if (!t.at("passages").is_number_unsigned() || t.at("passages").get<std::uint64_t>() < 1 ||
        t.at("passages").get<std::uint64_t>() > 100000)
      t.fail("passages", "must be a whole number from 1 to 100000, got " + t.at("passages").dump());
    p.passages = t.at("passages").get<std::size_t>();
  }
  if (t.has("seed")) {
    if (!t.at("seed").is_number_unsigned()) t.fail("seed", "must be a whole number from 0");
    p.seed = t.at("seed").get<std::uint64_t>();
  }
  p.day_passages = count_of(t, "day"), p.night_passages = count_of(t, "night");
  return p;
}

std::vector<Passage> draw_passages(const Population& population) {
  Draws draw(population.seed);
  std::vector<Passage> passages;
  for (std::size_t n = 1; n <= population.passages; ++n) {
    const VehicleShare& v = draw.pick(population.vehicles);
    const SpeedDistribution& s = v.speed;
    double speed = s.min + draw.uniform() * (s.max - s.min);
    if (s.mean) do
        speed = *s.mean + *s.sd * draw.normal();
      while (speed < s.min || speed > s.max);
    const BumpShare& b = draw.pick(population.bumps);
    Passage p{n, v.vehicle, b.name, static_cast<int>(std::lround(speed)), 0, 0, b.bump, ""};
    p.speed_kmh = std::max(p.speed_kmh, 1);  // to the nearest 1 km/h: runs shared
    std::string road_name = "smooth";
    if (!population.roughness.empty()) {
      const RoughnessShare& r = draw.pick(population.roughness);
      const unsigned seed =
          r.seeds[static_cast<std::size_t>(draw.uniform() * static_cast<double>(r.seeds.size()))];
      if (r.iso_class != 0) {
        p.iso_class = r.iso_class, p.seed = seed;
        const std::string rough =
            fmt::format("iso8608:class={},seed={},at={},length={}", r.iso_class, seed,
                        population.rough_from, population.rough_length);
        p.road = p.road == "flat" ? rough : p.road + "+" + rough;
        road_name = fmt::format("{}{}", r.iso_class, seed);
      }
    }
    p.run = fmt::format("{}_v{}_{}_{}", p.vehicle, p.speed_kmh, p.bump_name, road_name);
    passages.push_back(p);
  }
  return passages;
}

}  // namespace bumpwave::driver
