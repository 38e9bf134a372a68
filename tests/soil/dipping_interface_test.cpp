// A dipping layer interface (site.layers[i].dip_deg): the box's node planes tilted onto it
// (mesh/box_mesh.h). Checked by hand and by physics: the cells still fill the box, none is cut
// by the dipping plane, none is thicker than the element size, the finer cells' nodes lie on
// the coarser faces they hang on; an interface between two equal materials changes nothing
// (the distorted mesh against the flat one); reciprocity across a dipping interface.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "mesh/box_mesh.h"
#include "mesh/nodal_mesh.h"
#include "mesh_checks.h"
#include "stepped_runs.h"

using namespace soil;
using namespace soil::testing;

namespace {

// An interface 3 m deep under x = y = 0 dipping 8 degrees towards +y, a horizontal one at
// 6 m, cells coarser below 8 m and halved near a load.
BoxSpec dipping_box() {
  BoxSpec s;
  s.half_length = 8, s.half_width = 10, s.depth = 12;
  s.element_size = 1;
  s.interfaces = {3, 6};
  s.coarsening_depths = {8};
  s.refined = {{-2.0, 2.0, -1.5, 1.5, 1.0}};
  s.dipping = {{3, {0, std::tan(8 * std::numbers::pi / 180)}}};
  return s;
}

}  // namespace

TEST_CASE("dipping interface: cells fill the box, none cut by the plane or thicker than a cell") {
  const BoxSpec s = dipping_box();
  const HexMesh m = make_box_mesh(s);
  const double g = s.dipping[0].gradient.y();
  for (const auto& e : m.elements) {
    // Each vertex on one side of the plane depth = 3 + g y (or on it).
    double below = -1e9, above = 1e9, top = -1e9, bottom = 1e9;
    for (int v : e) {
      const Eigen::Vector3d& p = m.nodes[v];
      const double off = -p.z() - (3 + g * p.y());
      below = std::max(below, off), above = std::min(above, off);
      top = std::max(top, p.z()), bottom = std::min(bottom, p.z());
    }
    CHECK_FALSE((above < -1e-9 && below > 1e-9));
    // Above the coarser level no cell is thicker than the element size.
    if (-top < 7.5) CHECK(top - bottom <= 1 + 1e-9);
  }
  CHECK(cells_volume(m) == Approx(2 * s.half_length * 2 * s.half_width * s.depth).epsilon(1e-12));
  const NodalMesh n = make_nodal_mesh(make_box_mesh(s), 4);
  REQUIRE(n.hanging.size() > 100);
  CHECK(worst_hanging_offset(n) < 1e-9);
}

TEST_CASE("dipping interface: planes that cross or come too close are refused") {
  BoxSpec s = dipping_box();
  s.dipping[0].gradient.y() = 0.3;  // rises to 0 m at y = -10
  CHECK_THROWS_AS(make_box_mesh(s), std::invalid_argument);
}

namespace {

// A Ricker of 10 Hz at `source`, v_z at each of `receivers`, on a whole box of 12 m (1 m
// cells of order 2, none refined near the load), under `layers` over a half-space of c_s 250.
std::vector<std::vector<double>> traces(const std::string& layers,
                                        const std::array<double, 2>& source,
                                        const std::vector<std::array<double, 2>>& receivers) {
  std::string points;
  for (const auto& r : receivers)
    points += fmt::format("{}[{}, {}]", points.empty() ? "" : ", ", r[0], r[1]);
  const Stepped run = stepped_run(fmt::format(
      R"({{"site": {{"layers": [{}],
                  "halfspace": {{"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0}}}},
          "domain": {{"shape": "box", "radius": 12, "centre": [0, 0], "symmetry": false}},
          "resolution": {{"fmax": 20, "order": 2, "element_size": 1, "near_load_refinement": 0}},
          "time": {{"duration": 0.2, "step": 1.25e-4}},
          "load": {{"pulse": {{"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.05, "x": {}, "y": {}}}}},
          "receivers": {{"points": [{}]}}}})",
      layers, source[0], source[1], points));
  std::vector<std::vector<double>> v;
  for (std::size_t k = 0; k < receivers.size(); ++k)
    v.push_back(vertical_velocity(run.receivers, k));
  return v;
}

}  // namespace

// The half-space's own material above an interface dipping 8 degrees across the road: the
// cells above it thinned and thickened to 0.53-1.47 of their lattice's where the plane levels
// off in the absorbing layer (more planes where they thicken), the response as the flat
// mesh's. Measured: 0.051 and 0.032 % RMS at 4.5 m up and down the dip.
TEST_CASE("dipping interface: between equal materials, the flat ground's response", "[dipping]") {
  const std::string same = R"("cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0)";
  const std::vector<std::array<double, 2>> receivers{{0.5, 4.5}, {0.5, -4.5}};
  const auto flat = traces(fmt::format(R"({{"thickness": 3, {}}})", same), {0.5, 0.5}, receivers);
  const auto dipping =
      traces(fmt::format(R"({{"thickness": 3, "dip_deg": 8, "dip_direction_deg": 90, {}}})", same),
             {0.5, 0.5}, receivers);
  for (std::size_t k = 0; k < receivers.size(); ++k) {
    const double e = rms_difference(dipping[k], flat[k]);
    INFO("receiver at y = " << receivers[k][1] << ": RMS difference " << 100 * e << " %");
    CHECK(e < 0.02);
  }
}

// Betti-Rayleigh reciprocity across a soft layer whose bottom dips 8 degrees along the road
// (one side over 2.4 m, the other over 3.5 m of it). Measured: 0.0029 % RMS.
TEST_CASE("dipping interface: reciprocity across it, source and receiver swapped", "[dipping]") {
  const std::string layer =
      R"({"thickness": 3, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0,
          "dip_deg": 8, "dip_direction_deg": 0})";
  const std::array<double, 2> a{-4.5, 0.5}, b{3.5, -2.5};
  const auto ab = traces(layer, a, {b}), ba = traces(layer, b, {a});
  const double e = rms_difference(ab[0], ba[0]);
  INFO("RMS difference " << 100 * e << " %");
  CHECK(e < 0.01);
}
