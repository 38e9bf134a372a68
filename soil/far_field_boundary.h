#pragma once
// What the spherical border does for the waves leaving the model: per border node, a
// Lysmer-Kuhlemeyer dashpot (normal rho c_p, tangential rho c_s, per tributary area) at the
// finite/infinite interface, and the static stiffness of the ground beyond it, as distributed
// springs K_n = 1.33 G / R, K_t = 0.67 G / R per area (the far-field stiffness that infinite
// elements provide; coefficients of the 3D viscoelastic artificial boundary).
#include <Eigen/Dense>
#include <vector>

#include "hemisphere_mesh.h"
#include "soil_profile.h"

namespace soil {

struct BorderNode {
  int node;
  Eigen::Vector3d normal;                         // outward
  double area;                                    // tributary [m^2]
  double normal_damping, tangential_damping;      // [N s/m]
  double normal_stiffness, tangential_stiffness;  // [N/m]

  // The 3x3 matrices c_n n n^T + c_t (I - n n^T) and likewise for the springs.
  Eigen::Matrix3d damping() const;
  Eigen::Matrix3d stiffness() const;
};

std::vector<BorderNode> far_field_boundary(const HemisphereMesh& mesh, const SoilProfile& site);

}  // namespace soil
