// Force laws and the geometry of axial elements, against hand computations.
#include "elements/axial_element.h"

#include <catch2/catch.hpp>

using namespace bumpwave;

namespace {

// Two bodies as frames: A rotated about y by `pitch`, B translated.
Kinematics two_frames(double pitch, const Eigen::Vector3d& pa, const Eigen::Vector3d& pb,
                      const Eigen::Vector3d& va, const Eigen::Vector3d& vb, double pitch_rate) {
  FrameKinematics f;
  f.R.setIdentity();
  f.a.setZero(), f.w.setZero(), f.wd.setZero();
  f.d.resize(3, 0), f.th.resize(3, 0);
  Kinematics k;
  k.bodies = {f, f};
  k.bodies[0].R = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  k.bodies[0].p = pa, k.bodies[0].v = va, k.bodies[0].w = {0, pitch_rate, 0};
  k.bodies[1].p = pb, k.bodies[1].v = vb;
  return k;
}

}  // namespace

TEST_CASE("laws: linear, tabulated with end slopes, one-sided bump stop") {
  CHECK(linear_spring_damper(1000, 50, 200)->force(0.01, 0.2) == Approx(200 - 10 - 10));
  // Force-deflection over the compression d = -e: soft (5 kN/m) in compression, stiff
  // (20 kN/m) in extension; a damper of 10 N s/m.
  const SpringDamper table(ResponseCurve::table({-0.1, 0.0, 0.1}, {-2000, 0, 500}, "spring"),
                           ResponseCurve::linear(10), 0);
  CHECK(table.force(0.05, 0) == Approx(-1000));  // halfway up the stiff segment
  CHECK(table.force(-0.05, 0) == Approx(250));   // halfway down the soft one
  CHECK(table.force(0.2, 0) == Approx(-4000));   // extrapolated with the end slope
  CHECK(table.force(0, 1) == Approx(-10));
  CHECK_THROWS_WITH(ResponseCurve::table({0, 0}, {1, 2}, "spring"),
                    Catch::Contains("spring: the first values must increase"));
  const BumpStop stop(0.02, 1e5, 100);
  CHECK(stop.force(-0.01, 0) == 0);             // compressed less than the gap
  CHECK(stop.force(-0.03, 0) == Approx(1000));  // 10 mm into the stop
  CHECK(stop.force(-0.021, 5.0) == 0);          // never pulls while opening fast
}

TEST_CASE("a spring between two points pushes them apart along their line, with its power") {
  const Kinematics k = two_frames(0, {0, 0, 0}, {3, 0, 4}, {0, 0, 0}, {0.3, 0, 0.4}, 0);
  const auto e = AxialElement::between_points("s", FrameRef::of_body(0), FrameRef::of_body(1), 4.0,
                                              linear_spring_damper(100, 10, 0));
  BodyEfforts efforts(2);
  const ElementOutput out = e->apply(k, 0, efforts);
  // Length 5, extension 1, rate 0.5: N = -100 - 5 (pulling together).
  CHECK(out.force == Approx(-105));
  CHECK((efforts.force[1] - Eigen::Vector3d(-105 * 0.6, 0, -105 * 0.8)).norm() < 1e-12);
  CHECK((efforts.force[0] + efforts.force[1]).norm() < 1e-12);
  CHECK(out.power == Approx(-105 * 0.5));
}

TEST_CASE("a strut along a body axis measures along that axis and turns with the body") {
  const double pitch = 0.1;
  const Kinematics k = two_frames(pitch, {0, 0, 0}, {0.2, 0, -0.5}, {0, 0, 0}, {0, 0, 0}, 2.0);
  const auto e =
      AxialElement::along_axis("strut", FrameRef::of_body(0), FrameRef::of_body(1),
                               Eigen::Vector3d(0, 0, -1), 0.4, linear_spring_damper(1000, 100, 0));
  BodyEfforts efforts(2);
  const ElementOutput out = e->apply(k, 0, efforts);
  const Eigen::Vector3d u = k.bodies[0].R * Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector3d r(0.2, 0, -0.5);
  const double extension = u.dot(r) - 0.4;
  const double rate = Eigen::Vector3d(0, 2.0, 0).cross(u).dot(r);  // only the axis turns
  CHECK(out.force == Approx(-1000 * extension - 100 * rate));
  CHECK((efforts.force[1] - out.force * u).norm() < 1e-9);
  // The guide in A takes the couple of the offset forces: the pair's net moment about A's
  // origin vanishes, and the element's power is N de/dt (it is conservative).
  CHECK((efforts.moment[0] + r.cross(efforts.force[1])).norm() < 1e-9);
  CHECK(efforts.moment[0].norm() > 1);
  CHECK(out.power == Approx(out.force * rate));
}
