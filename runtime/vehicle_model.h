#pragma once
// A vehicle as the runtime sees it, after Pinocchio's split: VehicleModel holds what does
// not change during a run (generated kinematics, parameter values, mass properties, gravity,
// force elements); Workspace holds every intermediate result of an evaluation.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "force_element.h"
#include "model_interface.h"
#include "road/lateral_shape.h"
#include "road/road_profile.h"

namespace bumpwave {

using ForceElements = std::vector<std::unique_ptr<ForceElement>>;

// Everything a run chooses beyond the model: parameter values, the road under each wheel
// track and the shapes limited across it, and the tyre model.
struct VehicleSetup {
  Eigen::VectorXd parameters;
  std::shared_ptr<const RoadProfile> left_track, right_track;  // flat when null
  std::optional<TyreModel> tyre;  // every tyre's model; unset: as each tyre declares
  std::vector<LateralShape> lateral_shapes = {};  // limited across the road, under any tyre
};

// What a vehicle's sources give the runtime: its generated model and how to build its force
// elements for a setup (so a parameter sweep never needs regeneration).
struct VehicleDescription {
  const ModelDefinition& model;
  std::function<ForceElements(const ModelDefinition&, const VehicleSetup&)> make_elements;
};

struct VehicleModel {
  const ModelDefinition* definition = nullptr;
  Eigen::VectorXd parameters;
  std::vector<MassProperties> mass;  // per body, at G in body axes
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  ForceElements elements;

  int free_count() const { return definition->free_count(); }
};

// Checks the mass properties and builds the elements; gravity as the model declares it
// (`gravity EXPR`: -EXPR along z), none otherwise.
VehicleModel build_vehicle(const VehicleDescription& description, VehicleSetup setup);
// The same on a flat road with Fromm tyres.
VehicleModel build_vehicle(const VehicleDescription& description, Eigen::VectorXd parameters);

struct Workspace {
  Kinematics kinematics;
  BodyEfforts efforts;
  std::vector<ElementOutput> outputs;  // per element, from the last evaluation

  explicit Workspace(const VehicleModel& model)
      : kinematics(model.definition->make_kinematics()),
        efforts(model.definition->bodies.size()),
        outputs(model.elements.size()) {}
};

}  // namespace bumpwave
