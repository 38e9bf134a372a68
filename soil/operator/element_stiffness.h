#pragma once
// One spectral element's stiffness matrix, assembled: what the matrix-free kernel applies
// (elastic_operator.h), with the same GLL quadrature, geometry and material at each point, as
// a dense (3 q) x (3 q) matrix, DOF 3 p + c for the element's node p and component c. Stiff
// elements stepped implicitly (stepping/implicit_elements.h) need it to factorise.
#include <Eigen/Dense>

#include "mesh/nodal_mesh.h"
#include "operator/elastic_operator.h"

namespace soil {

Eigen::MatrixXd element_stiffness(const NodalMesh& mesh, int element, const MaterialAt& material);

// Its lumped mass per node (rho w det J at each GLL point), as the operator sums it.
Eigen::VectorXd element_point_masses(const NodalMesh& mesh, int element,
                                     const MaterialAt& material);

}  // namespace soil
