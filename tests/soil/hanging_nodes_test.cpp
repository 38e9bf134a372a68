// The coarsened mesh's hanging nodes against checks by hand: they lie on the coarse faces and
// reproduce any linear field (continuity), the constrained stiffness passes the patch test
// (a uniform strain leaves every inner node in equilibrium, its energy sigma : eps V) and is
// symmetric, and the mass, lumped onto the free nodes, is the body's.
// On a layered site, the PPV as on the conforming mesh and within the bar of one order higher.
#include <catch2/catch.hpp>
#include <functional>
#include <random>

#include "simulation/simulation.h"
#include "spectral_test_fields.h"
#include "stepping/explicit_stepper.h"
#include "stepping/ground_model.h"
#include "stepping/stable_time_step.h"
#include "stepping/static_solve.h"

using namespace soil;
using namespace soil::testing;

namespace {

// One level (R = 12 m, 1.5 m cells, coarser below 2.7 m) or two (R = 20 m, 1 m cells, coarser
// below 2 m and again below 4 m).
MeshSpec coarsened_spec(bool half, int levels) {
  MeshSpec s;
  s.half = half, s.core_fraction = 0.4;
  if (levels == 1)
    s.radius = 12, s.element_size = 1.5, s.coarsening_depths = {2.5}, s.core_fraction = 0.45;
  else
    s.radius = 20, s.element_size = 1, s.coarsening_depths = {2, 4};
  s.path_bands = {{0.5, 1.2}}, s.path_split = 2;  // split lines meet the coarse cells too
  return s;
}

NodalMesh coarsened_mesh(bool half, int order = 4, int levels = 1) {
  return make_nodal_mesh(make_hemisphere_mesh(coarsened_spec(half, levels)), order);
}

}  // namespace

TEST_CASE("coarsened mesh: fewer cells, and each hanging node the coarse face's interpolation") {
  for (int levels : {1, 2})
    for (bool half : {false, true})
      for (int order : {3, 4}) {
        INFO(levels << " levels, " << (half ? "half" : "whole") << " hemisphere, order " << order);
        const NodalMesh m = coarsened_mesh(half, order, levels);
        MeshSpec fine = coarsened_spec(half, levels);
        fine.coarsening_depths.clear();
        REQUIRE(m.hex.coarsened_below.size() == std::size_t(levels));
        CHECK(m.hex.coarsened_below[0] == Approx(levels == 1 ? 2.7 : 2.0));
        if (levels == 2) CHECK(m.hex.coarsened_below[1] == Approx(4.0));
        CHECK(m.elements() < 0.8 * hemisphere_element_count(fine));
        REQUIRE(m.hanging.size() > 100);
        // Positions are a linear field: each hanging node's interpolation of its masters'
        // positions is its own (it lies on the coarse face's map), to round-off.
        double worst = 0, weight_error = 0;
        for (const HangingNode& h : m.hanging) {
          Eigen::Vector3d x = Eigen::Vector3d::Zero();
          double sum = 0;
          for (std::size_t i = 0; i < h.masters.size(); ++i)
            x += h.weights[i] * m.nodes[h.masters[i]], sum += h.weights[i];
          worst = std::max(worst, (x - m.nodes[h.node]).norm());
          weight_error = std::max(weight_error, std::abs(sum - 1));
        }
        CHECK(worst < 1e-9 * m.hex.radius);
        CHECK(weight_error < 1e-12);
        // No surface node hangs (the loads and receivers act there on free nodes).
        std::vector<char> hanging(m.nodes.size(), 0);
        for (const HangingNode& h : m.hanging) hanging[h.node] = 1;
        for (const auto& f : m.surface_nodes)
          for (int id : f) CHECK(!hanging[id]);
      }
}

TEST_CASE("coarsened mesh: uniform strain in equilibrium inside, its energy and mass the body's") {
  for (int levels : {1, 2}) {
    INFO(levels << " levels");
    const NodalMesh m = coarsened_mesh(false, 4, levels);
    const double lambda = ground.lame_lambda(), mu = ground.shear_modulus();
    const ElasticOperator K(m, [&](const Eigen::Vector3d&) {
      return PointMaterial{lambda, mu, ground.density, 1};
    });
    Eigen::Matrix3d A;
    A << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, 0, 7e-4, 1.5e-3;
    const Eigen::VectorXd u =
        field(m, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(A * x); });
    Eigen::VectorXd y;
    K.apply(u, y);
    std::vector<char> outside(m.nodes.size(), 0), hanging(m.nodes.size(), 0);
    for (const auto& f : m.surface_nodes)
      for (int id : f) outside[id] = 1;
    for (const auto& f : m.border_nodes)
      for (int id : f) outside[id] = 1;
    for (const HangingNode& h : m.hanging) hanging[h.node] = 1;
    // Without the hanging nodes' shares passed to their masters, the masters on the coarse faces
    // would carry the fine side's missing half of the traction: of order mu eps h^2.
    double interior = 0, on_hanging = 0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const double f = y.segment<3>(3 * i).cwiseAbs().maxCoeff();
      if (hanging[i])
        on_hanging = std::max(on_hanging, f);
      else if (!outside[i])
        interior = std::max(interior, f);
    }
    const double scale = mu * 1e-3 * 1.5 * 1.5;  // (1 m cells: the bar is stricter)
    CHECK(interior < 1e-9 * scale);
    CHECK(on_hanging == 0);
    const Eigen::Matrix3d eps = 0.5 * (A + A.transpose());
    const Eigen::Matrix3d sigma = lambda * eps.trace() * Eigen::Matrix3d::Identity() + 2 * mu * eps;
    const double volume = cells_volume(m.hex);
    CHECK(u.dot(y) == Approx((sigma.array() * eps.array()).sum() * volume).epsilon(1e-10));
    CHECK(K.lumped_mass().sum() / 3 == Approx(ground.density * volume).epsilon(1e-12));
    for (const HangingNode& h : m.hanging) CHECK(K.lumped_mass()[3 * h.node] == 0);
  }
}

TEST_CASE("coarsened mesh: the constrained stiffness is symmetric") {
  const NodalMesh m = coarsened_mesh(true);
  const ElasticOperator K(m, [&](const Eigen::Vector3d& p) {
    return PointMaterial{ground.lame_lambda() * (1 - 0.02 * p.z()), ground.shear_modulus(),
                         ground.density, 1};
  });
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  CaseMatrix a(3 * m.nodes.size(), 1), b(3 * m.nodes.size(), 1);
  for (Eigen::Index i = 0; i < a.rows(); ++i) a(i, 0) = uniform(random), b(i, 0) = uniform(random);
  fill_hanging(m.hanging, a);
  fill_hanging(m.hanging, b);
  Eigen::VectorXd Ka, Kb;
  K.apply(Eigen::VectorXd(a.col(0)), Ka);
  K.apply(Eigen::VectorXd(b.col(0)), Kb);
  CHECK(b.col(0).dot(Ka) == Approx(a.col(0).dot(Kb)).epsilon(1e-11));
  CHECK(a.col(0).dot(Ka) > 0);
}

namespace {

// The vector PPV at 4, 8 and 11 m of a Hann pulse on 2 m of c_s 150 m/s over a half-space of
// 400 m/s, f_max 40 Hz, 3 m cells (coarsened below 7.2 m by default).
std::vector<double> layered_ppv(int order, const std::string& coarsening) {
  const std::string json = R"({
    "site": {"layers": [{"thickness": 2, "cs": 150, "nu": 0.3333, "rho": 1800, "damping": 0.03}],
             "halfspace": {"cs": 400, "nu": 0.3333, "rho": 2000, "damping": 0.02}},
    "domain": {"shape": "hemisphere", "radius": 24},
    "resolution": {"fmax": 40, "element_size": 3, "order": )" +
                           std::to_string(order) + coarsening + R"(},
    "time": {"duration": 0.2},
    "load": {"pulse": {"kind": "hann", "amplitude": 10000, "duration": 0.03, "half_size": 0.5}},
    "receivers": {"points": [[4, 0], [8, 0], [11, 0]]}
  })";
  const PreparedRun prepared = prepare(parse_run_description(json, "layered.json"));
  if (coarsening.empty()) {
    REQUIRE(prepared.mesh.coarsened_below.size() == 1);
    REQUIRE(prepared.mesh.coarsened_below[0] == Approx(7.2));
  }
  const Receivers r = simulate(prepared, {.progress = false, .output_directory = ""}).at(0);
  std::vector<double> ppv;
  for (std::size_t i = 0; i < r.size(); ++i) ppv.push_back(r.ppv(i)[3]);
  return ppv;
}

}  // namespace

TEST_CASE("coarsened mesh: a layered site's PPV as on the conforming mesh, and converged") {
  const std::vector<double> coarse = layered_ppv(4, ""),
                            conforming = layered_ppv(4, R"(, "coarsening_depth": 0)"),
                            reference = layered_ppv(5, R"(, "coarsening_depth": 0)");
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    INFO("receiver " << i << ": coarsened " << coarse[i] << ", conforming " << conforming[i]
                     << ", order 5 " << reference[i]);
    CHECK(std::abs(coarse[i] / conforming[i] - 1) < 0.01);
    CHECK(std::abs(coarse[i] / reference[i] - 1) < 0.025);
  }
}
