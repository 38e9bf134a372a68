#pragma once
// A road shape of limited width across the road: a speed cushion, a pothole or a manhole
// cover under one wheel. Its profile along the road is scaled, for each tyre, by how much of
// the tyre's contact width it covers: 1 on its top, falling linearly to 0 over its side
// ramps, averaged over the tyre's width. So a bus straddling a 1.7 m cushion with its wheels
// 2 m apart sees nothing of it, and a car with 1.5 m between its wheels rides over it.
#include <memory>

#include "road/road_profile.h"

namespace bumpwave {

struct LateralShape {
  std::shared_ptr<const RoadProfile> profile;  // along the road, at full height
  double centre = 0;                           // lateral position of its middle, y [m]
  double width = 0;                            // overall, side ramps included [m]
  double side = 0;                             // width of each side ramp [m]

  // The mean share of the shape's height under a contact of `contact_width` centred at y.
  double coverage(double y, double contact_width) const;
};

}  // namespace bumpwave
