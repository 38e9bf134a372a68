// The box domain (mesh/box_mesh.h, its Cartesian perfectly matched layer) through the whole
// soil step, against independent references: the two-layer site of issue 23 against the
// layered half-space (layered_halfspace.h: direct stiffness method), undamped and damped, at
// 2 m (within a wavelength of the load: the near-load refinement's) and beyond half the box;
// Lamb's problem in closed form on a homogeneous box; Boussinesq's settlement through the
// infinite elements on the box's faces. Traces low-passed alike at f_max.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "boussinesq_settlement.h"
#include "io/spectra.h"
#include "lamb_closed_form.h"
#include "layered_halfspace.h"
#include "mesh/box_mesh.h"
#include "simulation/simulation.h"

using namespace soil;

namespace {

std::vector<double> vertical(const Receivers& rec, std::size_t k, int component) {
  std::vector<double> v;
  for (const auto& m : rec.motion(k)) v.push_back(m[component]);
  return v;
}

double rms_error(const std::vector<double>& computed, const std::vector<double>& exact) {
  double misfit = 0, norm = 0;
  for (std::size_t i = 0; i < exact.size(); ++i)
    misfit += std::pow(computed[i] - exact[i], 2), norm += exact[i] * exact[i];
  return std::sqrt(misfit / norm);
}

Receivers run(const std::string& json, bool half = true) {
  const PreparedRun prepared = prepare(parse_run_description(json, "box.json"));
  REQUIRE(prepared.mesh.shape == DomainShape::box);
  REQUIRE(prepared.layout.box.half == half);
  return simulate(
             prepared,
             {.progress = false, .output_interval = 0, .output_directory = "", .limit_band = false})
      .at(0);
}

// The two-layer site: 3 m of c_s 150 over c_s 250, a Ricker of 20 Hz on a 0.2 m square, v_z at
// 2, 4, 8, 16 m; RMS errors against the reference (hysteretic, or Kjartansson's causal constant
// Q with the speeds at 7.07 Hz: soilfe's own convention, to test the engine, not the model).
// `model`: soilfe's site.damping_model; "hysteretic" is compared with the hysteretic reference.
std::vector<double> layered_errors(double xi_layer, double xi_halfspace,
                                   const std::string& model = "constant_q") {
  const std::vector<double> distances = {2, 4, 8, 16};
  const Receivers rec = run(fmt::format(
      R"({{"site": {{"layers": [{{"thickness": 3, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": {}}}],
           "halfspace": {{"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": {}}},
           "damping_model": "{}"}},
          "domain": {{"shape": "box", "radius": 24}}, "resolution": {{"fmax": 50}},
          "time": {{"duration": 0.25}},
          "load": {{"pulse": {{"kind": "ricker", "frequency": 20, "amplitude": 1000, "half_size": 0.1}}}},
          "receivers": {{"line": {{"x": 0, "distances": [2, 4, 8, 16]}}}}}})",
      xi_layer, xi_halfspace, model));
  const auto& t = rec.times();
  const double dt = t[1] - t[0];
  using namespace soil::testing;
  const LayeredSite site{{{3, 150, 0, 1.0 / 3.0, 1800, xi_layer}},
                         {0, 250, 0, 1.0 / 3.0, 1900, xi_halfspace}};
  const PulseSpec load{PulseShape::ricker, 1000, 0, 20, 0.1, 0};
  const auto ref =
      layered_surface_motion_z(
          site, load, distances, t,
          {.f_max = 80,
           .causal_reference_hz = xi_layer > 0 && model == "constant_q" ? std::sqrt(50.0) : 0})
          .velocity;
  std::vector<double> errors;
  for (std::size_t k = 0; k < distances.size(); ++k)
    errors.push_back(rms_error(bumpwave::low_pass(vertical(rec, k, 5), dt, 50),
                               bumpwave::low_pass(ref[k], dt, 50)));
  return errors;
}

}  // namespace

// Measured (order 4, 5 GLL intervals per wavelength, box of 24 m, layer 4.8 m, cells halved
// within 2.4 m of the load): undamped 1.20, 1.02, 0.78, 1.57 %; damped against the causal
// reference 1.26, 1.20, 1.13, 2.56 % (the hemisphere of R 48: 5.7, 0.6, 1.4, 1.8 % undamped).
TEST_CASE("box: the two-layer site against the layered reference, undamped, 2 to 16 m",
          "[layered]") {
  const auto e = layered_errors(0, 0);
  for (std::size_t k = 0; k < e.size(); ++k) {
    INFO("receiver " << k << ": RMS error " << 100 * e[k] << " %");
    CHECK(e[k] < 0.03);
  }
}

TEST_CASE("box: the damped two-layer site against the causal constant-Q reference", "[layered]") {
  const auto e = layered_errors(0.03, 0.02);
  for (std::size_t k = 0; k < e.size(); ++k) {
    INFO("receiver " << k << ": RMS error " << 100 * e[k] << " %");
    CHECK(e[k] < 0.035);
  }
}

// Lamb's problem (c_s 100, nu 1/3, Hann 0.08 s, f_max 20 Hz) on a box of 30 m: u_z at 5, 10,
// 20 m against Mooney's closed form. Measured: see docs/validation.md.
TEST_CASE("box: Lamb's problem at 5, 10 and 20 m on a homogeneous box") {
  constexpr double cs = 100, rho = 2000, nu = 1.0 / 3.0, T = 0.08, P = 1000, fmax = 20;
  const std::vector<double> distances = {5, 10, 20};
  const double cr = cs / lamb::rayleigh_tau(nu);
  const double duration = distances.back() / cr + 1.5 * T;
  const Receivers rec = run(fmt::format(
      R"({{"site": {{"halfspace": {{"cs": {}, "nu": {}, "rho": {}, "damping": 0}}}},
          "domain": {{"shape": "box", "radius": 30}}, "resolution": {{"fmax": {}}},
          "time": {{"duration": {}}},
          "load": {{"pulse": {{"kind": "hann", "amplitude": {}, "duration": {}, "half_size": 0.05}}}},
          "receivers": {{"points": [[5, 0], [10, 0], [20, 0]]}}}})",
      cs, nu, rho, fmax, duration, P, T));
  const auto& t = rec.times();
  const double dt = t[1] - t[0];
  for (std::size_t k = 0; k < distances.size(); ++k) {
    const double r = distances[k];
    auto exact =
        bumpwave::low_pass(lamb::hann_response(nu, cs, rho * cs * cs, P, T, r, t), dt, fmax);
    auto computed = bumpwave::low_pass(vertical(rec, k, 2), dt, fmax);
    // Over the pulse's passage (as the hemisphere's Lamb test).
    std::size_t n = 0;
    while (n < t.size() && t[n] <= r / cr + 1.5 * T) ++n;
    exact.resize(n), computed.resize(n);
    const double e = rms_error(computed, exact);
    INFO("r = " << r << " m: RMS error " << 100 * e << " %");
    CHECK(e < (r < 15 ? 0.02 : 0.03));
  }
}

TEST_CASE("box: static settlement follows Boussinesq within 2 % (infinite elements on its faces)") {
  // w(r) = P (1 - nu) / (2 pi G r) under a point load; the box 8 m each way from the load.
  // Measured: +0.12, +0.02, +0.01, 0.00 % at 1, 2, 3, 5 m (-7.0 % at 1 m without refinement).
  BoxSpec spec;
  spec.half_length = spec.half_width = spec.depth = 8;
  spec.element_size = 1;
  spec.refined = {{-2, 2, -2, 2, 1}};  // the cells near the load halved, as soilfe does
  for (const auto& s : soil::testing::boussinesq_settlements(
           make_nodal_mesh(make_box_mesh(spec), 4), {1.0, 2.0, 3.0, 5.0})) {
    INFO("r = " << s.r << " m: settlement " << s.computed << " m, Boussinesq " << s.boussinesq
                << " m");
    CHECK(s.computed == Approx(s.boussinesq).epsilon(0.02));
  }
}

// A load stepped on and held 2 m from the box's absorbing layer: its field settles (the layer
// frequency-shifted; unshifted, or shifted by 1 Hz, it drifts away, growing: measured -4.5e-7 m/s
// and growing at 16 m after 2.9 s where the held state is at rest).
TEST_CASE("box: a load held near the absorbing layer settles, the layer's field bounded") {
  const Receivers rec = run(
      R"({"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
      "domain": {"shape": "box", "radius": 24}, "resolution": {"fmax": 25, "near_load_refinement": 0},
      "time": {"duration": 3.0},
      "load": {"pulse": {"kind": "step", "duration": 0.1, "amplitude": 1000, "x": 14, "y": 0}},
      "receivers": {"points": [[16, 0], [10, 0]]}})");
  const auto& t = rec.times();
  for (std::size_t k = 0; k < 2; ++k) {
    double peak = 0, late = 0;
    const auto v = vertical(rec, k, 5);
    for (std::size_t i = 0; i < t.size(); ++i)
      (t[i] > 2.5 ? late : peak) = std::max(t[i] > 2.5 ? late : peak, std::abs(v[i]));
    INFO("receiver " << k << ": peak " << peak << " m/s, after 2.5 s " << late << " m/s");
    CHECK(late < 0.01 * peak);
  }
}

// A thin layer of fast ground (2 m of the two-layer site's half-space under 1 m cells of order
// 2: d0 = 1727 1/s) grew without bound with the shift at 5 Hz and the mesh's own step (d0 dt
// 0.8): the receivers at 8e3 m/s after 1.4 s, diverged at 1.3 s without the near-load cells.
// Its shift now follows d0 (d0 / 6) and the step d0 dt <= 0.6. Measured: 2e-4 m/s in the first
// 0.25 s, 1e-9 from 1.1 to 1.4 s.
TEST_CASE("box: a thin, strongly damped absorbing layer stays bounded over 1.6 s") {
  const Receivers rec = run(
      R"({"site": {"layers": [{"thickness": 2, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}],
          "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0}},
      "domain": {"shape": "box", "radius": 12},
      "resolution": {"fmax": 50, "order": 2, "element_size": 1},
      "time": {"duration": 1.6},
      "load": {"pulse": {"kind": "ricker", "frequency": 20, "amplitude": 1000, "half_size": 0.1}},
      "receivers": {"line": {"x": 0, "distances": [2, 8]}}})");
  const auto& t = rec.times();
  double first = 0, late = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto v = vertical(rec, k, 5);
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < 0.25) first = std::max(first, std::abs(v[i]));
      if (t[i] > 1.1 && t[i] < 1.4) late = std::max(late, std::abs(v[i]));
    }
  }
  INFO("peak " << first << " m/s, from 1.1 to 1.4 s " << late << " m/s");
  CHECK(late < 1e-4 * first);
}

namespace {

// A homogeneous site (c_s 150) with `features` between two points, a Ricker of 10 Hz at one,
// v_z at the other, on a whole box of 10 m, 1 m cells of order 2, the run's time block `time`;
// one mesh and one step for both directions (no refinement near the load, which would follow
// it).
std::vector<double> feature_trace(const std::array<double, 2>& source,
                                  const std::array<double, 2>& receiver,
                                  const std::string& features, const std::string& time) {
  const Receivers rec = run(
      fmt::format(
          R"({{"site": {{"halfspace": {{"cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}},
           "features": {}}},
          "domain": {{"shape": "box", "radius": 10, "centre": [0, 0], "symmetry": false}},
          "resolution": {{"fmax": 20, "order": 2, "element_size": 1, "near_load_refinement": 0}},
          "time": {},
          "load": {{"pulse": {{"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.05, "x": {}, "y": {}}}}},
          "receivers": {{"points": [[{}, {}]]}}}})",
          features, time, source[0], source[1], receiver[0], receiver[1]),
      false);
  return vertical(rec, 0, 5);
}

}  // namespace

// Betti-Rayleigh reciprocity, whatever the geometry: the vertical response at B to a vertical
// load at A is that at A to the load at B. Measured: 0.027 % RMS (the same mesh and step both
// ways; the near-load cells, which follow the load, turned off).
TEST_CASE("box: reciprocity across an open trench and a block, source and receiver swapped") {
  const std::string features = R"([{"kind": "trench", "x": [-1, 1], "y": [1, 2], "depth": 2},
      {"kind": "block", "x": [-3, 0], "y": [-3, -2], "depth": [0, 1.5],
       "cs": 300, "nu": 0.25, "rho": 2200, "damping": 0}])";
  const std::string time = R"({"duration": 0.2, "step": 2e-4})";
  const std::array<double, 2> a{-0.5, 4.5}, b{-1.5, -5.5};
  const auto ab = feature_trace(a, b, features, time), ba = feature_trace(b, a, features, time);
  const double e = rms_error(ab, ba);
  INFO("RMS difference " << 100 * e << " %");
  CHECK(e < 0.01);
}

// The ground's features converge (issue 24's bar: the PPV within 2 % of one order higher):
// the default resolution (order 4, 5 GLL intervals per wavelength, cells halved near the load
// and the features) against order 5 on the same cells (6.25 intervals), across an open trench
// and a stiff block, a Ricker of 10 Hz; vector PPV low-passed at f_max behind the trench,
// behind the block and beside both. (Order 5 at 5 intervals would be coarser cells, not a
// finer mesh.) Measured: -0.65, -0.26, -0.28 %.
TEST_CASE("box: across a trench and a block, one order higher on the same cells within 2 %") {
  std::vector<std::size_t> cells;
  auto ppv = [&cells](int order, double intervals) {
    const PreparedRun prepared = prepare(parse_run_description(
        fmt::format(
            R"({{"site": {{"halfspace": {{"cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}},
             "features": [{{"kind": "trench", "x": [-2, 2], "y": [2, 3], "depth": 2}},
                          {{"kind": "block", "x": [-4, 0], "y": [-4, -3], "depth": [0, 1.5],
                           "cs": 300, "nu": 0.25, "rho": 2200, "damping": 0}}]}},
            "domain": {{"shape": "box", "radius": 16, "centre": [0, 0], "symmetry": false}},
            "resolution": {{"fmax": 30, "order": {}, "points_per_wavelength": {}}},
            "time": {{"duration": 0.25}},
            "load": {{"pulse": {{"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.1, "x": 0, "y": 5}}}},
            "receivers": {{"points": [[0, 0], [-2, -5.5], [5, 1]]}}}})",
            order, intervals),
        "features.json"));
    cells.push_back(prepared.mesh.elements.size());
    const Receivers rec =
        simulate(
            prepared,
            {.progress = false, .output_interval = 0, .output_directory = "", .limit_band = false})
            .at(0);
    const double dt = rec.times()[1] - rec.times()[0];
    std::vector<double> peaks;
    for (std::size_t k = 0; k < 3; ++k) {
      std::array<std::vector<double>, 3> v;
      for (int c = 0; c < 3; ++c) v[c] = bumpwave::low_pass(vertical(rec, k, 3 + c), dt, 30);
      double peak = 0;
      for (std::size_t i = 0; i < v[0].size(); ++i)
        peak = std::max(peak, std::hypot(v[0][i], v[1][i], v[2][i]));
      peaks.push_back(peak);
    }
    return peaks;
  };
  const std::vector<double> order4 = ppv(4, 5), order5 = ppv(5, 6.25);
  REQUIRE(cells[0] == cells[1]);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("receiver " << k << ": order 4 " << order4[k] << ", order 5 " << order5[k] << " m/s");
    CHECK(std::abs(order4[k] / order5[k] - 1) < 0.02);
  }
}

// The same across stiff features whose elements are implicit (stepping/implicit_elements.h): a
// concrete wall between the points, and a foundation slab with one point on it (the barrier's
// and the house's scenarios). The trapezoidal rule keeps the scheme symmetric, so reciprocity
// holds as on explicit elements (288 implicit elements). Measured: 0.020 % RMS.
TEST_CASE("box: reciprocity across a concrete wall and from a slab, its elements implicit") {
  const std::string features = R"([{"kind": "block", "x": [-4, 4], "y": [-2.5, -2], "depth": [0, 2],
       "cs": 2200, "nu": 0.2, "rho": 2400, "damping": 0},
      {"kind": "block", "x": [-3, 1], "y": [3, 6], "depth": [0, 0.4],
       "cs": 2200, "nu": 0.2, "rho": 2400, "damping": 0}])";
  const std::string time = R"({"duration": 0.2, "stiff_elements": "implicit"})";
  const std::array<double, 2> a{-1, 4.5}, b{0.5, -5.5};
  const auto ab = feature_trace(a, b, features, time), ba = feature_trace(b, a, features, time);
  const double e = rms_error(ab, ba);
  INFO("RMS difference " << 100 * e << " %");
  CHECK(e < 0.01);
}

// The issue's bar: damped, against the hysteretic (frequency-independent) reference that soil
// dynamics uses, RMS <= 5 % at 2-16 m, with the ground fitted to the hysteretic modulus over the
// loads' band. Measured 2.0, 1.9, 2.1, 4.2 % (constant Q, the default: 8.4, 16, 29, 53 %).
TEST_CASE("box: the damped two-layer site, the hysteretic fit against the hysteretic reference",
          "[layered]") {
  const auto e = layered_errors(0.03, 0.02, "hysteretic");
  for (std::size_t k = 0; k < e.size(); ++k) {
    INFO("receiver " << k << ": RMS error " << 100 * e[k] << " %");
    CHECK(e[k] < 0.05);
  }
}
