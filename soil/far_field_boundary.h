#pragma once
// What the spherical border does for the waves leaving the model while it is stepped in time:
// per border node, Lysmer-Kuhlemeyer dashpots (normal rho c_p, tangential rho c_s, per
// tributary area) at the finite/infinite interface, in parallel with distributed springs
// K_n = 4 G / R, K_t = 3 G / R per area: the static stiffness of a spherical cavity's breathing
// mode (whose waves are pure P, the normal dashpot's) and of its torsion (pure S, the
// tangential one's), so that each direction has its wave's low- and high-frequency limits. The
// static state itself comes from the infinite elements (infinite_element.h); stepping holds their
// reaction and the springs take the increments (spectral_model.h). Built on the spectral
// elements' border nodes by spectral_border() (spectral_model.h).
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

}  // namespace soil
