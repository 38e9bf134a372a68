// The box of hexahedra (mesh/box_mesh.h) against checks by hand: its cells fill the box, no cell
// is cut by an interface, the surface and border faces cover the box's top, sides and bottom,
// and where sizes meet the hanging nodes interpolate a linear field exactly.
#include "mesh/box_mesh.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "mesh/nodal_mesh.h"
#include "mesh_checks.h"

using namespace soil;

namespace {

BoxSpec layered_box(bool half) {
  BoxSpec s;
  s.centre = {1.0, -0.5};
  s.half_length = 8, s.half_width = 6, s.depth = 9;
  s.element_size = 1;
  s.interfaces = {1.3, 2.5};
  s.coarsening_depths = {4};
  s.half = half;
  s.refined = {{-1.0, 3.0, -1.5, 0.5, 1.0}};
  return s;
}

Eigen::Vector3d lowest(const HexMesh& m, int e) {
  Eigen::Vector3d lo = m.nodes[m.elements[e][0]];
  for (int v : m.elements[e]) lo = lo.cwiseMin(m.nodes[v]);
  return lo;
}
Eigen::Vector3d highest(const HexMesh& m, int e) {
  Eigen::Vector3d hi = m.nodes[m.elements[e][0]];
  for (int v : m.elements[e]) hi = hi.cwiseMax(m.nodes[v]);
  return hi;
}

double quad_area(const HexMesh& m, const std::array<int, 4>& f) {
  const Eigen::Vector3d a = m.nodes[f[2]] - m.nodes[f[0]], b = m.nodes[f[3]] - m.nodes[f[1]];
  return 0.5 * a.cross(b).norm();  // planar quadrilaterals
}

}  // namespace

TEST_CASE("box mesh: cells fill the box, none cut by an interface, faces cover it") {
  for (bool half : {false, true}) {
    INFO((half ? "half" : "whole") << " box");
    const BoxSpec s = layered_box(half);
    const HexMesh m = make_box_mesh(s);
    const double width = half ? s.half_width : 2 * s.half_width;
    double volume = 0;
    for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
      const Eigen::Vector3d lo = lowest(m, e), hi = highest(m, e);
      volume += (hi - lo).prod();
      for (double d : s.interfaces) CHECK_FALSE((-hi.z() < d - 1e-9 && -lo.z() > d + 1e-9));
      // The surface level's cells are at most the element size, coarser ones twice that.
      CHECK((hi - lo).maxCoeff() <= (-hi.z() >= 4 - 1e-9 ? 2.0 : 1.0) + 1e-9);
    }
    CHECK(volume == Approx(2 * s.half_length * width * s.depth).epsilon(1e-12));
    double top = 0, border = 0;
    for (const SurfaceFace& f : m.surface) {
      top += quad_area(m, f.nodes);
      for (int v : f.nodes) CHECK(std::abs(m.nodes[v].z()) < 1e-12);
    }
    for (const BorderFace& f : m.border) border += quad_area(m, f.nodes);
    CHECK(top == Approx(2 * s.half_length * width).epsilon(1e-12));
    const double sides = 2 * width * s.depth + (half ? 1 : 2) * 2 * s.half_length * s.depth;
    CHECK(border == Approx(sides + 2 * s.half_length * width).epsilon(1e-12));
    if (half) {
      REQUIRE_FALSE(m.symmetry_nodes.empty());
      for (int v : m.symmetry_nodes) CHECK(m.nodes[v].y() == Approx(s.centre.y()));
      long on_plane = 0;
      for (const auto& p : m.nodes) on_plane += std::abs(p.y() - s.centre.y()) < 1e-9;
      CHECK(on_plane == static_cast<long>(m.symmetry_nodes.size()));
    }
    CHECK(box_element_count(s) >= static_cast<long>(m.elements.size()) * 9 / 10);
  }
}

TEST_CASE("box mesh: hanging nodes where sizes meet interpolate a linear field exactly") {
  const NodalMesh m = make_nodal_mesh(make_box_mesh(layered_box(false)), 4);
  // Both the refined cells' faces and the coarser level's carry hanging nodes.
  REQUIRE(m.hanging.size() > 100);
  CHECK(soil::testing::worst_hanging_offset(m) < 1e-9);
  // Every node of a refined cell's corner that lies inside a coarser face hangs.
  bool refined_hangs = false;
  for (const HangingNode& h : m.hanging)
    refined_hangs = refined_hangs || std::abs(m.nodes[h.node].z()) < 1e-12;
  CHECK(refined_hangs);
}

TEST_CASE("box mesh: sizes that are not positive are refused") {
  BoxSpec s = layered_box(false);
  s.depth = 0;
  CHECK_THROWS_AS(make_box_mesh(s), std::invalid_argument);
  s = layered_box(false);
  s.element_size = -1;
  CHECK_THROWS_AS(box_element_count(s), std::invalid_argument);
}

TEST_CASE("box mesh: a trench's cells left out, features' faces on node planes") {
  BoxSpec s = layered_box(false);
  s.refined.clear();
  s.x_planes = {2.3, 3.4}, s.y_planes = {-2.2, 1.7};
  s.interfaces.push_back(1.8);
  std::sort(s.interfaces.begin(), s.interfaces.end());
  s.voids = {{2.3, 3.4, -2.2, 1.7, 1.8}};
  const HexMesh m = make_box_mesh(s);
  double volume = 0;
  for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
    const Eigen::Vector3d lo = lowest(m, e), hi = highest(m, e), c = 0.5 * (lo + hi);
    volume += (hi - lo).prod();
    CHECK_FALSE((c.x() > 2.3 && c.x() < 3.4 && c.y() > -2.2 && c.y() < 1.7 && -c.z() < 1.8));
    // No cell straddles a face of the trench.
    for (double x : {2.3, 3.4})
      CHECK_FALSE((lo.x() < x - 1e-9 && hi.x() > x + 1e-9 && -lo.z() < 1.8 + 1e-9 &&
                   hi.y() > -2.2 && lo.y() < 1.7));
    for (double y : {-2.2, 1.7})
      CHECK_FALSE((lo.y() < y - 1e-9 && hi.y() > y + 1e-9 && -lo.z() < 1.8 + 1e-9 && hi.x() > 2.3 &&
                   lo.x() < 3.4));
  }
  const double box = 2 * s.half_length * 2 * s.half_width * s.depth;
  CHECK(volume == Approx(box - 1.1 * 3.9 * 1.8).epsilon(1e-12));
  // The surface faces leave the trench's mouth open.
  double top = 0;
  for (const SurfaceFace& f : m.surface) top += quad_area(m, f.nodes);
  CHECK(top == Approx(2 * s.half_length * 2 * s.half_width - 1.1 * 3.9).epsilon(1e-12));
  // Faces closer than h / 20 are refused (a sliver of a cell).
  s.x_planes = {2.3, 2.32};
  CHECK_THROWS_AS(make_box_mesh(s), std::invalid_argument);
}

TEST_CASE("box mesh: refined cells keep a thin layer's thickness, its faces hanging 2:1 one way") {
  BoxSpec s = layered_box(false);
  s.interfaces = {0.25, 1.3, 2.5};  // a 0.25 m layer on top: a pavement's or a slab's thickness
  const HexMesh m = make_box_mesh(s);
  double volume = 0, thinnest = 1e9, thinnest_refined_top = 1e9, widest_refined_top = 0;
  for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
    const Eigen::Vector3d lo = lowest(m, e), hi = highest(m, e), side = hi - lo;
    volume += side.prod();
    thinnest = std::min(thinnest, side.minCoeff());
    if (m.levels[e] == 0 && hi.z() > -1e-9) {  // refined, in the thin layer
      thinnest_refined_top = std::min(thinnest_refined_top, side.z());
      widest_refined_top = std::max(widest_refined_top, side.head<2>().maxCoeff());
    }
    if (m.levels[e] == 0 && -hi.z() > 0.25 - 1e-9)
      CHECK(side.z() == Approx(0.2625));  // 0.525 halved
  }
  CHECK(volume == Approx(2 * s.half_length * 2 * s.half_width * s.depth).epsilon(1e-12));
  CHECK(thinnest_refined_top == Approx(0.25));  // not halved through its thickness
  CHECK(widest_refined_top == Approx(0.5));     // but across it
  CHECK(box_thinnest_cell(s) == Approx(thinnest));
  // The thin layer's halved cells meet the unrefined ones on faces split one way only.
  const NodalMesh n = make_nodal_mesh(m, 4);
  REQUIRE(n.hanging.size() > 100);
  CHECK(soil::testing::worst_hanging_offset(n) < 1e-9);
}

// A slab's bottom 0.15 m down would make every surface cell of the box 0.15 m thick; its plane
// ends beside it instead: only the columns under it are cut (after the halving near the loads),
// their neighbours' cells span it, the cut cells' nodes hanging on their faces.
TEST_CASE("box mesh: a thin feature's plane ends beside it, its cells' nodes hanging") {
  BoxSpec s = layered_box(false);
  s.feature_depths = {{0.15, 0.0, 2.0, -1.0, 0.0}};
  const HexMesh m = make_box_mesh(s);
  double volume = 0, thinnest = 1e9;
  int cut = 0;
  for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
    const Eigen::Vector3d lo = lowest(m, e), hi = highest(m, e), side = hi - lo,
                          c = 0.5 * (lo + hi);
    volume += side.prod();
    thinnest = std::min(thinnest, side.minCoeff());
    const bool under = c.x() > 0 && c.x() < 2 && c.y() > -1 && c.y() < 0;
    // No cell under the slab straddles its bottom; none beside it is as thin.
    if (under) CHECK_FALSE((-hi.z() < 0.15 - 1e-9 && -lo.z() > 0.15 + 1e-9));
    if (under && hi.z() > -1e-9) {
      CHECK(side.z() == Approx(0.15));
      ++cut;
    }
    if (!under) CHECK(side.z() > 0.3);
  }
  CHECK(cut == 4 * 2);  // the slab's columns: 2 x 1 m, halved both ways
  CHECK(volume == Approx(2 * s.half_length * 2 * s.half_width * s.depth).epsilon(1e-12));
  CHECK(thinnest == Approx(0.15));  // the slab's (the ground cut under it: 0.15 to 0.325 m)
  CHECK(box_thinnest_cell(s) == Approx(0.15));
  const NodalMesh n = make_nodal_mesh(m, 4);
  REQUIRE(n.hanging.size() > 100);
  CHECK(soil::testing::worst_hanging_offset(n) < 1e-9);
}
