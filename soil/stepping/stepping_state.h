#pragma once
// What the time steppers carry: the displacement and velocity of every load case stepped
// together on one mesh, one column per case. The ground is linear, so cases share the model,
// its stable step and each sweep through the stiffness matrix (row-major columns side by
// side, so that one pass over K serves all of them).
#include <functional>

#include "mesh/case_matrix.h"

namespace soil {

struct SteppingState {
  double t = 0;
  CaseMatrix u, v;  // at t: displacement, velocity (n DOFs x k cases)
};

// Sets f (n x k, zeroed on entry) to the nodal forces of every case at time t.
using CaseForces = std::function<void(double t, CaseMatrix& f)>;
using StateSampler = std::function<void(const SteppingState&)>;
// Asked after each sample: true ends the stepping there (before the duration).
using StopCondition = std::function<bool()>;

}  // namespace soil
