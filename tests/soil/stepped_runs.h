#pragma once
// Runs of soilfe compared in the soil tests: a run's receivers and summary, the stiff layer's
// site, a receiver's vertical velocity, a trace's RMS difference from a reference over the
// reference's RMS, and a scheme's order in time.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "output/receivers.h"
#include "simulation/simulation.h"

namespace soil::testing {

struct Stepped {
  Receivers receivers;
  SimulationSummary summary;
};

// The run of `text`, its receivers every `interval` seconds (0: every step) and not
// band-limited; steps that divide the interval let runs compare sample by sample.
inline Stepped stepped_run(const std::string& text, double interval = 1e-3) {
  const PreparedRun prepared = prepare(parse_run_description(text, "run.json"));
  SimulationSummary summary;
  Receivers receivers = simulate(prepared,
                                 {.progress = false,
                                  .output_interval = interval,
                                  .output_directory = "",
                                  .limit_band = false},
                                 &summary)
                            .at(0);
  return {std::move(receivers), summary};
}

// 0.5 m of c_s 600 over c_s 200, a box of 12 m with dashpots alone on its faces (the stiff
// layer runs to them), a Ricker of 10 Hz; `time` the run's time block.
inline std::string stiff_layer_text(const std::string& time) {
  return fmt::format(
      R"({{"site": {{"layers": [{{"thickness": 0.5, "cs": 600, "nu": 0.3, "rho": 2000, "damping": 0}}],
           "halfspace": {{"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}}}},
          "domain": {{"shape": "box", "radius": 12, "absorbing_layer": 0}},
          "resolution": {{"fmax": 20}}, "time": {{{}}},
          "load": {{"pulse": {{"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.2}}}},
          "receivers": {{"line": {{"x": 0, "distances": [1, 3, 6]}}}}}})",
      time);
}

inline std::vector<double> vertical_velocity(const Receivers& rec, std::size_t k) {
  std::vector<double> v;
  for (const auto& m : rec.motion(k)) v.push_back(m[5]);
  return v;
}

inline double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double misfit = 0, norm = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    misfit += std::pow(a[i] - b[i], 2), norm += b[i] * b[i];
  return std::sqrt(misfit / norm);
}

// Every receiver's vertical velocity at a step within `bound` (RMS) of a reference stepped
// far finer, and at half the step within `ratio` of that: second order when about a quarter.
inline void check_second_order(const Receivers& reference, const Receivers& coarse,
                               const Receivers& finer, double bound, double ratio) {
  for (std::size_t k = 0; k < reference.size(); ++k) {
    const auto exact = vertical_velocity(reference, k);
    const double e1 = rms_difference(vertical_velocity(coarse, k), exact);
    const double e2 = rms_difference(vertical_velocity(finer, k), exact);
    INFO("receiver " << k << ": " << 100 * e1 << " % at the step, " << 100 * e2 << " % at half");
    CHECK(e1 < bound);
    CHECK(e2 < ratio * e1);  // a quarter, less the reference's own error
  }
}

}  // namespace soil::testing
