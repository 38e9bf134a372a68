#pragma once
// A day's traffic on the scenario's site (docs/traffic-format.md): N passages drawn from the
// scenario's "traffic" population, each distinct vehicle run once (in parallel), every run a
// load case of one soil model by the ground's transfer functions (OUT/transfer.tf, reused by a
// later population or study of the same site, road and receivers), then the population's PPV
// percentiles, its dose per day and night and the passages that govern (traffic_summary.h).
#include <cstdint>
#include <optional>
#include <string>

#include "prediction_options.h"
#include "programs.h"

namespace bumpwave::driver {

struct TrafficOptions {
  std::string out = "results/traffic", jobs;  // jobs: default the cores
  std::optional<std::size_t> passages;        // instead of traffic.passages
  std::optional<std::uint64_t> seed;          // instead of traffic.seed
  bool draw_only = false;                     // OUT/passages.csv alone
  std::string transfer;                       // the transfer functions' file (OUT/transfer.tf)
  PredictOptions base;                        // the scenario file's (its site and receivers)
};

// Throws std::invalid_argument on bad options or population (before anything is written),
// CommandFailed when a program fails.
void traffic(const TrafficOptions& options, const Programs& programs);

}  // namespace bumpwave::driver
