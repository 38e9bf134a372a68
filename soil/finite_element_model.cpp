#include "finite_element_model.h"

#include <Eigen/CholmodSupport>
#include <stdexcept>

#include "hex8_element.h"

namespace soil {

FiniteElementModel assemble(HemisphereMesh mesh, const SoilProfile& site) {
  FiniteElementModel model;
  const int dofs = 3 * static_cast<int>(mesh.nodes.size());
  std::vector<Eigen::Triplet<double>> k, c;
  k.reserve(mesh.elements.size() * 576 + 9 * mesh.border.size());
  model.lumped_mass = Eigen::VectorXd::Zero(dofs);
  for (const auto& e : mesh.elements) {
    ElementNodes x;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int i = 0; i < 8; ++i) x.row(i) = mesh.nodes[e[i]], centroid += mesh.nodes[e[i]] / 8;
    const Material& m = site.at_depth(-centroid.z());
    const ElementMatrix Ke =
        hex8_stiffness(x, isotropic_elasticity(m.lame_lambda(), m.shear_modulus()));
    const auto me = hex8_lumped_mass(x, m.density);
    for (int a = 0; a < 8; ++a) {
      model.lumped_mass.segment<3>(3 * e[a]).array() += me[a];
      for (int b = 0; b < 8; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            k.emplace_back(3 * e[a] + i, 3 * e[b] + j, Ke(3 * a + i, 3 * b + j));
    }
  }
  model.border = far_field_boundary(mesh, site);
  for (const BorderNode& b : model.border) {
    const Eigen::Matrix3d kb = b.stiffness(), cb = b.damping();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        k.emplace_back(3 * b.node + i, 3 * b.node + j, kb(i, j));
        c.emplace_back(3 * b.node + i, 3 * b.node + j, cb(i, j));
      }
  }
  model.stiffness.resize(dofs, dofs);
  model.stiffness.setFromTriplets(k.begin(), k.end());
  model.border_damping.resize(dofs, dofs);
  model.border_damping.setFromTriplets(c.begin(), c.end());
  model.mesh = std::move(mesh);
  model.site = site;
  return model;
}

Eigen::VectorXd solve_static(const FiniteElementModel& model, const Eigen::VectorXd& forces) {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky(model.stiffness);
  if (cholesky.info() != Eigen::Success)
    throw std::runtime_error("static solve: the stiffness matrix is not positive definite");
  return cholesky.solve(forces);
}

}  // namespace soil
