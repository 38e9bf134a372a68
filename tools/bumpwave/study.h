#pragma once
// A sensitivity study in the manner of the reference study's section 5: every combination of
// bump shape, height and speed, the vehicles in parallel (--jobs), then one soil model for up
// to 8 of them (the ground is linear: the scenarios are load cases on one mesh, stepped
// together), then their reports; their PPV against distance gathered in OUT/ppv.csv,
// OUT/summary.md and OUT/ppv_distance.png (study_summary.h).
#include <optional>
#include <string>

#include "prediction_options.h"
#include "programs.h"

namespace bumpwave::driver {

// Building the transfer functions costs about 4.3 direct runs (the reference site), a scenario
// from them 0.034; stepped as load cases, a scenario costs about 0.95 of a run: the transfer
// functions pay from 5 scenarios on (4.3 / (0.95 - 0.034) = 4.7; docs/benchmarks.md).
constexpr std::size_t transfer_pays_from = 5;

struct StudyOptions {
  std::string out = "results/study", shapes = "trapezoid halfsine", speeds = "30 60",
              heights = "0.054", jobs;  // jobs: default the cores
  bool resume = false;                  // keep the scenarios an earlier run completed
  // The soil by the ground's transfer functions (one model, impulses stepped once, every
  // scenario a convolution: soilfe --transfer); false: stepped, up to 8 scenarios a model;
  // unset: by transfer from `transfer_pays_from` scenarios on, or when OUT/transfer.tf is there.
  std::optional<bool> transfer;
  PredictOptions base;  // the scenario file's and the options every case takes
};

// Throws std::invalid_argument on bad options (before anything is written), CommandFailed
// when a program fails.
void study(const StudyOptions& options, const Programs& programs);

}  // namespace bumpwave::driver
