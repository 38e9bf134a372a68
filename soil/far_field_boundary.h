#pragma once
// What the spherical border does for the waves leaving the model: per border node, a
// Lysmer-Kuhlemeyer dashpot (normal rho c_p, tangential rho c_s, per tributary area) at the
// finite/infinite interface, and the static stiffness of the ground beyond it, as distributed
// springs K_n = 2 G / R, K_t = G / R per area (Deeks and Randolph's values for a 3D
// spherical border: the far-field stiffness that infinite elements provide). With them, the
// settlement under a surface load matches Boussinesq within about 1 % out to 3/8 R;
// the 1.33/0.67 of other viscoelastic boundaries left it 15-25 % too soft.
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
