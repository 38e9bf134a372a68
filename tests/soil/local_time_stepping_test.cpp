// Local time stepping (stepping/local_time_stepper.h, stepping/time_levels.h): a thin stiff
// layer's elements substepped against the same run stepped everywhere at a small step, and
// the second order of the scheme (the difference falls four times with half the coarse step).
// (The paved site, stepped implicitly by default: implicit_elements_test.cpp.)
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "simulation/simulation.h"
#include "stepped_runs.h"

using namespace soil;

using soil::testing::Stepped;

namespace {

Stepped stiff_layer_run(const std::string& time) {
  return soil::testing::stepped_run(soil::testing::stiff_layer_text(time));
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
  soil::testing::check_second_order(reference.receivers, coarse.receivers, finer.receivers, 1e-3,
                                    0.5);
}
