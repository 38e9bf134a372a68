// Force elements of the FL6-class truck (data: shared/reference/fl6-class-truck.md, all
// values parameters of models/fl6_planar.mbs): suspension struts and cab mounts along the
// chassis z axis, and a tyre on each wheel track (half the axle's tyre stiffness each).
#include "elements/axial_element.h"
#include "elements/point_contact_tyre.h"
#include "fl6_planar_model.h"
#include "vehicle_model.h"

namespace bumpwave {
namespace {

namespace model = generated::fl6_planar;
namespace P = model::parameter_index;

// Static shares of the weight at the nominal, level geometry (lever rule), so that each
// spring's preload is what it carries there.
struct Preloads {
  double front_suspension, rear_suspension, front_mount, rear_mount;
};

Preloads static_shares(const Eigen::VectorXd& p) {
  const double g = p[P::g];
  const double cab = p[P::m_c] * g;
  const double front_mount = cab * (p[P::x_c] - p[P::x_mr]) / (p[P::x_mf] - p[P::x_mr]);
  const double sprung = (p[P::m_s] + p[P::m_c]) * g;
  const double x_sprung = (p[P::m_s] * p[P::x_s] + p[P::m_c] * p[P::x_c]) / (p[P::m_s] + p[P::m_c]);
  const double front = sprung * (x_sprung - p[P::x_r]) / (0.0 - p[P::x_r]);
  return {front, sprung - front, front_mount, cab - front_mount};
}

std::unique_ptr<AxialElement> strut(const std::string& name, FrameRef a, FrameRef b,
                                    double direction, double k, double c, double preload) {
  return AxialElement::along_axis(name, a, b, Eigen::Vector3d(0, 0, direction), 0.0,
                                  std::make_unique<LinearSpringDamper>(k, c, preload));
}

ForceElements make_elements(const ModelDefinition& def, const Eigen::VectorXd& p) {
  const Preloads pre = static_shares(p);
  auto point = [&](int index) { return FrameRef::of_point(def, index); };
  auto body = [](int index) { return FrameRef::of_body(index); };
  namespace pt = model::point_index;
  namespace b = model::body_index;
  ForceElements e;
  // Suspensions push the axle down (-z of the chassis) and the chassis up.
  e.push_back(strut("front_suspension", point(pt::front_spring_seat), body(b::front_axle), -1,
                    p[P::k_sf], p[P::c_sf], pre.front_suspension));
  e.push_back(strut("rear_suspension", point(pt::rear_spring_seat), body(b::rear_axle), -1,
                    p[P::k_sr], p[P::c_sr], pre.rear_suspension));
  // Cab mounts push the cab up (+z of the chassis).
  e.push_back(strut("front_cab_mount", point(pt::front_mount_lower), point(pt::front_mount_upper),
                    +1, p[P::k_mf], p[P::c_mf], pre.front_mount));
  e.push_back(strut("rear_cab_mount", point(pt::rear_mount_lower), point(pt::rear_mount_upper), +1,
                    p[P::k_mr], p[P::c_mr], pre.rear_mount));
  const auto road = std::make_shared<FlatRoad>();
  const PointContactTyreData front{p[P::r0], p[P::k_tf] / 2, p[P::c_tf] / 2};
  const PointContactTyreData rear{p[P::r0], p[P::k_tr] / 2, p[P::c_tr] / 2};
  e.push_back(std::make_unique<PointContactTyre>("front_left_tyre", point(pt::front_left_wheel),
                                                 front, road));
  e.push_back(std::make_unique<PointContactTyre>("front_right_tyre", point(pt::front_right_wheel),
                                                 front, road));
  e.push_back(
      std::make_unique<PointContactTyre>("rear_left_tyre", point(pt::rear_left_wheel), rear, road));
  e.push_back(std::make_unique<PointContactTyre>("rear_right_tyre", point(pt::rear_right_wheel),
                                                 rear, road));
  return e;
}

}  // namespace

namespace vehicles {
VehicleDescription fl6_planar() {
  return {model::definition(), make_elements};
}

}  // namespace vehicles

}  // namespace bumpwave
