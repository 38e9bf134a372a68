#pragma once
// A vehicle from its model file alone: the force elements, tyres, gravity and speed that the
// model declares (docs/model-format.md, "Force elements"), built for a setup without any
// vehicle-specific C++. Preloads marked `static` come from the whole vehicle's static
// equilibrium (static_preloads.h).
#include "vehicle_model.h"

namespace bumpwave {

VehicleDescription declared_vehicle(const ModelDefinition& model);

// The model's element values (element_values()) for `parameters`, each checked against its
// field's physical range; std::invalid_argument names the element, the field, its
// expression and value.
Eigen::VectorXd declared_values(const ModelDefinition& model, const Eigen::VectorXd& parameters);

// The declared acceleration of gravity along -z (0 when the model declares none).
double declared_gravity(const ModelDefinition& model, const Eigen::VectorXd& parameters);

}  // namespace bumpwave
