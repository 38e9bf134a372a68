#include "elements/point_contact_tyre.h"

#include <algorithm>

namespace bumpwave {

PointContactTyre::PointContactTyre(std::string name, FrameRef wheel_centre,
                                   PointContactTyreData data,
                                   std::shared_ptr<const RoadProfile> road)
    : name_(std::move(name)), centre_(wheel_centre), data_(data), road_(std::move(road)) {}

ElementOutput PointContactTyre::apply(const Kinematics& k, double, BodyEfforts& efforts) const {
  const FrameKinematics& c = centre_.in(k);
  const double s = c.p.x();
  const double deflection = data_.radius - (c.p.z() - road_->height(s));
  if (deflection <= 0) return {0, 0};
  const double deflection_rate = -(c.v.z() - road_->slope(s) * c.v.x());
  const double N = std::max(0.0, data_.stiffness * deflection + data_.damping * deflection_rate);
  const Eigen::Vector3d F{0, 0, N};
  efforts.add_force(k, centre_, F);
  return {N, F.dot(c.v)};
}

}  // namespace bumpwave
