#pragma once
// The mapped infinite element on a border face (Zienkiewicz, Emson and Bettess' decay mapping,
// massless and statically condensed onto the face's four nodes): the ground beyond the
// spherical border, from the face out along the rays from the pole (the mesh's centre) to
// infinity, with the displacement decaying as 1/r,
//   x(xi, eta, s) = c + 2 / (1 - s) (x_face(xi, eta) - c),
//   u(xi, eta, s) = (1 - s) / 2 sum_i N_i(xi, eta) u_i,      s in [-1, 1).
// That decay is the far field of a force on the ground (Kelvin's and Boussinesq's fields are
// f(direction) / r), so these elements carry the static stiffness of the ground outside. In a
// homogeneous region the integrand does not depend on s (strains fall as 1/r^2, volume grows as
// r^4 in s), so two Gauss points along s are exact; in layers each point takes its material.
// The element has no mass (its kinetic energy diverges with 1/r decay); the waves leaving
// through the border are taken by the dashpots of far_field_boundary.h.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <array>

#include "mesh/gll_basis.h"
#include "mesh/hemisphere_mesh.h"
#include "mesh/hex8_element.h"
#include "mesh/nodal_mesh.h"
#include "setup/soil_profile.h"

namespace soil {

using FaceNodes = Eigen::Matrix<double, 4, 3>;  // the face's corners, one row per node
using FaceMatrix = Eigen::Matrix<double, 12, 12>;

// The condensed stiffness on the face's DOFs (node by node: ux, uy, uz), with `pole` the
// origin of the rays. Throws std::invalid_argument if the face is not seen from the pole.
FaceMatrix infinite_element_stiffness(const FaceNodes& face, const Eigen::Vector3d& pole,
                                      const ElasticityAt& D);

// Every border face's infinite element, assembled on the mesh's DOFs (3 per node; pole at the
// mesh's centre, each Gauss point with the material of its depth).
Eigen::SparseMatrix<double> infinite_elements(const HexMesh& mesh, const SoilProfile& site);

// The same element on a spectral face: the displacement of the face's (p+1)^2 GLL nodes
// (tensor Lagrange basis, quadrature on those nodes as in the volume), the geometry the
// corners' bilinear map; node order i + (p+1) j at (x_i, x_j) of the corners' coordinates.
Eigen::MatrixXd infinite_element_stiffness(const FaceNodes& face, const Eigen::Vector3d& pole,
                                           const ElasticityAt& D, const GllBasis& basis);

// Every border face's infinite element on the spectral mesh's DOFs.
Eigen::SparseMatrix<double> infinite_elements(const NodalMesh& mesh, const SoilProfile& site);

}  // namespace soil
