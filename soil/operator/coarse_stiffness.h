#pragma once
// The hexahedra's own trilinear stiffness with the infinite elements on the border: the
// coarse level of the static state's preconditioner (static_preconditioner.h), on the
// vertices of the cells that carry the spectral elements. Measured, it takes the static solve
// from 936 conjugate-gradient iterations (Jacobi alone) to 86 on the reference case; it is
// what remains of the trilinear engine of earlier versions (removed in 0.7).
#include <Eigen/Sparse>
#include <vector>

#include "mesh/hemisphere_mesh.h"
#include "setup/soil_profile.h"

namespace soil {

// 3 DOFs per vertex (ux, uy, uz); the `constrained` DOFs' rows and columns cleared, their
// diagonal kept.
Eigen::SparseMatrix<double> coarse_static_stiffness(const HexMesh& mesh, const SoilProfile& site,
                                                    const std::vector<int>& constrained);

}  // namespace soil
