#pragma once
// Watches a run for numerical trouble while it steps: a solution no longer finite, and the
// absorbing layer growing without bound. A healthy layer only takes what the ground sends
// it and moves less than the ground does (measured under the truck: its fastest node at most
// 0.04 of the ground's fastest; after a pulse has left the ground, 2.3 times it while both are
// at a thousandth of the pulse's peak). A layer that grows (docs/validation.md: a layer too
// strongly damped for its frequency shift or its step) moves twice as fast as the whole
// ground while its motion is a sizeable part of the run's: that is reported as an error, the run's
// outputs left unwritten, rather than receivers near the layer silently wrong.
#include <limits>
#include <string>
#include <vector>

#include "stepping/ground_model.h"
#include "stepping/stepping_state.h"

namespace soil {

class LayerGrowthWatch {
 public:
  // `scheme` names the stepper in its messages; a speed above `largest_plausible_speed`
  // anywhere is taken for divergence too, and `advice` follows that message.
  LayerGrowthWatch(const GroundModel& model, std::string scheme,
                   double largest_plausible_speed = std::numeric_limits<double>::infinity(),
                   std::string advice = "");
  // Every `look_every` steps (the same on every process: each takes part in the reduction).
  static constexpr int look_every = 64;
  // Throws std::runtime_error on a non-finite solution or a growing layer.
  void look(const SteppingState& s);

 private:
  std::vector<char> in_layer_;  // per DOF row
  std::string scheme_, advice_;
  double largest_plausible_speed_, ground_peak_ = 0;
};

}  // namespace soil
