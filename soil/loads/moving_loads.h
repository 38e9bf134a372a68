#pragma once
// The loads on the ground surface at any time: a vehicle's tyre loads (linear between the
// load file's samples, each tyre's patch moving with its contact centre) or a test pulse.
#include <Eigen/Dense>

#include "loads/load_history.h"
#include "loads/surface_load.h"
#include "loads/test_pulse.h"

namespace soil {

class MovingLoads {
 public:
  MovingLoads(const SurfaceLoadIntegrator& surface, std::optional<TestPulse> pulse,
              LoadHistory history);
  // Adds the nodal forces at time t (3 per node) to `forces`, on the few nodes under the
  // patches: no pass over the others.
  void add(double t, NodalForces forces) const;

 private:
  const SurfaceLoadIntegrator& surface_;
  std::optional<TestPulse> pulse_;
  LoadHistory history_;
};

}  // namespace soil
