// Local time stepping (stepping/local_time_stepper.h, stepping/time_levels.h): a thin stiff
// layer's elements substepped against the same run stepped everywhere at a small step, and
// the second order of the scheme (the difference falls four times with half the coarse step).
// (The paved site, stepped implicitly by default: implicit_elements_test.cpp.)
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "simulation/simulation.h"

using namespace soil;

namespace {

std::vector<double> vertical_velocity(const Receivers& rec, std::size_t k) {
  std::vector<double> v;
  for (const auto& m : rec.motion(k)) v.push_back(m[5]);
  return v;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double misfit = 0, norm = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    misfit += std::pow(a[i] - b[i], 2), norm += b[i] * b[i];
  return std::sqrt(misfit / norm);
}

struct Stepped {
  Receivers receivers;
  SimulationSummary summary;
};

// 0.5 m of c_s 600 over c_s 200 in a box of 12 m with only dashpots on its faces (the stiff
// layer runs to them), a Ricker of 10 Hz; `time` the run's time block. Receivers sampled every
// 1 ms exactly (steps that divide it), so runs compare sample by sample.
Stepped stiff_layer_run(const std::string& time) {
  const PreparedRun prepared = prepare(parse_run_description(
      fmt::format(
          R"({{"site": {{"layers": [{{"thickness": 0.5, "cs": 600, "nu": 0.3, "rho": 2000, "damping": 0}}],
               "halfspace": {{"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}}}},
              "domain": {{"shape": "box", "radius": 12, "absorbing_layer": 0}},
              "resolution": {{"fmax": 20}}, "time": {{{}}},
              "load": {{"pulse": {{"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.2}}}},
              "receivers": {{"line": {{"x": 0, "distances": [1, 3, 6]}}}}}})",
          time),
      "stiff-layer.json"));
  SimulationSummary summary;
  Receivers receivers =
      simulate(
          prepared,
          {.progress = false, .output_interval = 1e-3, .output_directory = "", .limit_band = false},
          &summary)
          .at(0);
  return {std::move(receivers), summary};
}

}  // namespace

// The stiff layer's cells would set a step of 28 us; its elements step that, the others up to
// 0.45 ms.
TEST_CASE("local time stepping: a stiff layer substepped follows the small step everywhere") {
  const Stepped reference = stiff_layer_run(R"("duration": 0.12, "step": 1e-5)");
  REQUIRE(reference.summary.substeps == 1);
  const Stepped coarse =
      stiff_layer_run(R"("duration": 0.12, "step": 2.5e-4, "local_steps": true)");
  const Stepped finer =
      stiff_layer_run(R"("duration": 0.12, "step": 1.25e-4, "local_steps": true)");
  REQUIRE(coarse.summary.substeps > 4);
  REQUIRE(coarse.summary.fine_elements > 0);
  REQUIRE(coarse.summary.time_step == Approx(2.5e-4));
  for (std::size_t k = 0; k < 3; ++k) {
    const auto exact = vertical_velocity(reference.receivers, k);
    const double e1 = rms_difference(vertical_velocity(coarse.receivers, k), exact);
    const double e2 = rms_difference(vertical_velocity(finer.receivers, k), exact);
    INFO("receiver " << k << ": " << 100 * e1 << " % at 0.25 ms, " << 100 * e2 << " % at 0.125 ms");
    CHECK(e1 < 1e-3);
    CHECK(e2 < 0.5 * e1);  // second order: a quarter, less the reference's own error
  }
}
