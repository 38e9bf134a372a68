// The spectral elements against checks by hand: the GLL basis's exactness, the node count of
// a conforming mesh, the matrix-free stiffness on rigid motions and linear fields (patch test),
// its symmetry and diagonal, the mass, the viscoelastic fit, Boussinesq's settlement, stepping
// from the static state, and load cases stepped together.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "boussinesq_settlement.h"
#include "loads/surface_load.h"
#include "spectral_test_fields.h"
#include "stepping/explicit_stepper.h"
#include "stepping/ground_model.h"
#include "stepping/stable_time_step.h"
#include "stepping/static_solve.h"

using namespace soil;
using namespace soil::testing;

namespace {

NodalMesh small_mesh(int order, double radius = 6, double size = 1.5, bool half = false) {
  MeshSpec s;
  s.radius = radius, s.element_size = size, s.half = half;
  return make_nodal_mesh(make_hemisphere_mesh(s), order);
}

}  // namespace

TEST_CASE("GLL basis: quadrature exact to degree 2p - 1, derivatives and interpolation exact") {
  for (int p = 1; p <= 8; ++p) {
    const GllBasis b = make_gll_basis(p);
    INFO("order " << p);
    for (int degree = 0; degree <= 2 * p - 1; ++degree) {
      double sum = 0;
      for (int i = 0; i <= p; ++i) sum += b.weights[i] * std::pow(b.points[i], degree);
      CHECK(sum == Approx(degree % 2 ? 0.0 : 2.0 / (degree + 1)).margin(1e-13));
    }
    for (int i = 0; i <= p; ++i) {
      double d = 0;
      for (int j = 0; j <= p; ++j) d += b.derivative(i, j) * std::pow(b.points[j], p);
      CHECK(d == Approx(p * std::pow(b.points[i], p - 1)).margin(1e-12));
      CHECK(b.points[i] == -b.points[p - i]);  // exactly symmetric
    }
    const Eigen::VectorXd l = b.values_at(0.3141);
    double interpolated = 0;
    for (int j = 0; j <= p; ++j) interpolated += l[j] * std::pow(b.points[j], p);
    CHECK(interpolated == Approx(std::pow(0.3141, p)).margin(1e-13));
  }
}

TEST_CASE("spectral mesh: one node per vertex, p-1 per edge, (p-1)^2 per face, (p-1)^3 per cell") {
  // The topological count itself, on one cube of order 3: 8 + 12 * 2 + 6 * 4 + 8 = 64 = 4^3.
  HexMesh cube;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) cube.nodes.emplace_back(i, j, k);
  cube.elements.push_back({0, 1, 3, 2, 4, 5, 7, 6});
  CHECK(gll_node_count(cube, 3) == 64);
  for (int p : {2, 4}) {
    const NodalMesh m = small_mesh(p);
    // The nodes the coordinates' matching found, against the count from the topology.
    const std::size_t expected = gll_node_count(m.hex, p);
    CHECK(m.nodes.size() == expected);
    for (std::size_t i = 0; i < m.hex.nodes.size(); ++i) CHECK(m.nodes[i] == m.hex.nodes[i]);
    for (const auto& f : m.surface_nodes)
      for (int id : f) CHECK(std::abs(m.nodes[id].z()) < 1e-12);
  }
}

TEST_CASE("spectral stiffness: rigid motions give no force, linear fields only border tractions") {
  const NodalMesh m = small_mesh(4);
  const double lambda = ground.lame_lambda(), mu = ground.shear_modulus();
  const ElasticOperator K(m, [&](const Eigen::Vector3d&) {
    return PointMaterial{lambda, mu, ground.density, 1};
  });
  Eigen::VectorXd y;
  const double scale = mu * 6;  // a force scale: stress mu times a length
  for (const auto& motion : std::vector<std::function<Eigen::Vector3d(const Eigen::Vector3d&)>>{
           [](const Eigen::Vector3d&) { return Eigen::Vector3d(1, -2, 0.5); },
           [](const Eigen::Vector3d& x) { return Eigen::Vector3d(0.1, 0.3, -0.2).cross(x); }}) {
    K.apply(field(m, motion), y);
    CHECK(y.cwiseAbs().maxCoeff() < 1e-11 * scale);
  }
  // A uniform strain: every node inside the body is in equilibrium, and the strain energy is
  // sigma : eps times the volume (the trilinear cells' exactly, from the hexahedra's masses).
  Eigen::Matrix3d A;
  A << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, 0, 7e-4, 1.5e-3;
  const Eigen::VectorXd u =
      field(m, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(A * x); });
  K.apply(u, y);
  std::vector<bool> outside(m.nodes.size(), false);
  for (const auto& f : m.surface_nodes)
    for (int id : f) outside[id] = true;
  for (const auto& f : m.border_nodes)
    for (int id : f) outside[id] = true;
  double interior = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!outside[i]) interior = std::max(interior, y.segment<3>(3 * i).cwiseAbs().maxCoeff());
  const Eigen::Matrix3d eps = 0.5 * (A + A.transpose());
  const Eigen::Matrix3d sigma = lambda * eps.trace() * Eigen::Matrix3d::Identity() + 2 * mu * eps;
  const double volume = cells_volume(m.hex);
  CHECK(interior < 1e-10 * scale * 1e-3);
  CHECK(u.dot(y) == Approx((sigma.array() * eps.array()).sum() * volume).epsilon(1e-10));
  CHECK(K.lumped_mass().sum() / 3 == Approx(ground.density * volume).epsilon(1e-12));
}

TEST_CASE("spectral stiffness: symmetric, and its diagonal is e_i' K e_i") {
  const NodalMesh m = small_mesh(3, 5, 1.5, true);
  const ElasticOperator K(m, [&](const Eigen::Vector3d& p) {
    return PointMaterial{ground.lame_lambda() * (1 - 0.05 * p.z()),
                         ground.shear_modulus() * (1 - 0.1 * p.z()), ground.density, 1};
  });
  const Eigen::VectorXd x = Eigen::VectorXd::Random(K.dofs()),
                        z = Eigen::VectorXd::Random(K.dofs());
  Eigen::VectorXd kx, kz;
  K.apply(x, kx), K.apply(z, kz);
  CHECK(z.dot(kx) == Approx(x.dot(kz)).epsilon(1e-12));
  const Eigen::VectorXd d = K.diagonal();
  for (int i : {0, 7, 101, 555, K.dofs() - 1}) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(K.dofs()), ke;
    e[i] = 1;
    K.apply(e, ke);
    CHECK(d[i] == Approx(ke[i]).epsilon(1e-12));
  }
}

TEST_CASE("viscoelastic damping: near-constant Q over the band, the given speed at its centre") {
  const ViscoelasticDamping d = fit_constant_q(0.02, 1, 50);
  for (double f = 1; f <= 50; f *= 1.1) {
    INFO("f = " << f << " Hz");
    CHECK(d.ratio_at(f) == Approx(0.02).epsilon(0.03));
  }
  // Half the weights, half the damping (first order in 1/Q), as each layer's scale assumes.
  CHECK(d.ratio_at(7, 0.5) == Approx(0.01).epsilon(0.03));
  // Relaxed below unrelaxed, the given modulus between them.
  CHECK(d.weight_sum() > 0);
  CHECK(d.unrelaxed_factor() > 1);
  CHECK(d.unrelaxed_factor() * (1 - d.weight_sum()) < 1);
  CHECK_FALSE(fit_constant_q(0, 1, 50).active());
}

TEST_CASE(
    "viscoelastic damping: the given speed at the reference frequency, dispersion as constant Q") {
  ViscoelasticDamping d = fit_constant_q(0.02, 1, 50);
  CHECK(d.speed_ratio(d.reference_frequency) == Approx(1).epsilon(1e-12));
  d.reference_frequency = 20;  // a site characterised by its 20 Hz waves
  CHECK(d.speed_ratio(20) == Approx(1).epsilon(1e-12));
  CHECK(d.speed_ratio(5) < 1);
  // Kjartansson's constant-Q solid: c(f2) / c(f1) = (f2 / f1)^gamma, gamma = atan(1/Q) / pi
  // (independent of the mechanisms' fit): 5.10 % from 1 to 50 Hz at xi 0.02. Three mechanisms
  // give 5.53 % (their Q dips between the relaxation frequencies), 2.37 % for 2.24 % from 7 to
  // 40 Hz: within 10 % of the ideal dispersion.
  const double gamma = std::atan(2 * 0.02) / std::numbers::pi;
  for (const auto& [f1, f2] : {std::pair{1.0, 50.0}, {2.0, 20.0}, {7.0, 40.0}}) {
    INFO(f1 << " to " << f2 << " Hz");
    CHECK(d.speed_ratio(f2) / d.speed_ratio(f1) - 1 ==
          Approx(std::pow(f2 / f1, gamma) - 1).epsilon(0.10));
  }
}

TEST_CASE("spectral elements: static settlement follows Boussinesq within 2 %") {
  // w(r) = P (1 - nu) / (2 pi G r) on an elastic half-space under a point load; the infinite
  // elements carry the ground beyond R = 8 m. Measured (order 4, 1 m cells): -1.9, 0.0, 0.0 %
  // at 1, 2, 3 m; order 2: -9.3, +0.5, -0.2 %; 0.5 m cells, order 4: +0.07, +0.02, +0.01 %.
  for (const auto& s :
       soil::testing::boussinesq_settlements(small_mesh(4, 8, 1.0), {1.0, 2.0, 3.0})) {
    INFO("r = " << s.r << " m: settlement " << s.computed << " m, Boussinesq " << s.boussinesq
                << " m");
    CHECK(s.computed == Approx(s.boussinesq).epsilon(0.02));
  }
}

namespace {

// A damped half hemisphere (R = 6 m, 1.5 m cells, order 4) and a patch load on its surface.
struct HalfModel {
  GroundModel model{small_mesh(4, 6, 1.5, true), SoilProfile({}, ground), 50};
  CaseMatrix load(double half_size, double force) const {
    SurfaceLoadIntegrator surface(model.mesh().hex.surface, 8, 0.0);
    surface.use_gll_faces(model.mesh().surface_nodes, model.mesh().basis);
    CaseMatrix f = CaseMatrix::Zero(model.dofs(), 1);
    surface.add({0, 0, half_size, half_size, force, 0, 0}, f.col(0));
    return f;
  }
};

}  // namespace

TEST_CASE("spectral elements: from the static state under a steady load, no shock") {
  // With the damped ground's memory variables at rest and the border's reaction held.
  const HalfModel half;
  const GroundModel& model = half.model;
  const CaseMatrix f = half.load(0.2, 50e3);
  const CaseMatrix u0 = solve_static(model, f, 1e-10);
  const CaseMatrix held = held_border_forces(model, u0);
  const double dt = stable_time_step(model);
  auto peak_speed = [&](bool hold) {
    double peak = 0;
    step_central_differences(
        model, dt, 300 * dt,
        [&](double, CaseMatrix& forces) {
          forces += f;
          if (hold) forces += held;
        },
        [&](const SteppingState& s) { peak = std::max(peak, s.v.cwiseAbs().maxCoeff()); }, u0);
    return peak;
  };
  const double held_peak = peak_speed(true), free_peak = peak_speed(false);
  const double scale = u0.cwiseAbs().maxCoeff() * ground.shear_wave_speed / 1.5;
  INFO("peak speed " << held_peak << " m/s held, " << free_peak << " m/s not; scale " << scale);
  CHECK(held_peak < 1e-6 * scale);
  CHECK(free_peak > 1e-3 * scale);
}

TEST_CASE("spectral elements: load cases stepped together are independent and linear") {
  const HalfModel half;
  const GroundModel& model = half.model;
  const CaseMatrix pulse = half.load(0.25, 1000);
  const double T = 0.03;
  CaseMatrix first, second;
  step_central_differences(
      model, stable_time_step(model), 0.05,
      [&](double t, CaseMatrix& f) {
        if (t >= T) return;
        const double shape = std::pow(std::sin(std::numbers::pi * t / T), 2);
        f.col(0) += shape * pulse.col(0);
        f.col(1) += 2.5 * shape * pulse.col(0);
      },
      [&](const SteppingState& s) { first = s.v.col(0), second = s.v.col(1); },
      CaseMatrix::Zero(model.dofs(), 2));
  CHECK(first.cwiseAbs().maxCoeff() > 0);
  CHECK((second - 2.5 * first).cwiseAbs().maxCoeff() <= 1e-12 * second.cwiseAbs().maxCoeff());
}
