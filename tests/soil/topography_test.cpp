// An embankment and a cutting across the road (mesh/topography.h) against checks by hand and by
// physics: the cells fill the shaped ground's volume (a trapezoid's area along the box), the
// surface faces tile the plan once at the trapezoid's heights, finer cells' nodes lie on the
// coarser faces they hang on; on an embankment of the ground's own material, the crest's
// response is the flat ground's until the slopes' echo arrives; and reciprocity holds between
// the crest and a slope.
#include <catch2/catch.hpp>
#include <cmath>

#include "mesh/box_mesh.h"
#include "mesh/nodal_mesh.h"
#include "mesh_checks.h"
#include "stepped_runs.h"

using namespace soil;
using namespace soil::testing;

namespace {

BoxSpec shaped_box(Topography::Kind kind) {
  BoxSpec s;
  s.half_length = 6, s.half_width = 12, s.depth = 8;
  s.element_size = 1;
  s.interfaces = {2.5};
  s.coarsening_depths = {5};
  s.refined = {{-2.0, 2.0, -1.5, 1.5, 1.0}};
  s.topography.kind = kind;
  s.topography.height = kind == Topography::Kind::embankment ? 2.0 : 1.5;
  s.topography.top_width = 6;
  s.topography.slope = 1.5;
  return s;
}

// The trapezoid by hand: the crest or floor 3 m each side, slopes of 1 : 1.5.
double surface_by_hand(const BoxSpec& s, double y) {
  const double h = s.topography.height, r = std::abs(y), foot = 3 + 1.5 * h;
  const double z = r <= 3 ? h : (r >= foot ? 0 : h * (foot - r) / (foot - 3));
  return s.topography.kind == Topography::Kind::embankment ? z : -z;
}

}  // namespace

TEST_CASE("topography: the cells fill the shaped ground, the surface tiles the plan") {
  for (auto kind : {Topography::Kind::embankment, Topography::Kind::cutting}) {
    const BoxSpec s = shaped_box(kind);
    const bool embankment = kind == Topography::Kind::embankment;
    INFO((embankment ? "embankment" : "cutting"));
    const HexMesh m = make_box_mesh(s);
    const double h = s.topography.height, trapezoid = h * (6 + 1.5 * h);
    const double box = 2 * s.half_length * 2 * s.half_width * s.depth;
    CHECK(cells_volume(m) ==
          Approx(box + (embankment ? 1 : -1) * trapezoid * 2 * s.half_length).epsilon(1e-12));
    double plan = 0;
    for (const SurfaceFace& f : m.surface) {
      double area = 0;
      for (int a = 0; a < 4; ++a) {
        const Eigen::Vector2d &p = f.corner[a], &q = f.corner[(a + 1) % 4];
        area += 0.5 * (p.x() * q.y() - q.x() * p.y());
      }
      CHECK(area > 0);  // counter-clockwise seen from above
      plan += area;
      for (int v : f.nodes)
        CHECK(m.nodes[v].z() == Approx(surface_by_hand(s, m.nodes[v].y())).margin(1e-9));
    }
    CHECK(plan == Approx(2 * s.half_length * 2 * s.half_width).epsilon(1e-12));
    // The interface stays a horizontal node plane.
    for (const auto& e : m.elements) {
      double lo = 1e9, hi = -1e9;
      for (int v : e) lo = std::min(lo, -m.nodes[v].z()), hi = std::max(hi, -m.nodes[v].z());
      CHECK_FALSE((lo < 2.5 - 1e-9 && hi > 2.5 + 1e-9));
    }
  }
}

TEST_CASE("topography: finer cells' nodes lie on the coarser faces they hang on") {
  for (auto kind : {Topography::Kind::embankment, Topography::Kind::cutting}) {
    INFO((kind == Topography::Kind::embankment ? "embankment" : "cutting"));
    const NodalMesh m = make_nodal_mesh(make_box_mesh(shaped_box(kind)), 4);
    REQUIRE(m.hanging.size() > 100);
    CHECK(worst_hanging_offset(m) < 1e-9);
  }
}

TEST_CASE("topography: bad shapes refused") {
  BoxSpec s = shaped_box(Topography::Kind::embankment);
  s.topography.slope = -1;
  CHECK_THROWS_AS(make_box_mesh(s), std::invalid_argument);
  s = shaped_box(Topography::Kind::cutting);
  s.topography.top_width = 20;  // beyond the box's sides
  CHECK_THROWS_AS(make_box_mesh(s), std::invalid_argument);
  s = shaped_box(Topography::Kind::cutting);
  s.topography.height = 4.5;  // into the coarser level
  CHECK_THROWS_AS(make_box_mesh(s), std::invalid_argument);
}

namespace {

// A homogeneous ground (c_s 150), a Ricker of 10 Hz at `source`, v_z at `receivers`, on a whole
// box of 14 m (`half_width` across; 1 m cells of order 2, no cells refined near the load), with
// `topography`.
std::vector<std::vector<double>> traces(const std::string& topography,
                                        const std::array<double, 2>& source,
                                        const std::vector<std::array<double, 2>>& receivers,
                                        double half_width = 14) {
  std::string points;
  for (const auto& r : receivers)
    points += fmt::format("{}[{}, {}]", points.empty() ? "" : ", ", r[0], r[1]);
  const Stepped run = stepped_run(fmt::format(
      R"({{"site": {{"halfspace": {{"cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0}}{}}},
          "domain": {{"shape": "box", "radius": 14, "half_width": {}, "centre": [0, 0], "symmetry": false}},
          "resolution": {{"fmax": 20, "order": 2, "element_size": 1, "near_load_refinement": 0}},
          "time": {{"duration": 0.2, "step": 2e-4}},
          "load": {{"pulse": {{"kind": "ricker", "frequency": 10, "amplitude": 1000, "half_size": 0.05, "x": {}, "y": {}}}}},
          "receivers": {{"points": [{}]}}}})",
      topography, half_width, source[0], source[1], points));
  std::vector<std::vector<double>> v;
  for (std::size_t k = 0; k < receivers.size(); ++k)
    v.push_back(vertical_velocity(run.receivers, k));
  return v;
}

}  // namespace

// The fill of the ground's own material raises the surface by 2 m over a crest of 20 m: at
// 2 and 4 m from the source on the crest the response is the flat ground's until the waves
// sent back by the slopes (at least 6 m beyond the receivers) arrive. The fill's cells lean
// and narrow (to 10 of 13 m at the crest), the ground's do not. Measured: RMS 0.77 and 0.37 %.
TEST_CASE("topography: an embankment of the ground's material, the crest as flat ground",
          "[topography]") {
  const std::vector<std::array<double, 2>> receivers{{0.25, 2.25}, {0.25, -4.25}};
  const auto flat = traces("", {0.25, 0.25}, receivers, 18);
  const auto shaped = traces(
      R"(, "topography": {"kind": "embankment", "height": 2, "crest_width": 20, "slope": 1.5,
           "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0})",
      {0.25, 0.25}, receivers, 18);
  for (std::size_t k = 0; k < receivers.size(); ++k) {
    // Until the Rayleigh wave from the nearer slope's foot returns: about (10 - r) + 10 m at
    // c_R 140 m/s, less the pulse's half-width.
    const std::size_t window = 120;  // samples of 1 ms
    std::vector<double> a(flat[k].begin(), flat[k].begin() + window),
        b(shaped[k].begin(), shaped[k].begin() + window);
    const double e = rms_difference(b, a);
    INFO("receiver " << k << ": RMS difference " << 100 * e << " %");
    CHECK(e < 0.03);
  }
}

// Betti-Rayleigh reciprocity across the shaped ground: the vertical response on a slope to a
// vertical load on an embankment's crest is the crest's to the load on the slope; likewise
// between a cutting's floor and the ground beyond its top. Measured: 0.095 and 0.0087 % RMS.
TEST_CASE("topography: reciprocity between the road and a slope or the ground beyond",
          "[topography]") {
  const std::string embankment =
      R"(, "topography": {"kind": "embankment", "height": 2, "crest_width": 6, "slope": 1.5,
           "cs": 250, "nu": 0.3, "rho": 1900, "damping": 0})";
  const std::string cutting =
      R"(, "topography": {"kind": "cutting", "depth": 1.5, "bottom_width": 6, "slope": 1.5})";
  struct Pair {
    const std::string& topography;
    std::array<double, 2> road, away;
  };
  for (const Pair& p : {Pair{embankment, {0.25, 1.25}, {-1.25, -4.5}},
                        Pair{cutting, {0.25, 1.25}, {-1.25, -7.5}}}) {
    const auto ab = traces(p.topography, p.road, {p.away}),
               ba = traces(p.topography, p.away, {p.road});
    const double e = rms_difference(ab[0], ba[0]);
    INFO((&p.topography == &embankment ? "embankment" : "cutting")
         << ": RMS difference " << 100 * e << " %");
    CHECK(e < 0.01);
  }
}
