// The Fromm tyre against independent references: linear vertical stiffness and a parabolic
// pressure on a flat road, and the equivalent overlap-area model computed here by vertical
// strips over a step and the plateau's ramp.
#include "elements/fromm_tyre.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "road/profile_shapes.h"

using namespace bumpwave;

namespace {

const FrommTyreData data{0.48, 0.9e6, 1e3, 0.3, 6e6, 4e6, 0.8, 0.0};

// One wheel centre as body 0 of a one-body kinematics, at (x, z) moving with (vx, vz).
Kinematics at(double x, double z, double vx = 0, double vz = 0) {
  FrameKinematics f;
  f.R.setIdentity();
  f.p = {x, 0, z}, f.v = {vx, 0, vz}, f.a.setZero(), f.w.setZero(), f.wd.setZero();
  f.d.resize(3, 0), f.th.resize(3, 0);
  Kinematics k;
  k.bodies = {f};
  return k;
}

ContactPatch contact(const FrommTyre& tyre, double x, double z) {
  return tyre.contact(at(x, z), 0.0);
}

// Area between the undeformed circle (centre x, z; radius r) and the road, by vertical strips.
double overlap_area(const RoadProfile& road, double x, double z, double r) {
  const int strips = 20000;
  double area = 0;
  for (int i = 0; i < strips; ++i) {
    const double u = -r + (i + 0.5) * 2 * r / strips;
    const double bottom = z - std::sqrt(r * r - u * u);
    area += std::max(0.0, road.height(x + u) - bottom) * 2 * r / strips;
  }
  return area;
}

// The flat-road deflection with that overlap area: the circular segment, by bisection.
double equivalent_deflection(double area, double r) {
  double lo = 0, hi = r;
  for (int i = 0; i < 200; ++i) {
    const double d = 0.5 * (lo + hi);
    const double segment = r * r * std::acos((r - d) / r) - (r - d) * std::sqrt(2 * r * d - d * d);
    (segment < area ? lo : hi) = d;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("flat road: the vertical force is the nominal stiffness times the deflection") {
  const FrommTyre tyre("t", FrameRef::of_body(0), data, std::make_shared<FlatRoad>());
  for (double d : {0.005, 0.015, 0.027, 0.05}) {
    const ContactPatch p = contact(tyre, 0.3, data.radius - d);
    INFO("deflection " << d);
    CHECK(-p.force_on_road.z() == Approx(data.stiffness * d).epsilon(1e-4));
    CHECK(std::abs(p.force_on_road.x()) < 1e-9 * data.stiffness * d);
    CHECK(p.centre.x() == Approx(0.3).margin(1e-9));
    // The contact half-length of the circle cut by the road, within one spoke's spacing.
    const double spacing = data.radius * 2 * data.sector / (data.spokes - 1);
    CHECK(p.half_length == Approx(std::sqrt(2 * data.radius * d - d * d)).margin(0.25 * spacing));
    CHECK(p.half_width == Approx(0.15));
  }
  // Static deflection equals load over stiffness.
  const double load = 25e3;
  const ContactPatch p = contact(tyre, 0, data.radius - load / data.stiffness);
  CHECK(-p.force_on_road.z() == Approx(load).epsilon(1e-4));
}

TEST_CASE("flat road: the contact pressure is parabolic along the contact") {
  const FrommTyre tyre("t", FrameRef::of_body(0), data, std::make_shared<FlatRoad>());
  const double d = 0.027,
               a = std::sqrt(2 * data.radius * d - d * d);  // where the circle meets the road
  const ContactPatch p = contact(tyre, 0, data.radius - d);
  REQUIRE(p.x.size() > 20);
  // Load per unit length: each spoke's load over its spacing along the road.
  double peak = 0;
  for (std::size_t i = 1; i + 1 < p.x.size(); ++i)
    peak = std::max(peak, p.load[i] / (0.5 * (p.x[i + 1] - p.x[i - 1])));
  for (std::size_t i = 1; i + 1 < p.x.size(); ++i) {
    const double q = p.load[i] / (0.5 * (p.x[i + 1] - p.x[i - 1]));
    INFO("x = " << p.x[i]);
    CHECK(q / peak == Approx(1 - p.x[i] * p.x[i] / (a * a)).margin(0.02));
  }
  // And its resultant, (4/3) a q_max for a parabola, is the load.
  CHECK(4.0 / 3.0 * a * peak == Approx(-p.force_on_road.z()).epsilon(0.02));
}

TEST_CASE("rolling quasi-statically over a step and a ramp follows the overlap-area model") {
  const double d0 = 0.027, z = data.radius - d0;
  const auto step = std::make_shared<StepOrCleat>(0.0, 0.02, 0.0);
  const auto ramp = std::make_shared<TrapezoidBump>(0.0, 0.054, 0.4, 0.9, 0.4);
  for (const auto& road :
       {std::shared_ptr<const RoadProfile>(step), std::shared_ptr<const RoadProfile>(ramp)}) {
    const FrommTyre tyre("t", FrameRef::of_body(0), data, road);
    for (double x = -0.5; x <= 0.6; x += 0.05) {
      const ContactPatch p = contact(tyre, x, z);
      const double reference =
          data.stiffness *
          equivalent_deflection(overlap_area(*road, x, z, data.radius), data.radius);
      INFO("x = " << x << ": normal load " << -p.force_on_road.z() << " N, overlap-area model "
                  << reference << " N");
      CHECK(p.force_on_road.norm() == Approx(reference).epsilon(0.02).margin(50));
    }
  }
  // Climbing the step pushes the wheel back, against the travel.
  const FrommTyre on_step("t", FrameRef::of_body(0), data, step);
  CHECK(contact(on_step, -0.1, z).force_on_road.x() > 1000);
}

TEST_CASE("no force while airborne, and the damping never pulls") {
  const FrommTyre tyre("t", FrameRef::of_body(0), data, std::make_shared<FlatRoad>());
  CHECK_FALSE(contact(tyre, 0, data.radius + 0.001).in_contact);
  CHECK(contact(tyre, 0, data.radius + 0.001).force_on_road.norm() == 0);
  // Leaving the road fast: the spring's small force would be outweighed by the damper.
  const ContactPatch p = tyre.contact(at(0, data.radius - 1e-4, 0, 5.0), 0);
  CHECK(p.force_on_road.z() <= 0);
}
