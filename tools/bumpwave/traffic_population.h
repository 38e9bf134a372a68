#pragma once
// A day's traffic over the scenario's road (docs/traffic-format.md): vehicles with their
// shares and speed distributions, bumps and ISO 8608 roughness classes with their shares and
// seeds, the day's and the night's passages. N passages are drawn from it reproducibly (the
// same file and seed, the same passages on any machine); passages that share a vehicle, a
// speed (to 1 km/h), a bump and a road are one vehicle run.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bumpwave::driver {

// Uniform in [min, max] without a mean; else normal (mean, sd) cut to [min, max].
struct SpeedDistribution {
  double min = 0, max = 0;
  std::optional<double> mean, sd;
};

struct VehicleShare {
  std::string vehicle;
  double share = 1;
  SpeedDistribution speed;
};

struct BumpShare {
  std::string name, bump;  // bump: the vehicle solvers' --bump ("flat": none)
  double share = 1;
};

struct RoughnessShare {
  char iso_class = 'A';  // 'A'..'E'; 0: a smooth road
  std::vector<unsigned> seeds;
  double share = 1;
};

struct Population {
  std::vector<VehicleShare> vehicles;
  std::vector<BumpShare> bumps;
  std::vector<RoughnessShare> roughness;     // empty: smooth roads only
  double rough_from = 1, rough_length = 10;  // [m] along the road
  std::size_t passages = 200;
  std::uint64_t seed = 1;
  double day_passages = 0, night_passages = 0;  // per 16 h day and per 8 h night
};

// The scenario's "traffic" section; `default_bump` the scenario's road. Throws
// std::invalid_argument naming the file and the field (traffic.vehicles[1].share: ...).
Population read_population(const std::string& file, const std::string& default_bump,
                           const std::vector<std::string>& known_vehicles);

// One drawn passage and the vehicle run it takes.
struct Passage {
  std::size_t number = 0;  // from 1, in the order drawn
  std::string vehicle, bump_name;
  int speed_kmh = 0;
  char iso_class = 0;  // 0: smooth
  unsigned seed = 0;
  std::string road;  // the vehicle solver's --bump: the bump and the roughness
  std::string run;   // the vehicle run's name (its folder), shared by equal passages
};

std::vector<Passage> draw_passages(const Population& population);

}  // namespace bumpwave::driver
