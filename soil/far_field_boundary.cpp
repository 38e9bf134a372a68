#include "far_field_boundary.h"

namespace soil {

Eigen::Matrix3d BorderNode::damping() const {
  const Eigen::Matrix3d nn = normal * normal.transpose();
  return normal_damping * nn + tangential_damping * (Eigen::Matrix3d::Identity() - nn);
}

Eigen::Matrix3d BorderNode::stiffness() const {
  const Eigen::Matrix3d nn = normal * normal.transpose();
  return normal_stiffness * nn + tangential_stiffness * (Eigen::Matrix3d::Identity() - nn);
}

}  // namespace soil
