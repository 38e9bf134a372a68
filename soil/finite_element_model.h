#pragma once
// The assembled ground model: stiffness (elastic elements plus the far-field springs of
// the border), lumped mass and the border's dashpots, over a hemisphere mesh. Material by
// element centroid depth.
#include <Eigen/Sparse>

#include "far_field_boundary.h"
#include "hemisphere_mesh.h"
#include "soil_profile.h"

namespace soil {

struct FiniteElementModel {
  HemisphereMesh mesh;
  SoilProfile site{{}, {}};
  std::vector<BorderNode> border;
  Eigen::SparseMatrix<double> stiffness;  // 3 DOFs per node (ux, uy, uz)
  Eigen::SparseMatrix<double> border_damping;
  Eigen::VectorXd lumped_mass;  // per DOF
  int dofs() const { return static_cast<int>(lumped_mass.size()); }
};

FiniteElementModel assemble(HemisphereMesh mesh, const SoilProfile& site);

// The static displacement under the given nodal forces (sparse Cholesky, CHOLMOD).
Eigen::VectorXd solve_static(const FiniteElementModel& model, const Eigen::VectorXd& forces);

}  // namespace soil
