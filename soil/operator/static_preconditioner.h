#pragma once
// A two-level preconditioner for the static state's conjugate gradients on the spectral
// elements: Jacobi on the GLL nodes plus a coarse correction on the hexahedra's vertices,
//   M^-1 r = D^-1 r + P A_c^-1 P^T r,
// with P the trilinear interpolation from the vertices to the GLL nodes (exact: the trilinear
// fields are among the spectral ones), A_c the trilinear hexahedra's stiffness with the
// infinite elements, factorised once by CHOLMOD (a few thousand vertices). Jacobi alone leaves
// the long-wave part of the error to hundreds of iterations; the coarse level takes it.
#include <Eigen/Sparse>
#include <memory>

#include "mesh/case_matrix.h"
#include "mesh/nodal_mesh.h"
#include "setup/soil_profile.h"

namespace soil {

class StaticPreconditioner {
 public:
  // `diagonal`: the fine operator's; `constrained`: DOFs held at zero (fine numbering).
  StaticPreconditioner(const NodalMesh& mesh, const SoilProfile& site,
                       const Eigen::VectorXd& diagonal, const std::vector<int>& constrained);
  ~StaticPreconditioner();
  void apply(const CaseMatrix& r, CaseMatrix& z) const;

 private:
  Eigen::VectorXd inverse_diagonal_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> interpolation_;  // fine DOFs x vertex DOFs
  struct Coarse;
  std::unique_ptr<Coarse> coarse_;
};

}  // namespace soil
