#include "stepping/layer_growth_watch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel/parallel.h"

namespace soil {

namespace {

// Growth is reported once the layer's fastest node is twice as fast as the ground's fastest
// now, while at least this share of the ground's fastest over the run (so that the quiet tail
// of a pulse, when the layer still holds its last waves, is not taken for it). Measured: a
// healthy layer after a pulse at most 0.96 of the ground's while above that share; growing
// layers 2-9 times it 0.1-0.3 s after they start to grow.
constexpr double sizeable_share = 0.01, outrun = 2;

}  // namespace

LayerGrowthWatch::LayerGrowthWatch(const GroundModel& model, std::string scheme,
                                   double largest_plausible_speed, std::string advice)
    : in_layer_(model.dofs(), 0),
      scheme_(std::move(scheme)),
      advice_(std::move(advice)),
      largest_plausible_speed_(largest_plausible_speed) {
  for (const GroundModel::LayerNode& l : model.layer_nodes())
    for (int c = 0; c < 3; ++c) in_layer_[3L * l.node + c] = 1;
}

void LayerGrowthWatch::look(const SteppingState& s) {
  const long rows = s.v.rows(), cases = s.v.cols();
  double layer = 0, ground = 0;
  bool finite = true;
  for (long row = 0; row < rows; ++row)
    for (long j = 0; j < cases; ++j) {
      const double v = s.v(row, j);
      finite = finite && std::isfinite(v);
      double& fastest = in_layer_[row] ? layer : ground;
      fastest = std::max(fastest, std::abs(v));
    }
  // Every process decides alike (each holds part of the model).
  layer = max_over_processes(layer), ground = max_over_processes(ground);
  if (max_over_processes(finite ? 0.0 : 1.0) > 0 ||
      std::max(layer, ground) > largest_plausible_speed_)
    throw std::runtime_error(
        fmt::format("{}: the solution diverged at t = {:.4g} s{}", scheme_, s.t, advice_));
  ground_peak_ = std::max(ground_peak_, ground);
  if (layer > outrun * ground && layer > sizeable_share * ground_peak_)
    throw std::runtime_error(fmt::format(
        "{}: the absorbing layer grows without bound at t = {:.4g} s: its fastest node ({:.3g} "
        "m/s) outruns the whole ground's ({:.3g} m/s now, {:.3g} at most so far); a thicker "
        "domain.absorbing_layer or a larger domain.layer_reflection lowers its damping "
        "(docs/validation.md)",
        scheme_, s.t, layer, ground, ground_peak_));
}

}  // namespace soil
