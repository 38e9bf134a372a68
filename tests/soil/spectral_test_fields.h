#pragma once
// What the spectral elements' tests share: a ground, nodal fields from a function of position,
// and the volume of the cells (the hexahedra's, from their own masses: independent of the GLL
// quadrature under test).
#include <Eigen/Dense>
#include <functional>

#include "mesh/hex8_element.h"
#include "mesh/nodal_mesh.h"
#include "setup/soil_profile.h"

namespace soil::testing {

inline const Material ground{200, Material::pressure_speed_from(200, 1.0 / 3.0), 1800, 0.02};

inline Eigen::VectorXd field(const NodalMesh& m,
                             const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& u) {
  Eigen::VectorXd x(3 * m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) x.segment<3>(3 * i) = u(m.nodes[i]);
  return x;
}

inline double cells_volume(const HexMesh& mesh) {
  double volume = 0;
  for (const auto& e : mesh.elements) {
    ElementNodes x;
    for (int i = 0; i < 8; ++i) x.row(i) = mesh.nodes[e[i]];
    volume += hex8_lumped_mass(x, 1.0).sum();
  }
  return volume;
}

}  // namespace soil::testing
