// Force elements of the FL6-class truck (data: shared/reference/fl6-class-truck.md, all
// values parameters of models/fl6_planar.mbs): suspension struts and cab mounts along the
// chassis z axis, and a tyre on each wheel track (half the axle's tyre stiffness each),
// after Fromm by default or a point contact.
#include <fmt/format.h>

#include <stdexcept>

#include "elements/axial_element.h"
#include "elements/fromm_tyre.h"
#include "elements/point_contact_tyre.h"
#include "fl6_planar_model.h"
#include "parameter_ranges.h"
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

// Zero masses or stiffnesses make the system singular, negative ones unphysical.
void check_ranges(const ModelDefinition& def, const Eigen::VectorXd& p) {
  using R = Range;
  check_parameter_ranges(def, p,
                         {{"m_s", R::positive, "the chassis mass"},
                          {"m_c", R::positive, "the cab mass"},
                          {"m_f", R::positive, "the front axle mass"},
                          {"m_r", R::positive, "the rear axle mass"},
                          {"Iyy_s", R::positive, "the chassis pitch inertia"},
                          {"Iyy_c", R::positive, "the cab pitch inertia"},
                          {"I_a", R::positive, "an axle's inertia"},
                          {"k_sf", R::positive, "a suspension stiffness"},
                          {"k_sr", R::positive, "a suspension stiffness"},
                          {"k_mf", R::positive, "a cab-mount stiffness"},
                          {"k_mr", R::positive, "a cab-mount stiffness"},
                          {"k_tf", R::positive, "a tyre stiffness"},
                          {"k_tr", R::positive, "a tyre stiffness"},
                          {"c_sf", R::non_negative, "a damping"},
                          {"c_sr", R::non_negative, "a damping"},
                          {"c_mf", R::non_negative, "a damping"},
                          {"c_mr", R::non_negative, "a damping"},
                          {"c_tf", R::non_negative, "a damping"},
                          {"c_tr", R::non_negative, "a damping"},
                          {"r0", R::positive, "the tyre radius"},
                          {"w_tf", R::positive, "a tyre width"},
                          {"w_tr", R::positive, "a tyre width"},
                          {"c_px", R::positive, "a brush stiffness"},
                          {"c_py", R::positive, "a brush stiffness"},
                          {"mu", R::non_negative, "the friction"},
                          {"track", R::positive, "the track width"},
                          {"g", R::non_negative, "gravity"},
                          {"v0", R::non_negative, "the forward speed"}});
  if (p[P::x_mf] == p[P::x_mr])
    throw std::invalid_argument("parameters x_mf and x_mr: the cab mounts must not coincide");
  if (p[P::x_r] >= 0)
    throw std::invalid_argument(fmt::format(
        "parameter x_r = {:g} m: must be less than 0 (the rear axle behind the front one)",
        p[P::x_r]));
}

ForceElements make_elements(const ModelDefinition& def, const VehicleSetup& setup) {
  const Eigen::VectorXd& p = setup.parameters;
  check_ranges(def, p);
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
  // One tyre per wheel track, each with half the axle's tyre stiffness and damping.
  struct Wheel {
    const char* name;
    int point;
    bool front, left;
  };
  const Wheel wheels[] = {{"front_left_tyre", pt::front_left_wheel, true, true},
                          {"front_right_tyre", pt::front_right_wheel, true, false},
                          {"rear_left_tyre", pt::rear_left_wheel, false, true},
                          {"rear_right_tyre", pt::rear_right_wheel, false, false}};
  for (const Wheel& w : wheels) {
    const double k = (w.front ? p[P::k_tf] : p[P::k_tr]) / 2,
                 c = (w.front ? p[P::c_tf] : p[P::c_tr]) / 2;
    const auto& road = w.left ? setup.left_track : setup.right_track;
    if (setup.tyre == TyreModel::point_contact) {
      e.push_back(std::make_unique<PointContactTyre>(w.name, point(w.point),
                                                     PointContactTyreData{p[P::r0], k, c}, road));
    } else {
      const FrommTyreData data{p[P::r0],   k,          c,        w.front ? p[P::w_tf] : p[P::w_tr],
                               p[P::c_px], p[P::c_py], p[P::mu], p[P::v0]};
      e.push_back(std::make_unique<FrommTyre>(w.name, point(w.point), data, road));
    }
  }
  return e;
}

}  // namespace

namespace vehicles {
VehicleDescription fl6_planar() {
  return {model::definition(), make_elements};
}

}  // namespace vehicles

}  // namespace bumpwave
