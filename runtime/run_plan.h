#pragma once
// How a vehicle run is set up, shared by the command line, the tools and the tests: settle
// on a flat road to see where the tyres stand, place the road ahead of them, rebuild the
// vehicle on that road, settle again, and choose the duration (until the rear tyres have
// left the profile, plus 2 s for the body modes to decay, unless one is given).
#include <optional>
#include <string>

#include "road/road_spec.h"
#include "statics.h"
#include "vehicle_model.h"

namespace bumpwave {

// The roads as the command line takes them: one spec for both tracks, or one per track.
struct RoadRequest {
  std::string both, left, right;  // empty: not given
  bool any() const { return !both.empty() || !left.empty() || !right.empty(); }
};

struct PlacedRoads {
  RoadSpec left, right;
  std::vector<LateralShape> lateral;  // from every spec, each shape once
  double start() const { return std::min(left.start, right.start); }
  double end() const { return std::max(left.end, right.end); }
};

struct RunRequest {
  VehicleSetup setup;  // parameters and tyre model; the roads come from `roads`
  RoadRequest roads;
  std::optional<double> duration;  // given; otherwise from the road (or 5 s without one)
  bool settle = true;              // start from static equilibrium
  Eigen::VectorXd q, v;            // initial free coordinates and rates; empty: zero
};

struct RunPlan {
  VehicleModel model;  // on its roads
  Eigen::VectorXd q, v;
  PlacedRoads roads;
  double duration = 0;
  double speed = 0;                      // of the declared speed parameter [m/s]
  std::optional<StaticsResult> statics;  // of the start, when settled
};

// Throws std::invalid_argument for a road that does not fit the vehicle (under or behind
// its front tyres, beyond the simulated stretch) or a road without forward speed.
RunPlan plan_run(const VehicleDescription& vehicle, RunRequest request);

// Where the tyres touch the road in `ws`'s model at (0, q): the front and rear contact edges.
std::pair<double, double> contact_extent(const VehicleModel& model, Workspace& ws,
                                         const Eigen::VectorXd& q);

}  // namespace bumpwave
