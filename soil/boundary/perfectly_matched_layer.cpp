#include "boundary/perfectly_matched_layer.h"

#include <cmath>
#include <stdexcept>

namespace soil {

PerfectlyMatchedLayer PerfectlyMatchedLayer::design(const Eigen::Vector3d& centre, double radius,
                                                    double thickness, double fastest_speed,
                                                    double reflection) {
  if (!(thickness > 0 && thickness < radius))
    throw std::invalid_argument("perfectly matched layer: the thickness must be in (0, R)");
  if (!(reflection > 0 && reflection < 1))
    throw std::invalid_argument("perfectly matched layer: the reflection must be in (0, 1)");
  return {centre, radius - thickness, thickness,
          3 * fastest_speed * std::log(1 / reflection) / (2 * thickness)};
}

PerfectlyMatchedLayer::Point PerfectlyMatchedLayer::at(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d offset = x - centre;
  const double r = offset.norm();
  Point p{r > 0 ? Eigen::Vector3d(offset / r) : Eigen::Vector3d::UnitX(), 0, 0};
  if (r <= inner_radius || !active()) return p;
  const double s = (r - inner_radius) / thickness;
  p.d = peak_damping * s * s;
  p.a = peak_damping * thickness * s * s * s / 3 / r;
  return p;
}

}  // namespace soil
