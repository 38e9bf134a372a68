#pragma once
// The ground's hexahedra, whatever the domain's shape (hemisphere_mesh.h: an O-grid under a
// spherical border; box_mesh.h: a layered box under a perfectly matched layer): trilinear cells,
// their coarsening levels, the faces on the free surface and on the border.
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <vector>

#include "mesh/surface_face.h"

namespace soil {

struct BorderFace {
  std::array<int, 4> nodes;
};

enum class DomainShape { hemisphere, box };

struct HexMesh {
  DomainShape shape = DomainShape::hemisphere;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;           // hemisphere: of the border; box: of its smallest sphere
  double core_half_width = 0;  // hemisphere: the core box's (box: its half-length)
  // Box: the half-length along x, the width along y from the centre (each side, or the one
  // side kept by a half mesh) and the depth [m].
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 8>> elements;  // hex8 node order, see hex8_element.h
  std::vector<int> levels;                   // each element's coarsening level (0: finest)
  std::vector<SurfaceFace> surface;     // faces on the free surface, counter-clockwise from above
  std::vector<BorderFace> border;       // faces on the outer border
  std::vector<int> symmetry_nodes;      // on the plane y = centre.y (half meshes)
  std::vector<double> coarsened_below;  // where each coarser level begins [m]
  int refined_level = 0;                // box: the level of the cells halved near the loads
};

// Moves the cells with a vertex `beyond` (the absorbing layer's) after the others, each group
// in its order: the kernel's batches of consecutive cells then hold either only the layer's
// cells or none (docs/soil-engine.md has the count).
void move_cells_last(HexMesh& mesh, const std::function<bool(const Eigen::Vector3d&)>& beyond);

}  // namespace soil
