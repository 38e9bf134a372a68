#include "boundary/perfectly_matched_layer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {

PerfectlyMatchedLayer PerfectlyMatchedLayer::design(const Eigen::Vector3d& centre, double radius,
                                                    double thickness, double fastest_speed,
                                                    double reflection) {
  if (!(thickness > 0 && thickness < radius))
    throw std::invalid_argument("perfectly matched layer: the thickness must be in (0, R)");
  if (!(reflection > 0 && reflection < 1))
    throw std::invalid_argument("perfectly matched layer: the reflection must be in (0, 1)");
  PerfectlyMatchedLayer layer;
  layer.centre = centre, layer.inner_radius = radius - thickness, layer.thickness = thickness;
  layer.peak_damping = 3 * fastest_speed * std::log(1 / reflection) / (2 * thickness);
  return layer;
}

PerfectlyMatchedLayer PerfectlyMatchedLayer::design_box(const Eigen::Vector3d& centre,
                                                        const Eigen::Vector3d& extent,
                                                        double thickness, double fastest_speed,
                                                        double reflection) {
  if (!(thickness > 0 && thickness < extent.minCoeff()))
    throw std::invalid_argument(
        "perfectly matched layer: the thickness must be positive and less than the box's "
        "half-length, half-width and depth");
  PerfectlyMatchedLayer layer =
      design(centre, extent.minCoeff(), thickness, fastest_speed, reflection);
  layer.shape = DomainShape::box;
  layer.frequency_shift =
      std::max(2 * std::numbers::pi * 5, layer.peak_damping / largest_damping_per_shift);
  layer.inner_extent = extent - Eigen::Vector3d::Constant(thickness);
  return layer;
}

double PerfectlyMatchedLayer::largest_step() const {
  return active() ? largest_damping_step / peak_damping : std::numeric_limits<double>::infinity();
}

// A point is a sphere's layer's (d, a) or a box's (axes), never both.
double PerfectlyMatchedLayer::Point::damping() const {
  return d > 0 ? d + 2 * a : axes.sum();
}
double PerfectlyMatchedLayer::Point::stiffness() const {
  return d > 0 ? 2 * a * d + a * a
               : axes.x() * axes.y() + axes.y() * axes.z() + axes.z() * axes.x();
}
double PerfectlyMatchedLayer::Point::integral() const {
  return d > 0 ? a * a * d : axes.prod();
}

PerfectlyMatchedLayer::Point PerfectlyMatchedLayer::at(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d offset = x - centre;
  if (shape == DomainShape::box) {
    Point p{Eigen::Vector3d::UnitZ(), 0, 0};
    if (!active()) return p;
    // Depth below the surface is -z: the layer is at the bottom only.
    const Eigen::Vector3d reach(std::abs(offset.x()), std::abs(offset.y()), -offset.z());
    for (int k = 0; k < 3; ++k)
      if (const double s = (reach[k] - inner_extent[k]) / thickness; s > 0)
        p.axes[k] = peak_damping * s * s;
    return p;
  }
  const double r = offset.norm();
  Point p{r > 0 ? Eigen::Vector3d(offset / r) : Eigen::Vector3d::UnitX(), 0, 0};
  if (r <= inner_radius || !active()) return p;
  const double s = (r - inner_radius) / thickness;
  p.d = peak_damping * s * s;
  p.a = peak_damping * thickness * s * s * s / 3 / r;
  return p;
}

}  // namespace soil
