#include "run_plan.h"

#include <fmt/format.h>

#include <stdexcept>

#include "contact_load_file.h"
#include "equations_of_motion.h"

namespace bumpwave {
namespace {

PlacedRoads place(const RoadRequest& r, double default_start) {
  PlacedRoads p;
  const std::string both = r.both.empty() ? "flat" : r.both;
  p.left = parse_road(r.left.empty() ? both : r.left, default_start);
  p.right = parse_road(r.right.empty() ? both : r.right, default_start);
  // A lateral shape stands where its y puts it, whichever spec names it.
  auto collect = [&](const RoadSpec& spec) {
    p.lateral.insert(p.lateral.end(), spec.lateral.begin(), spec.lateral.end());
  };
  if (!r.left.empty()) collect(p.left);
  if (!r.right.empty()) collect(p.right);
  if (!r.both.empty())
    collect(r.left.empty()    ? p.left
            : r.right.empty() ? p.right
                              : parse_road(r.both, default_start));
  return p;
}

// The duration for a road over [start, end] under tyres spanning [rear, front] at t = 0.
double duration_for(const PlacedRoads& roads, std::optional<double> given, double speed,
                    double front, double rear) {
  if (!(speed > 0))
    throw std::invalid_argument("--bump: needs a vehicle that moves forward (a positive speed v0)");
  if (roads.start() < front + 0.5)
    throw std::invalid_argument(fmt::format(
        "--bump: the road profile starts at s = {:.3g} m, under or just ahead of the front tyre "
        "(its contact reaches x = {:.3g} m at t = 0); place it at {:.3g} m or further with at=",
        roads.start(), front, front + 0.5));
  const double duration = given ? *given : (roads.end() - rear + 0.5) / speed + 2.0;
  if (front + speed * duration < roads.start())
    throw std::invalid_argument(fmt::format(
        "--bump: the profile at s = {:.3g} m lies beyond the simulated road (the front tyre "
        "reaches x = {:.3g} m in {:.3g} s)",
        roads.start(), front + speed * duration, duration));
  return duration;
}

}  // namespace

std::pair<double, double> contact_extent(const VehicleModel& model, Workspace& ws,
                                         const Eigen::VectorXd& q) {
  Eigen::VectorXd f(model.free_count()), zero = Eigen::VectorXd::Zero(model.free_count());
  residual(model, ws, 0.0, q, zero, zero, f);
  double front = -1e300, rear = 1e300;
  for (const auto& [name, tyre] : ContactLoadFile::tyres(model)) {
    const ContactPatch p = tyre->contact(ws.kinematics, 0.0);
    front = std::max(front, p.centre.x() + p.half_length);
    rear = std::min(rear, p.centre.x() - p.half_length);
  }
  if (front < rear) return {0.0, 0.0};  // no tyre reports its contact
  return {front, rear};
}

RunPlan plan_run(const VehicleDescription& vehicle, RunRequest request) {
  RunPlan plan;
  const ModelDefinition& def = vehicle.model;
  VehicleSetup& setup = request.setup;
  setup.left_track = setup.right_track = nullptr;
  setup.lateral_shapes.clear();
  plan.speed = def.speed_parameter < 0 ? 0.0 : setup.parameters[def.speed_parameter];
  // Settle on a flat road first, to see where the tyres stand and place the road ahead.
  VehicleModel flat = build_vehicle(vehicle, setup);
  const int n = flat.free_count();
  plan.q = request.q.size() == n ? request.q : Eigen::VectorXd::Zero(n);
  plan.v = request.v.size() == n ? request.v : Eigen::VectorXd::Zero(n);
  Workspace ws(flat);
  if (request.settle) plan.q = solve_statics(flat, ws, 0.0, plan.q).q;
  const auto [front, rear] = contact_extent(flat, ws, plan.q);
  plan.roads = place(request.roads, front + 3.0);
  plan.duration = request.duration.value_or(5.0);
  if (!request.roads.any()) {
    plan.model = std::move(flat);
  } else {
    plan.duration = duration_for(plan.roads, request.duration, plan.speed, front, rear);
    setup.left_track = plan.roads.left.profile, setup.right_track = plan.roads.right.profile;
    setup.lateral_shapes = plan.roads.lateral;
    plan.model = build_vehicle(vehicle, setup);
  }
  Workspace on_road(plan.model);
  if (request.settle) {
    plan.statics = solve_statics(plan.model, on_road, 0.0, plan.q);
    plan.q = plan.statics->q;
  }
  check_mass_matrix(plan.model, on_road, 0.0, plan.q);
  return plan;
}

}  // namespace bumpwave
