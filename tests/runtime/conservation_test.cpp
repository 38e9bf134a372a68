// Integration against closed forms and conservation laws: the large-amplitude pendulum's
// period (elliptic integral), energy, and a heavy top's energy and vertical angular momentum.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "declared_vehicle.h"
#include "equations_of_motion.h"
#include "integrator.h"
#include "truck3d_model.h"
#include "vehicles.h"

using namespace bumpwave;

namespace {

// Complete elliptic integral of the first kind K(k), by the arithmetic-geometric mean.
double elliptic_k(double k) {
  double a = 1, b = std::sqrt(1 - k * k);
  for (int i = 0; i < 40; ++i) std::tie(a, b) = std::pair(0.5 * (a + b), std::sqrt(a * b));
  return std::numbers::pi / (2 * a);
}

}  // namespace

TEST_CASE("pendulum at 2.5 rad amplitude: period of the elliptic integral, energy conserved") {
  const auto& def = generated::pendulum::definition();
  const VehicleModel model = build_vehicle(testing::free_body(def), def.default_parameters());
  Workspace ws(model);
  const double L = model.parameters[generated::pendulum::parameter_index::L];
  const double g = model.parameters[generated::pendulum::parameter_index::g];
  const double amplitude = 2.5;
  const double exact = 4 * std::sqrt(L / g) * elliptic_k(std::sin(amplitude / 2));

  IntegrationOptions options;
  options.duration = 3.2 * exact;
  options.output_rate = 2000;
  options.relative_tolerance = 1e-10, options.absolute_tolerance = 1e-12;
  std::vector<double> upward_crossings;  // of the angle through zero
  double previous_t = 0, previous_q = amplitude, energy0 = 0, worst_drift = 0;
  integrate(model, ws, Eigen::VectorXd::Constant(1, amplitude), Eigen::VectorXd::Zero(1), options,
            [&](double t, const Eigen::VectorXd& q, auto&, auto&, const Workspace& w) {
              const double energy = kinetic_energy(model, w) + gravity_potential(model, w);
              if (t == 0) energy0 = energy;
              worst_drift = std::max(worst_drift, std::abs(energy - energy0));
              if (previous_q < 0 && q[0] >= 0)
                upward_crossings.push_back(previous_t +
                                           (t - previous_t) * -previous_q / (q[0] - previous_q));
              previous_t = t, previous_q = q[0];
            });
  REQUIRE(upward_crossings.size() >= 3);
  const double period = (upward_crossings.back() - upward_crossings.front()) /
                        static_cast<double>(upward_crossings.size() - 1);
  INFO("period " << period << " s, exact " << exact << " s (small-amplitude "
                 << 2 * std::numbers::pi * std::sqrt(L / g) << " s)");
  CHECK(period == Approx(exact).epsilon(1e-6));
  const double mgL = 1.0 * g * L;
  CHECK(worst_drift / mgL < 1e-6);
}

TEST_CASE("heavy top: energy and vertical angular momentum about the tip are conserved") {
  namespace top = generated::spinning_top;
  const auto& def = top::definition();
  const VehicleModel model = build_vehicle(testing::free_body(def), def.default_parameters());
  Workspace ws(model);
  Eigen::VectorXd q(3), v(3);
  q << 0.0, 0.4, 0.0;   // psi, theta, phi
  v << 2.0, 0.0, 60.0;  // a fast spin and some precession
  auto vertical_momentum = [&](const Workspace& w) {
    const FrameKinematics& b = w.kinematics.bodies[0];
    const Eigen::Matrix3d Phi = b.R * model.mass[0].inertia * b.R.transpose();
    return (Phi * b.w + model.mass[0].mass * b.p.cross(b.v)).z();
  };
  IntegrationOptions options;
  options.duration = 2.0;
  options.output_rate = 500;
  options.relative_tolerance = 1e-10, options.absolute_tolerance = 1e-12;
  double E0 = 0, H0 = 0, dE = 0, dH = 0, theta_min = 10, theta_max = -10;
  integrate(model, ws, q, v, options,
            [&](double t, const Eigen::VectorXd& x, auto&, auto&, const Workspace& w) {
              const double E = kinetic_energy(model, w) + gravity_potential(model, w),
                           H = vertical_momentum(w);
              if (t == 0) E0 = E, H0 = H;
              dE = std::max(dE, std::abs(E - E0)), dH = std::max(dH, std::abs(H - H0));
              theta_min = std::min(theta_min, x[1]), theta_max = std::max(theta_max, x[1]);
            });
  INFO("E0 " << E0 << " J, H0 " << H0 << " kg m^2/s; nutation " << theta_min << " to "
             << theta_max);
  CHECK(dE / std::abs(E0) < 1e-7);
  CHECK(dH / std::abs(H0) < 1e-7);
  CHECK(theta_max - theta_min > 1e-3);  // the top does nutate: the test is not trivially static
}

namespace {

// Largest |E - E0 - W| over a free motion from (q, 0), E kinetic plus gravity energy and W
// the elements' work (their reported power integrated), and the largest |W|.
std::pair<double, double> energy_imbalance(const VehicleModel& model, const Eigen::VectorXd& q,
                                           double duration) {
  Workspace ws(model);
  IntegrationOptions options;
  options.duration = duration;
  options.output_rate = 10000;
  options.relative_tolerance = 1e-10, options.absolute_tolerance = 1e-12;
  double E0 = 0, work = 0, previous_power = 0, previous_t = 0, worst = 0, scale = 0;
  integrate(model, ws, q, Eigen::VectorXd::Zero(q.size()), options,
            [&](double t, auto&, auto&, auto&, const Workspace& w) {
              double power = 0;
              for (const auto& o : w.outputs) power += o.power;
              const double E = kinetic_energy(model, w) + gravity_potential(model, w);
              if (t == 0) E0 = E;
              work += 0.5 * (power + previous_power) * (t - previous_t);  // trapezoid rule
              previous_power = power, previous_t = t;
              worst = std::max(worst, std::abs(E - E0 - work));
              scale = std::max(scale, std::abs(work));
            });
  return {worst, scale};
}

}  // namespace

TEST_CASE("energy balance: the change of kinetic and gravity energy is the elements' work") {
  const VehicleDescription quarter_car = vehicles::quarter_car();
  const VehicleModel model = build_vehicle(quarter_car, quarter_car.model.default_parameters());
  Eigen::VectorXd q(2);
  q << -0.01, 0.03;  // released from a displaced, unsettled state
  const auto [worst, scale] = energy_imbalance(model, q, 1.0);
  INFO("largest element work " << scale << " J, largest imbalance " << worst << " J");
  CHECK(scale > 10);
  CHECK(worst < 1e-4 * scale);
}

TEST_CASE("energy balance of truck3d rolling and pitching: guided struts with offset ends") {
  // Standing (v0 = 0), point tyres: the cab's mounts end on a rolled and pitched cab, so
  // their two forces are offset and the guide's couple must enter the work.
  const ModelDefinition& def = generated::truck3d::definition();
  VehicleSetup setup{testing::with(def, {{"v0", 0.0}}), nullptr, nullptr, TyreModel::point_contact};
  const VehicleModel model = build_vehicle(declared_vehicle(def), setup);
  namespace F = generated::truck3d::free_index;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.free_count());
  q[F::ph] = 0.02, q[F::ph_c] = 0.03, q[F::th_c] = -0.02, q[F::ph_f] = -0.01, q[F::z] = -0.02;
  const auto [worst, scale] = energy_imbalance(model, q, 0.5);
  INFO("largest element work " << scale << " J, largest imbalance " << worst << " J");
  CHECK(scale > 100);
  CHECK(worst < 1e-4 * scale);
}