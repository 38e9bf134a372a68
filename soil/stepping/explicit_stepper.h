#pragma once
// The time stepping: central differences on the ground model, every load case at once.
#include "stepping/ground_model.h"
#include "stepping/implicit_elements.h"
#include "stepping/stepping_state.h"

namespace soil {

// Central differences from rest at `initial`, memory variables by the trapezoidal rule,
// dashpots node by node implicitly (they do not limit the step). With `implicit`, its
// elements' stiffness by the trapezoidal rule and their unknowns by its system
// (stepping/implicit_elements.h), at its step dt.
void step_central_differences(const GroundModel& model, double dt, double duration,
                              const CaseForces& forces, const StateSampler& sample,
                              const CaseMatrix& initial, const StopCondition& stop = {},
                              const ImplicitSystem* implicit = nullptr);

}  // namespace soil
