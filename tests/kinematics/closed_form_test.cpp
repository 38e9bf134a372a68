// Generated kinematics against formulas written out by hand for each model.
#include <catch2/catch.hpp>
#include <cmath>

#include "all_models.h"

namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

void check_close(const Vector3d& actual, const Vector3d& expected, const char* what) {
  INFO(what << "\nactual   " << actual.transpose() << "\nexpected " << expected.transpose());
  CHECK((actual - expected).norm() <= 1e-12 * (1.0 + expected.norm()));
}

}  // namespace

TEST_CASE("simple pendulum: bob on a circle of radius L") {
  namespace model = bumpwave::generated::pendulum;
  const auto& m = model::definition();
  VectorXd param = m.default_parameters();
  const double L = param[model::parameter_index::L] = 1.7;
  const double th = 0.9, w = -1.3, wd = 0.4;
  auto k = m.make_kinematics();
  m.evaluate(vec({th}), vec({w}), vec({wd}), 0.0, param, k);
  const auto& bob = k.bodies[model::body_index::bob];
  check_close(bob.p, {-L * std::sin(th), 0, -L * std::cos(th)}, "p");
  check_close(bob.v, {-L * std::cos(th) * w, 0, L * std::sin(th) * w}, "v");
  // Tangential wd*L and centripetal w^2*L towards the pivot.
  check_close(bob.a,
              {-L * std::cos(th) * wd + L * std::sin(th) * w * w, 0,
               L * std::sin(th) * wd + L * std::cos(th) * w * w},
              "a");
  check_close(bob.w, {0, w, 0}, "w");
  check_close(k.points[model::point_index::pivot].p, {0, 0, 0}, "pivot stays at the origin");
  check_close(k.points[model::point_index::pivot].v, {0, 0, 0}, "pivot does not move");
}

TEST_CASE("double pendulum: tip from absolute angles th1 and th1 + th2") {
  namespace model = bumpwave::generated::double_pendulum;
  const auto& m = model::definition();
  const VectorXd param = m.default_parameters();
  const double L1 = param[model::parameter_index::L1], L2 = param[model::parameter_index::L2];
  const double a = 0.3, b = -1.1, ad = 0.7, bd = 2.0;
  auto k = m.make_kinematics();
  m.evaluate(vec({a, b}), vec({ad, bd}), vec({0, 0}), 0.0, param, k);
  const double ab = a + b, abd = ad + bd;
  check_close(k.points[model::point_index::tip].p,
              {-L1 * std::sin(a) - L2 * std::sin(ab), 0, -L1 * std::cos(a) - L2 * std::cos(ab)},
              "tip p");
  check_close(k.points[model::point_index::tip].v,
              {-L1 * std::cos(a) * ad - L2 * std::cos(ab) * abd, 0,
               L1 * std::sin(a) * ad + L2 * std::sin(ab) * abd},
              "tip v");
  check_close(k.bodies[model::body_index::lower].w, {0, abd, 0}, "lower rod w");
}

TEST_CASE("spinning top: angular velocity of z-x-z Euler angles") {
  namespace model = bumpwave::generated::spinning_top;
  const auto& m = model::definition();
  const double psi = 0.4, th = 0.25, phi = -2.0, psid = 1.5, thd = -0.3, phid = 40.0;
  auto k = m.make_kinematics();
  m.evaluate(vec({psi, th, phi}), vec({psid, thd, phid}), vec({0, 0, 0}), 0.0,
             m.default_parameters(), k);
  const Vector3d line_of_nodes{std::cos(psi), std::sin(psi), 0};
  const Vector3d axis{std::sin(psi) * std::sin(th), -std::cos(psi) * std::sin(th), std::cos(th)};
  check_close(k.bodies[0].w, psid * Vector3d::UnitZ() + thd * line_of_nodes + phid * axis, "w");
  check_close(Vector3d(k.bodies[0].R.col(2)), axis, "body z axis is the figure axis");
  const double l = m.default_parameters()[model::parameter_index::l];
  check_close(k.bodies[0].p, l * axis, "G on the figure axis");
  check_close(k.points[model::point_index::tip].p, Vector3d::Zero(), "tip fixed");
  check_close(k.points[model::point_index::tip].v, Vector3d::Zero(), "tip at rest");
}

TEST_CASE("pendulum on a cart: mass k at the cart plus the sum of the link vectors") {
  namespace model = bumpwave::generated::pendulum_cart20;
  const auto& m = model::definition();
  const VectorXd param = m.default_parameters();
  VectorXd q(21), qd(21);
  for (int i = 0; i <= 20; ++i) q[i] = 0.1 * i - 0.7, qd[i] = 0.05 * i * (i % 3 - 1);
  auto k = m.make_kinematics();
  m.evaluate(q, qd, VectorXd::Zero(21), 0.0, param, k);
  Vector3d p{q[0], 0, 0}, v{qd[0], 0, 0};
  for (int i = 1; i <= 20; ++i) {
    const double l = param[2 * i + 1];  // parameters: m0, g, then m_i, l_i per link
    std::string name = "l";             // (not "l" + ...: GCC 12 warns falsely about that)
    name += std::to_string(i);
    REQUIRE(m.parameters[2 * i + 1].name == name);
    p += l * Vector3d{std::cos(q[i]), std::sin(q[i]), 0};
    v += l * qd[i] * Vector3d{-std::sin(q[i]), std::cos(q[i]), 0};
    INFO("mass " << i);
    check_close(k.bodies[i].p, p, "p");
    check_close(k.bodies[i].v, v, "v");
    check_close(k.bodies[i].w, {0, 0, qd[i]}, "w: merged rotations give the absolute angle");
  }
}

TEST_CASE("FL6: prescribed forward motion and axle positions from the chassis pose") {
  namespace model = bumpwave::generated::fl6_planar;
  namespace pi = model::parameter_index;
  const auto& m = model::definition();
  const VectorXd param = m.default_parameters();
  const double z_s = 0.01, th_s = 0.02, z_f = -0.015, t = 0.8;
  VectorXd q = VectorXd::Zero(6);
  q[model::free_index::z_s] = z_s, q[model::free_index::th_s] = th_s,
  q[model::free_index::z_f] = z_f;
  auto k = m.make_kinematics();
  m.evaluate(q, VectorXd::Zero(6), VectorXd::Zero(6), t, param, k);
  const double x = param[pi::x0] + param[pi::v0] * t;
  CHECK(k.q[model::coordinate_index::x] == Approx(x));
  CHECK(k.qd[model::coordinate_index::x] == Approx(param[pi::v0]));
  const Vector3d G{x + param[pi::x_s], 0, param[pi::z_s0] + z_s};
  check_close(k.bodies[model::body_index::chassis].p, G, "chassis G");
  // Front axle: from G by (-x_s, 0, z_a0 - z_s0 + z_f) in chassis axes, pitched by th_s.
  const double dx = -param[pi::x_s], dz = param[pi::z_a0] - param[pi::z_s0] + z_f;
  check_close(k.bodies[model::body_index::front_axle].p,
              G + Vector3d{dx * std::cos(th_s) + dz * std::sin(th_s), 0,
                           -dx * std::sin(th_s) + dz * std::cos(th_s)},
              "front axle");
  check_close(k.bodies[model::body_index::front_axle].v, {param[pi::v0], 0, 0},
              "at rest in the moving frame, the axle moves with the truck");
  check_close(k.points[model::point_index::front_left_wheel].p -
                  k.points[model::point_index::front_right_wheel].p,
              {0, param[pi::track], 0}, "wheel tracks");
}

TEST_CASE("truck3d: a wheel's angular velocity is its spin about the axle's y axis") {
  namespace model = bumpwave::generated::truck3d;
  const auto& m = model::definition();
  const int n = m.free_count();
  VectorXd q = VectorXd::Zero(n), qd = VectorXd::Zero(n);
  q[model::free_index::ph] = 0.05, q[model::free_index::ph_f] = -0.02;
  qd[model::free_index::s_fl] = 17.0, qd[model::free_index::ph] = 0.3;
  auto k = m.make_kinematics();
  m.evaluate(q, qd, VectorXd::Zero(n), 0.0, m.default_parameters(), k);
  const auto& axle = k.bodies[model::body_index::front_axle];
  const auto& wheel = k.bodies[model::body_index::wheel_fl];
  check_close(wheel.w, axle.w + 17.0 * axle.R.col(1), "wheel w");
  check_close(axle.w, {0.3, 0, 0}, "axle turns with the chassis roll (pitch and yaw at zero)");
  // Roll of chassis plus axle roll, both about x: the axle's y axis is tilted by their sum.
  check_close(Vector3d(axle.R.col(1)), {0, std::cos(0.03), std::sin(0.03)}, "axle y axis");
}
