#pragma once
// The vehicles and plain models the runtime tests use.
#include <optional>
#include <string>

#include "declared_vehicle.h"
#include "double_pendulum_model.h"
#include "integrator.h"
#include "pendulum_model.h"
#include "run_plan.h"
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

// How a declared vehicle runs over a road: its speed (0: the model's), the duration (unset: the
// run policy's), the output rate and the integrator's tolerance.
struct RunOver {
  double speed_kmh = 0;
  std::optional<double> duration = std::nullopt;
  double output_rate = 500, relative_tolerance = 1e-6;
};

// The vehicle a model file declares, over `road` by the solvers' run plan (run_plan.h),
// each output sample to `sink`. Its tyres' outputs follow its force elements'.
inline void run_over(const ModelDefinition& def, const std::string& road, const RunOver& how,
                     const SampleSink& sink) {
  RunRequest request;
  request.setup.parameters = def.default_parameters();
  if (how.speed_kmh > 0) request.setup.parameters[def.speed_parameter] = how.speed_kmh / 3.6;
  request.roads.both = road;
  request.duration = how.duration;
  const RunPlan plan = plan_run(declared_vehicle(def), request);
  Workspace ws(plan.model);
  IntegrationOptions options;
  options.duration = plan.duration, options.output_rate = how.output_rate;
  options.relative_tolerance = how.relative_tolerance;
  integrate(plan.model, ws, plan.q, plan.v, options, sink);
}

// The output index of a declared model's tyre i, and of a named force element.
inline std::size_t tyre_output(const ModelDefinition& def, std::size_t i) {
  return def.forces.size() + i;
}

}  // namespace bumpwave::testing
