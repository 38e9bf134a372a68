#pragma once
// Preloads from the whole vehicle's static equilibrium, not derived by hand: the preloads of
// the elements marked `static` are those with which the vehicle stands in equilibrium with
// each of them at its reference length (the model's geometry is the loaded ride height).
// Equilibrium and "every such element at its length" are solved together by Newton's method,
// so a statically indeterminate vehicle (a tandem axle on one chassis) is resolved by the
// compliance of its tyres and other elements, as it is in reality; a statically determinate
// one gets what the lever rule gives.
#include <functional>
#include <vector>

#include "elements/axial_element.h"
#include "vehicle_model.h"

namespace bumpwave {

struct StaticPreloadProblem {
  VehicleModel base;                          // the static elements at zero preload
  std::vector<const AxialElement*> elements;  // the static elements, in base.elements
  ForceElements unit;                         // each of them again, at unit preload only
};

// Throws std::runtime_error naming the element or coordinate left undetermined.
Eigen::VectorXd solve_static_preloads(const StaticPreloadProblem& problem);

}  // namespace bumpwave
