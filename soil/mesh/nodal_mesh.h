#pragma once
// The hemisphere's hexahedra as spectral elements of order p: every cell keeps its trilinear
// geometry and carries (p+1)^3 Gauss-Lobatto-Legendre nodes, shared with its neighbours on
// common vertices, edges and faces. The hexahedra's vertices keep their numbers (nodes
// 0 .. V-1), so the surface faces, border faces and symmetry nodes of the hexahedral mesh
// name the same points here; the other GLL nodes follow in the order they are met. Where fine
// cells meet coarse ones, the fine cells' nodes on the coarse face hang on its (hanging_nodes.h).
#include <Eigen/Dense>
#include <vector>

#include "mesh/gll_basis.h"
#include "mesh/hanging_nodes.h"
#include "mesh/hemisphere_mesh.h"

namespace soil {

struct NodalMesh {
  HexMesh hex;  // the cells' geometry
  GllBasis basis;
  std::vector<Eigen::Vector3d> nodes;
  // Per element, its (p+1)^3 nodes: index i + n (j + n k) for the GLL point
  // (x_i, x_j, x_k) of the cell's natural coordinates (xi, eta, zeta), n = p + 1.
  std::vector<int> element_nodes;
  // Per surface face (hex.surface) and border face (hex.border), its (p+1)^2 nodes: index
  // i + n j at (x_i, x_j) of the face's bilinear coordinates (corner 0 at (-1, -1), 1 at
  // (1, -1), 2 at (1, 1), 3 at (-1, 1)).
  std::vector<std::vector<int>> surface_nodes, border_nodes;
  std::vector<int> symmetry_nodes;  // on the plane y = centre.y (half meshes)
  // Nodes of fine cells on coarse cells' faces (a coarsened mesh), by node number.
  std::vector<HangingNode> hanging;
  std::vector<HangingNode> hanging_vertices;  // the same among the hexahedra's vertices

  int order() const { return basis.order; }
  int nodes_per_element() const { return (order() + 1) * (order() + 1) * (order() + 1); }
  int elements() const { return static_cast<int>(hex.elements.size()); }
  // The position of natural coordinates (xi, eta, zeta) of element e (trilinear map).
  Eigen::Vector3d position(int e, const Eigen::Vector3d& natural) const;
  // dx/dxi there: J(i, d) = dx_i / dxi_d.
  Eigen::Matrix3d jacobian(int e, const Eigen::Vector3d& natural) const;
};

NodalMesh make_nodal_mesh(HexMesh hex, int order);

// How many GLL nodes order p puts on these hexahedra, from their topology alone (nothing
// built): one per vertex, p - 1 per edge, (p - 1)^2 per face, (p - 1)^3 per cell.
long gll_node_count(const HexMesh& hex, int order);

// The bilinear map of a quadrilateral face's corners at (s, t) in [-1, 1]^2, and its tangents.
Eigen::Vector3d bilinear_point(const std::array<Eigen::Vector3d, 4>& corner, double s, double t,
                               Eigen::Vector3d* ds = nullptr, Eigen::Vector3d* dt = nullptr);

}  // namespace soil
