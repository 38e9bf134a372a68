#include "mesh/topography.h"

#include <algorithm>
#include <cmath>

namespace soil {

double Topography::surface(double y) const {
  if (flat() || !(height > 0)) return 0;
  const double r = std::abs(y - centre_y), a = road_half_width(), b = foot_half_width();
  const double depth_or_height = kind == Kind::embankment ? height : -height;
  if (r <= a) return depth_or_height;
  if (r >= b) return 0;
  return depth_or_height * (b - r) / (b - a);
}

double Topography::cutting_reach(double min_reach) const {
  return std::max(3 * slope * height, min_reach);
}

double Topography::moved_half_width(double min_reach) const {
  if (flat()) return 0;
  return kind == Kind::embankment ? foot_half_width()
                                  : road_half_width() + cutting_reach(min_reach);
}

double shaped_y(const Topography& t, double reach, double y, double z) {
  const double offset = y - t.centre_y, r = std::abs(offset);
  const double side = offset < 0 ? -1.0 : 1.0;
  const double tolerance = 1e-9 * std::max(1.0, t.foot_half_width());
  switch (t.kind) {
    case Topography::Kind::flat: return y;
    case Topography::Kind::embankment:
      // Fill nodes only stand above the original ground (z > 0), within the base.
      if (z <= 0) return y;
      return y - offset * t.slope * std::min(z, t.height) / t.foot_half_width();
    case Topography::Kind::cutting: {
      const double depth = -z, a = t.road_half_width();
      if (depth >= t.height || depth < 0 || r < a - tolerance || r >= a + reach) return y;
      return y + side * t.slope * (t.height - depth) * (1 - (r - a) / reach);
    }
  }
  return y;
}

}  // namespace soil
