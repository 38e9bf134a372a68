#pragma once
// Local time stepping: central differences with the fine elements (stepping/time_levels.h)
// substepped, after Diaz & Grote (2009, "Energy conserving explicit local time stepping for
// second-order wave equations", LTS-LF) in velocity form. Each step of dt holds the coarse
// part of the forces (the field with the fine unknowns masked, plus the loads) and advances
// the unknowns the fine elements reach by `ratio` leapfrog substeps under it and the fine
// part (the field with only the fine unknowns, evaluated each substep); every other unknown
// takes the plain step; u_{n+1} = 2 y_p - u_{n-1} becomes the half-step velocity's increment.
// Undamped, the scheme keeps a discrete energy as central differences do. The dashpots, the
// damping and the memory variables go at the coarse step for every unknown; the substepped
// elements are elastic at their given speeds, and plain ground where they run into the
// absorbing layer (docs/soil-engine.md: both measured necessary).
#include "stepping/ground_model.h"
#include "stepping/stepping_state.h"
#include "stepping/time_levels.h"

namespace soil {

void step_local_time_steps(const GroundModel& model, const TimeLevels& levels, double duration,
                           const CaseForces& forces, const StateSampler& sample,
                           const CaseMatrix& initial, const StopCondition& stop = {});

// The largest stable coarse step: that of the coarse part of the operator (the field with
// the fine unknowns masked) on the whole model.
double coarse_stable_step(const GroundModel& whole, const TimeLevels& levels);

}  // namespace soil
