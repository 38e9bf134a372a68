#pragma once
// The largest stable step of central differences on the ground model.
#include <functional>

#include "stepping/ground_model.h"

namespace soil {

double stable_time_step(const GroundModel& model);

// The same for another product y = K' x of the model's DOFs (x holds its hanging nodes'
// interpolation): local time stepping's coarse part (stepping/local_time_stepper.h).
using StiffnessProduct = std::function<void(const CaseMatrix& x, CaseMatrix& y)>;
double stable_time_step(const GroundModel& model, const StiffnessProduct& product);

}  // namespace soil
