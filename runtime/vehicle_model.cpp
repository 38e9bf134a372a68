#include "vehicle_model.h"

#include "declared_vehicle.h"
#include "mass_properties_check.h"

namespace bumpwave {

VehicleModel build_vehicle(const VehicleDescription& description, Eigen::VectorXd parameters) {
  return build_vehicle(description,
                       VehicleSetup{std::move(parameters), nullptr, nullptr, std::nullopt});
}

VehicleModel build_vehicle(const VehicleDescription& description, VehicleSetup setup) {
  if (!setup.left_track) setup.left_track = std::make_shared<FlatRoad>();
  if (!setup.right_track) setup.right_track = std::make_shared<FlatRoad>();
  VehicleModel model;
  model.definition = &description.model;
  model.parameters = setup.parameters;
  description.model.mass_properties(model.parameters, model.mass);
  check_mass_properties(description.model, model.mass);
  model.gravity = {0, 0, -declared_gravity(description.model, model.parameters)};
  if (description.make_elements)
    model.elements = description.make_elements(description.model, setup);
  return model;
}

}  // namespace bumpwave
