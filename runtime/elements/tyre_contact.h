#pragma once
// What a tyre tells the soil step: the contact forces and patch at an instant. Tyre
// elements implement this beside ForceElement so that the load file can ask any of them.
#include <Eigen/Dense>
#include <vector>

#include "model_interface.h"

namespace bumpwave {

struct ContactPatch {
  bool in_contact = false;
  Eigen::Vector3d force_on_road = Eigen::Vector3d::Zero();  // ground axes; z < 0 presses down
  double normal = 0, longitudinal = 0, lateral = 0;         // road frame: normal load (pressing +)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();         // where the resultant acts, on the road
  double half_length = 0, half_width = 0;                   // [m]
  std::vector<double> x, load;  // discretised pressure: position, force [N]
};

class TyreContact {
 public:
  virtual ~TyreContact() = default;
  virtual ContactPatch contact(const Kinematics& k, double t) const = 0;
};

}  // namespace bumpwave
