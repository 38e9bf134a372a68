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
#include "stepping/implicit_elements.h"
#include "stepping/time_levels.h"

namespace soil {

// The border's perfectly matched layer for the run (none: inactive).
PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p);
// The same designed for the fastest wave speed given.
PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p, double fastest_speed);

// The whole model, on every process (the static state and the step come from it, so that
// every process agrees bit for bit).
std::unique_ptr<GroundModel> whole_model(const PreparedRun& p, const PerfectlyMatchedLayer& layer);

// This process's part of it for stepping, with several processes (none on one). With an
// implicit system (of `whole`), the elements that reach its unknowns go to one process, which
// alone solves it, weighted by the solve's cost measured here (the root's, for all).
std::unique_ptr<GroundModel> process_part(const PreparedRun& p, const PerfectlyMatchedLayer& layer,
                                          const GroundModel* whole = nullptr,
                                          const ImplicitSystem* implicit = nullptr);

// y of the plane a half mesh is cut at (none for a whole one).
std::optional<double> symmetry_plane(const PreparedRun& p);

// Local time stepping where the run asks for it (time.stiff_elements "substeps"); decided on
// the whole model, so the same on every process. One level (inactive) otherwise. `limit` is
// the whole model's stable step.
TimeLevels time_levels(const GroundModel& whole, const RunDescription& run, double limit);

// The stiff elements stepped implicitly (stepping/implicit_elements.h) where the run asks for
// it, or by default where that steps the model at least 1.25x faster (unless time.step is
// given); their step the explicit rest's. Decided on the whole model. None otherwise.
ImplicitChoice implicit_elements(const GroundModel& whole, const RunDescription& run, double limit);

// The step the run takes: the coarse one of local time stepping, the explicit rest's with
// implicit elements, else time.step or the limit.
inline double run_time_step(const RunDescription& run, const TimeLevels& levels,
                            const ImplicitChoice& implicit, double limit) {
  if (levels.active()) return levels.step;
  if (implicit.active()) return implicit.step;
  return std::min(run.time_step.value_or(limit), limit);
}

// The run's step at most the absorbing layer's (perfectly_matched_layer.h: its node terms grow
// without bound beyond it), local time stepping's coarse step with it.
inline double bounded_by_layer(double step, const PerfectlyMatchedLayer& layer,
                               TimeLevels& levels) {
  const double bound = layer.largest_step();
  if (step <= bound) return step;
  if (levels.active()) levels.step = bound;
  return bound;
}

// The absorbing layer designed for the fastest wave of the elements it stretches: with
// implicit elements, the others (it leaves them plain ground, perfectly_matched_layer.h); with
// local time stepping, the coarse ones (the substeps leave the fine ones plain). The whole
// model is built anew so.
void fit_layer_to_stretched_elements(const PreparedRun& p, const ImplicitChoice& choice,
                                     const TimeLevels& levels, PerfectlyMatchedLayer& layer,
                                     std::unique_ptr<GroundModel>& whole);

// The implicit elements' system at dt, from the whole model (on every process alike), its
// size printed; none without implicit elements.
std::optional<ImplicitSystem> implicit_system(const GroundModel& whole,
                                              const ImplicitChoice& choice, double dt,
                                              double limit);

// Samples a window of `duration` takes at every `stride` of steps of dt (as the receivers
// record: steps 0, stride, ... below ceil(duration / dt)).
inline long window_samples(double duration, double dt, int stride) {
  const long steps = std::lround(std::ceil(duration / dt));
  return (steps + stride - 1) / stride;
}

}  // namespace soil
