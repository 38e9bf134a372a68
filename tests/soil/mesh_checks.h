#pragma once
// Checks of meshes by hand shared by the mesh tests: how far the hanging nodes lie from their
// masters' interpolation of positions (zero where the finer cells' nodes lie on the coarser
// faces they hang on), and the cells' volume.
#include <algorithm>

#include "mesh/hex8_element.h"
#include "mesh/nodal_mesh.h"

namespace soil::testing {

inline double worst_hanging_offset(const NodalMesh& m) {
  double worst = 0;
  for (const HangingNode& h : m.hanging) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < h.masters.size(); ++i) x += h.weights[i] * m.nodes[h.masters[i]];
    worst = std::max(worst, (x - m.nodes[h.node]).norm());
  }
  return worst;
}

// Exact for trilinear cells (the lumped mass integrates det J at 2 x 2 x 2 Gauss points).
inline double cells_volume(const HexMesh& m) {
  double v = 0;
  for (const auto& e : m.elements) {
    ElementNodes x;
    for (int a = 0; a < 8; ++a) x.row(a) = m.nodes[e[a]].transpose();
    v += hex8_lumped_mass(x, 1.0).sum();
  }
  return v;
}

}  // namespace soil::testing
