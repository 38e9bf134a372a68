// Stiff elements stepped implicitly (stepping/implicit_elements.h): each element's assembled
// stiffness against the matrix-free kernel's product, a thin stiff layer's elements implicit
// against the same run stepped everywhere at a small step (second order), and the paved site
// against the layered half-space reference (direct stiffness method).
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "io/spectra.h"
#include "layered_halfspace.h"
#include "operator/element_stiffness.h"
#include "simulation/run_model.h"
#include "simulation/simulation.h"
#include "stepped_runs.h"

using namespace soil;
using namespace soil::testing;

// Independent of the kernel: the element matrix is summed point by point from each shape
// function's gradient; the kernel's product runs by sum factorisation.
TEST_CASE("implicit elements: an element's assembled stiffness is the kernel's product") {
  const PreparedRun p =
      prepare(parse_run_description(stiff_layer_text(R"("duration": 0.01)"), "k.json"));
  const GroundModel model(make_nodal_mesh(p.mesh, p.run.order), p.run.site, p.run.max_frequency);
  const NodalMesh& mesh = model.mesh();
  std::vector<char> hanging(mesh.nodes.size(), 0);
  for (const HangingNode& h : mesh.hanging) hanging[h.node] = 1;
  const int q = mesh.nodes_per_element();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  int checked = 0;
  for (int e = 0; e < mesh.elements() && checked < 6; e += mesh.elements() / 7) {
    bool conforming = true;
    for (int i = 0; i < q; ++i) conforming = conforming && !hanging[mesh.element_nodes[e * q + i]];
    if (!conforming) continue;
    std::vector<char> only(mesh.elements(), 0);
    only[e] = 1;
    const ElasticOperator op = model.part_stiffness(only, true);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(model.dofs()), y;
    Eigen::VectorXd local(3 * q);
    for (int i = 0; i < q; ++i)
      for (int c = 0; c < 3; ++c) {
        local[3 * i + c] = uniform(random);
        x[3 * mesh.element_nodes[e * q + i] + c] = local[3 * i + c];
      }
    op.apply(x, y);
    const Eigen::MatrixXd K = element_stiffness(mesh, e, model.material());
    const Eigen::VectorXd expected = K * local;
    Eigen::VectorXd got(3 * q);
    for (int i = 0; i < q; ++i)
      for (int c = 0; c < 3; ++c) got[3 * i + c] = y[3 * mesh.element_nodes[e * q + i] + c];
    INFO("element " << e);
    CHECK((got - expected).norm() < 1e-11 * expected.norm());
    CHECK((K - K.transpose()).norm() < 1e-12 * K.norm());
    ++checked;
  }
  CHECK(checked >= 3);
}

// The stiff layer's cells would set a step of 57 us; implicit, the others set 0.25 ms or less.
TEST_CASE("implicit elements: a stiff layer stepped implicitly follows the small step") {
  const Stepped reference = stepped_run(stiff_layer_text(R"("duration": 0.12, "step": 1e-5)"));
  REQUIRE(reference.summary.implicit_elements == 0);
  const Stepped coarse = stepped_run(
      stiff_layer_text(R"("duration": 0.12, "step": 2.5e-4, "stiff_elements": "implicit")"));
  const Stepped finer = stepped_run(
      stiff_layer_text(R"("duration": 0.12, "step": 1.25e-4, "stiff_elements": "implicit")"));
  REQUIRE(coarse.summary.implicit_elements > 0);
  REQUIRE(coarse.summary.time_step == Approx(2.5e-4));
  REQUIRE(coarse.summary.time_step > 4 * coarse.summary.stable_time_step);
  check_second_order(reference.receivers, coarse.receivers, finer.receivers, 2e-3, 0.35);
}

// The paved site of issue 23 (0.2 m of asphalt c_s 1000 and 0.3 m of base c_s 300 over c_s
// 200; Ricker 20 Hz, f_max 50, box of 24 m with its absorbing layer), implicit by itself, to
// 16 m (bench_layered_site --paved measured 0.21, 0.41, 0.52, 0.66 % RMS at 2, 4, 8, 16 m).
TEST_CASE("implicit elements: a paved site against the layered reference", "[layered]") {
  const std::vector<double> distances = {2, 4, 8, 16};
  const Stepped paved = stepped_run(
      R"({"site": {"layers": [{"thickness": 0.2, "cs": 1000, "nu": 0.35, "rho": 2300, "damping": 0},
                              {"thickness": 0.3, "cs": 300, "nu": 0.3, "rho": 2000, "damping": 0}],
                   "halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}},
          "domain": {"shape": "box", "radius": 24}, "resolution": {"fmax": 50},
          "time": {"duration": 0.2},
          "load": {"pulse": {"kind": "ricker", "frequency": 20, "amplitude": 1000, "half_size": 0.1}},
          "receivers": {"line": {"x": 0, "distances": [2, 4, 8, 16]}}})",
      0);
  REQUIRE(paved.summary.implicit_elements > 0);  // chosen by itself: the asphalt would set the step
  REQUIRE(paved.summary.time_step > 25 * paved.summary.stable_time_step);
  const auto& t = paved.receivers.times();
  const double dt = t[1] - t[0];
  const LayeredSite site{{{0.2, 1000, 0, 0.35, 2300, 0}, {0.3, 300, 0, 0.3, 2000, 0}},
                         {0, 200, 0, 1.0 / 3.0, 1800, 0}};
  const PulseSpec load{PulseShape::ricker, 1000, 0, 20, 0.1, 0};
  const auto ref = layered_surface_motion_z(site, load, distances, t, {.f_max = 80}).velocity;
  for (std::size_t k = 0; k < distances.size(); ++k) {
    const double e =
        rms_difference(bumpwave::low_pass(vertical_velocity(paved.receivers, k), dt, 50),
                       bumpwave::low_pass(ref[k], dt, 50));
    INFO("receiver at " << distances[k] << " m: RMS error " << 100 * e << " %");
    CHECK(e < 0.015);
  }
}
