// Vehicle solvers against independent references: the quarter car's closed-form
// frequencies, the FL6's hand statics and an independent linear model of its data.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "equations_of_motion.h"
#include "fl6_planar_model.h"
#include "integrator.h"
#include "modes.h"
#include "statics.h"
#include "vehicles.h"

using namespace bumpwave;

namespace {

std::vector<double> sorted_eigenfrequencies_hz(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s(K, M);
  std::vector<double> f;
  for (Eigen::Index i = 0; i < s.eigenvalues().size(); ++i)
    f.push_back(std::sqrt(s.eigenvalues()[i]) / (2 * std::numbers::pi));
  return f;
}

struct Settled {
  VehicleModel model;
  Eigen::VectorXd q;
};

Settled settle(const VehicleDescription& d, const Eigen::VectorXd& parameters) {
  VehicleModel model = build_vehicle(d, parameters);
  Workspace ws(model);
  Eigen::VectorXd q = solve_statics(model, ws, 0.0, Eigen::VectorXd::Zero(model.free_count())).q;
  return {std::move(model), q};
}

}  // namespace

TEST_CASE("quarter car: natural frequencies of the two-mass closed form") {
  const VehicleDescription d = vehicles::quarter_car();
  const Eigen::VectorXd p = testing::with(d.model, {{"c_s", 0.0}, {"c_t", 0.0}});
  const double ms = p[0], mu = p[1], ks = p[3], kt = p[5];
  // det(K - w^2 M) = 0 for M = diag(mu, ms), K = [[ks + kt, -ks], [-ks, ks]].
  const double b = ks / ms + (ks + kt) / mu, c = ks * kt / (ms * mu);
  const double low = std::sqrt((b - std::sqrt(b * b - 4 * c)) / 2) / (2 * std::numbers::pi);
  const double high = std::sqrt((b + std::sqrt(b * b - 4 * c)) / 2) / (2 * std::numbers::pi);
  Settled s = settle(d, p);
  Workspace ws(s.model);
  const auto m = modes(linearise(s.model, ws, 0.0, s.q));
  CHECK(m[0].frequency_hz == Approx(low).epsilon(1e-6));
  CHECK(m[1].frequency_hz == Approx(high).epsilon(1e-6));
  // Static deflections: the tyre carries both masses; the preloaded spring keeps its length.
  const double g = p[9];
  CHECK(s.q[0] == Approx(-(ms + mu) * g / kt).epsilon(1e-6));
  CHECK(s.q[1] == Approx(s.q[0]).epsilon(1e-6));
}

TEST_CASE("FL6: static axle loads equal the hand statics of the reference data within 1 %") {
  // Lever rule about the axles over every mass, from the FL6 data (docs/vehicles.md).
  const double g = 9.81;
  const struct {
    double mass, x;
  } masses[] = {{10500, -3.0}, {1000, -0.2}, {550, 0.0}, {1100, -4.5}};
  double total = 0, moment_about_rear = 0;
  for (const auto& m : masses) total += m.mass * g, moment_about_rear += m.mass * g * (m.x + 4.5);
  const double front = moment_about_rear / 4.5, rear = total - front;
  CHECK(front == Approx(49e3).epsilon(0.01));  // the reference's "about 49 kN"
  CHECK(rear == Approx(80e3).epsilon(0.01));   // and "about 80 kN"

  const VehicleDescription d = vehicles::fl6_planar();
  Settled s = settle(d, d.model.default_parameters());
  Workspace ws(s.model);
  Eigen::VectorXd f(s.model.free_count());
  residual(s.model, ws, 0.0, s.q, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), f);
  double front_tyres = 0, rear_tyres = 0;
  for (std::size_t e = 0; e < s.model.elements.size(); ++e) {
    const std::string& name = s.model.elements[e]->name();
    if (name.starts_with("front_") && name.ends_with("_tyre")) front_tyres += ws.outputs[e].force;
    if (name.starts_with("rear_") && name.ends_with("_tyre")) rear_tyres += ws.outputs[e].force;
  }
  CHECK(front_tyres == Approx(front).epsilon(0.01));
  CHECK(rear_tyres == Approx(rear).epsilon(0.01));
  // Static tyre deflections as the reference gives them: about 27 mm front, 22 mm rear.
  CHECK(front / 1.8e6 == Approx(0.027).epsilon(0.03));
  CHECK(rear / 3.6e6 == Approx(0.022).epsilon(0.03));
}

namespace {

// Independent linear model of the FL6 data in absolute coordinates
// x = (Z, pitch, Zc, pitch_c, Zf, Zr): vertical springs k with elongation g^T x, a point a
// ahead of a centre of gravity moving by -a * pitch. It leaves out the geometric stiffness of
// preloaded springs whose attachments lie above or below the centres of gravity.
std::vector<double> independent_fl6_frequencies(const Eigen::VectorXd& p) {
  namespace P = generated::fl6_planar::parameter_index;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 6), M = Eigen::MatrixXd::Zero(6, 6);
  auto spring = [&](double k, std::array<double, 6> g) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> v(g.data());
    K += k * v * v.transpose();
  };
  const double xs = p[P::x_s], xc = p[P::x_c], xr = p[P::x_r], xmf = p[P::x_mf], xmr = p[P::x_mr];
  spring(p[P::k_sf], {-1, (0 - xs), 0, 0, 1, 0});
  spring(p[P::k_sr], {-1, (xr - xs), 0, 0, 0, 1});
  spring(p[P::k_mf], {-1, (xmf - xs), 1, -(xmf - xc), 0, 0});
  spring(p[P::k_mr], {-1, (xmr - xs), 1, -(xmr - xc), 0, 0});
  spring(p[P::k_tf], {0, 0, 0, 0, 1, 0});
  spring(p[P::k_tr], {0, 0, 0, 0, 0, 1});
  // The axles' own pitch inertia turns with the chassis in the multibody model.
  M.diagonal() << p[P::m_s], p[P::Iyy_s] + 2 * p[P::I_a], p[P::m_c], p[P::Iyy_c], p[P::m_f],
      p[P::m_r];
  return sorted_eigenfrequencies_hz(K, M);
}

std::vector<Mode> fl6_modes(const Eigen::VectorXd& p) {
  Settled s = settle(vehicles::fl6_planar(), p);
  Workspace ws(s.model);
  return modes(linearise(s.model, ws, 0.0, s.q));
}

}  // namespace

TEST_CASE("FL6: with all attachments at one height, modes equal an independent linear model") {
  // Centres of gravity, mounts and axles at one height leave the preloads no lever arm, so
  // no geometric stiffness: the multibody model and the linear model must agree closely.
  const double h = 1.2;
  const Eigen::VectorXd p =
      testing::with(vehicles::fl6_planar().model,
                    {{"z_s0", h}, {"z_c0", h}, {"z_m0", h}, {"z_a0", h}, {"r0", h}});
  const auto m = fl6_modes(p);
  const std::vector<double> expected = independent_fl6_frequencies(p);
  for (int i = 0; i < 6; ++i) {
    INFO("mode " << i + 1);
    CHECK(m[i].frequency_hz == Approx(expected[i]).epsilon(1e-4));
  }
}

TEST_CASE("FL6: with gravity, modes lie in the expected bands near the linear model") {
  const Eigen::VectorXd p = vehicles::fl6_planar().model.default_parameters();
  const auto m = fl6_modes(p);
  const std::vector<double> expected = independent_fl6_frequencies(p);
  REQUIRE(m.size() == 6);
  for (int i = 0; i < 6; ++i) {
    INFO("mode " << i + 1 << ": " << m[i].frequency_hz << " Hz, linear model " << expected[i]
                 << " Hz");
    const bool body_mode = i < 4;
    CHECK(m[i].frequency_hz > (body_mode ? 1.0 : 9.0));
    CHECK(m[i].frequency_hz < (body_mode ? 2.5 : 12.0));
    // The cab stands on preloaded mounts 0.45 m below its centre of gravity, an inverted
    // pendulum that softens its pitch by about W h: a few per cent, and never stiffer.
    CHECK(m[i].frequency_hz == Approx(expected[i]).epsilon(0.04));
    CHECK(m[i].frequency_hz <= expected[i] * (1 + 1e-4));
  }
}

TEST_CASE("FL6: the solution converges as the tolerances tighten") {
  const VehicleDescription d = vehicles::fl6_planar();
  Settled s = settle(d, d.model.default_parameters());
  Eigen::VectorXd q0 = s.q;
  q0[generated::fl6_planar::free_index::z_s] += 0.02;  // released 20 mm high
  q0[generated::fl6_planar::free_index::th_c] += 0.01;
  auto state_at_end = [&](double rtol) {
    Workspace ws(s.model);
    IntegrationOptions o;
    o.duration = 1.0, o.output_rate = 10, o.relative_tolerance = rtol,
    o.absolute_tolerance = rtol * 1e-2;
    Eigen::VectorXd end;
    integrate(s.model, ws, q0, Eigen::VectorXd::Zero(6), o,
              [&](double, const Eigen::VectorXd& q, auto&, auto&, auto&) { end = q; });
    return end;
  };
  const Eigen::VectorXd reference = state_at_end(1e-11);
  double previous = 1e300;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    const double error = (state_at_end(rtol) - reference).cwiseAbs().maxCoeff();
    INFO("rtol " << rtol << ": error " << error);
    CHECK(error < previous);
    previous = error;
  }
  CHECK(previous < 1e-7);
}
