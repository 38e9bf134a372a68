// The watch over a run's numerical trouble (stepping/layer_growth_watch.h), on states made to
// be healthy, growing or not finite over a box's mesh with its absorbing layer.
#include "stepping/layer_growth_watch.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "simulation/run_model.h"
#include "simulation/simulation.h"

using namespace soil;

namespace {

struct Box {
  PreparedRun p = prepare(parse_run_description(
      R"({"site": {"layers": [{"thickness": 2, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}],
          "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0}},
      "domain": {"shape": "box", "radius": 8},
      "resolution": {"fmax": 20, "order": 2, "element_size": 2, "near_load_refinement": 0},
      "time": {"duration": 0.1},
      "load": {"pulse": {"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.1}},
      "receivers": {"points": [[0, 2]]}})",
      "watch.json"));
  std::unique_ptr<GroundModel> model = whole_model(p, absorbing_layer(p));
};

// The layer's nodes moving at `layer`, the others at `ground`, one case.
SteppingState state(const GroundModel& model, double t, double layer, double ground) {
  SteppingState s{t, CaseMatrix::Zero(model.dofs(), 1),
                  CaseMatrix::Constant(model.dofs(), 1, ground)};
  for (const GroundModel::LayerNode& l : model.layer_nodes())
    for (int c = 0; c < 3; ++c) s.v(3L * l.node + c, 0) = layer;
  return s;
}

}  // namespace

TEST_CASE(
    "layer growth watch: a layer twice as fast as the ground, at a sizeable share, is reported") {
  const Box box;
  REQUIRE(!box.model->layer_nodes().empty());
  LayerGrowthWatch watch(*box.model, "test");
  watch.look(state(*box.model, 0.0, 0.0, 0.0));      // at rest
  watch.look(state(*box.model, 0.1, 1e-4, 1e-3));    // the layer taking the ground's waves
  watch.look(state(*box.model, 0.2, 2e-6, 1e-6));    // a pulse's quiet tail: below 1 % of 1e-3
  watch.look(state(*box.model, 0.3, 1.5e-5, 1e-5));  // sizeable, but not twice as fast
  CHECK_THROWS_WITH(watch.look(state(*box.model, 0.4, 3e-5, 1e-5)),
                    Catch::Contains("absorbing layer grows without bound at t = 0.4"));
}

TEST_CASE("layer growth watch: a solution no longer finite, or implausibly fast, is reported") {
  const Box box;
  LayerGrowthWatch watch(*box.model, "test");
  CHECK_THROWS_WITH(
      watch.look(state(*box.model, 0.5, 0.0, std::numeric_limits<double>::quiet_NaN())),
      Catch::Contains("diverged at t = 0.5"));
  LayerGrowthWatch bounded(*box.model, "test", 10, " (advice)");
  bounded.look(state(*box.model, 0.1, 1, 9));
  CHECK_THROWS_WITH(bounded.look(state(*box.model, 0.6, 1, 11)),
                    Catch::Contains("diverged at t = 0.6 s (advice)"));
}
