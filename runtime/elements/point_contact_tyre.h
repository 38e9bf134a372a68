#pragma once
// The simplest tyre: a radial spring and damper from the wheel centre straight down to the
// road under it. It pushes only (no force once the wheel leaves the road) and traces the
// road with one point, so it cannot envelope short obstacles (the Fromm tyre does).
#include <memory>

#include "force_element.h"
#include "road/road_profile.h"

namespace bumpwave {

struct PointContactTyreData {
  double radius;     // unloaded radius [m]
  double stiffness;  // radial [N/m]
  double damping;    // radial [N s/m]
};

class PointContactTyre final : public ForceElement {
 public:
  PointContactTyre(std::string name, FrameRef wheel_centre, PointContactTyreData data,
                   std::shared_ptr<const RoadProfile> road);
  const std::string& name() const override { return name_; }
  // Force: the normal load on the road [N].
  ElementOutput apply(const Kinematics& k, double t, BodyEfforts& efforts) const override;

 private:
  std::string name_;
  FrameRef centre_;
  PointContactTyreData data_;
  std::shared_ptr<const RoadProfile> road_;
};

}  // namespace bumpwave
