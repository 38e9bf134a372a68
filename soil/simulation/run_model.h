#pragma once
// What a prepared run is stepped on, decided alike for its load cases and for its transfer
// functions (transfer/transfer_run.h): the absorbing layer, the half mesh's plane of symmetry,
// local time stepping's levels and the step.
#include <cmath>
#include <memory>
#include <optional>

#include "boundary/perfectly_matched_layer.h"
#include "setup/prepared_run.h"
#include "stepping/ground_model.h"
#include "stepping/time_levels.h"

namespace soil {

// The border's perfectly matched layer for the run (none: inactive).
PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p);

// The whole model, on every process (the static state and the step come from it, so that
// every process agrees bit for bit).
std::unique_ptr<GroundModel> whole_model(const PreparedRun& p, const PerfectlyMatchedLayer& layer);

// This process's part of it for stepping, with several processes (none on one).
std::unique_ptr<GroundModel> process_part(const PreparedRun& p, const PerfectlyMatchedLayer& layer);

// y of the plane a half mesh is cut at (none for a whole one).
std::optional<double> symmetry_plane(const PreparedRun& p);

// Local time stepping where the run asks for it or, on a site without features, where it
// evaluates at most half as many elements per simulated second (time.local_steps); decided on
// the whole model, so the same on every process. One level (inactive) otherwise. `limit` is
// the whole model's stable step.
TimeLevels time_levels(const GroundModel& whole, const RunDescription& run, double limit);

// The step the run takes: the coarse one of local time stepping, else time.step or the limit.
inline double run_time_step(const RunDescription& run, const TimeLevels& levels, double limit) {
  return levels.active() ? levels.step : std::min(run.time_step.value_or(limit), limit);
}

// Samples a window of `duration` takes at every `stride` of steps of dt (as the receivers
// record: steps 0, stride, ... below ceil(duration / dt)).
inline long window_samples(double duration, double dt, int stride) {
  const long steps = std::lround(std::ceil(duration / dt));
  return (steps + stride - 1) / stride;
}

}  // namespace soil
