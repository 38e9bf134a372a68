#pragma once
// The vehicles and plain models the runtime tests use.
#include "double_pendulum_model.h"
#include "pendulum_model.h"
#include "spinning_top_model.h"
#include "vehicle_model.h"

namespace bumpwave::vehicles {
VehicleDescription quarter_car();
VehicleDescription fl6_planar();
}  // namespace bumpwave::vehicles

namespace bumpwave::testing {

// A model with gravity and no force elements.
inline VehicleDescription free_body(const ModelDefinition& model) {
  return {model, nullptr};
}

// Parameters: the defaults with some values set by name.
inline Eigen::VectorXd with(const ModelDefinition& model,
                            std::initializer_list<std::pair<const char*, double>> values) {
  Eigen::VectorXd p = model.default_parameters();
  for (const auto& [name, value] : values)
    for (std::size_t i = 0; i < model.parameters.size(); ++i)
      if (model.parameters[i].name == name) p[static_cast<Eigen::Index>(i)] = value;
  return p;
}

}  // namespace bumpwave::testing
