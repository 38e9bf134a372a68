#pragma once
// What the outer border (a sphere, or a box's sides and bottom) does for the waves leaving the
// model while it is stepped in time: per border node, Lysmer-Kuhlemeyer dashpots (normal rho c_p,
// tangential rho c_s, per tributary area) at the finite/infinite interface, in parallel with
// distributed springs K_n = 4 G / R, K_t = 3 G / R per area (R: the node's distance from the
// centre): the static stiffness of a spherical cavity's breathing mode (whose waves are pure P, the
// normal dashpot's) and of its torsion (pure S, the tangential one's), so that each direction has
// its wave's low- and high-frequency limits. The static state itself comes from the infinite
// elements (infinite_element.h); stepping holds their reaction and the springs take the increments
// (stepping/ground_model.h).
#include <Eigen/Dense>
#include <vector>

#include "mesh/nodal_mesh.h"
#include "setup/soil_profile.h"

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

// The border's dashpots and springs at the GLL nodes of the border faces (tributary areas and
// normals from the faces' GLL quadrature); a hanging node's share goes to its masters.
std::vector<BorderNode> border_nodes(const NodalMesh& mesh, const SoilProfile& site);

}  // namespace soil
