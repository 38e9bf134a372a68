#include "road/lateral_shape.h"

#include <algorithm>
#include <cmath>

namespace bumpwave {
namespace {

// The share of full height at lateral offset d from the middle.
double share(const LateralShape& s, double d) {
  const double outside = s.width / 2 - std::abs(d);
  if (s.side <= 0) return outside >= 0 ? 1.0 : 0.0;
  return std::clamp(outside / s.side, 0.0, 1.0);
}

}  // namespace

double LateralShape::coverage(double y, double contact_width) const {
  if (contact_width <= 0) return share(*this, y - centre);
  // Midpoint rule: the share is piecewise linear, so 2000 points give it to about 1e-6.
  constexpr int n = 2000;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    sum += share(*this, y - centre + contact_width * ((i + 0.5) / n - 0.5));
  return sum / n;
}

}  // namespace bumpwave
