#pragma once
// Bad mass data is caught before a run: a negative or non-finite mass, or an inertia tensor
// that no body can have (not symmetric, a negative principal moment, or principal moments
// that break the triangle inequality I1 + I2 >= I3). Point masses and thin rods, whose
// tensors are zero or singular, are allowed.
#include <vector>

#include "model_interface.h"

namespace bumpwave {

// Throws std::invalid_argument naming the body.
void check_mass_properties(const ModelDefinition& model, const std::vector<MassProperties>& mass);

}  // namespace bumpwave
