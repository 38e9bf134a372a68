#include "rayleigh_damping.h"

#include <numbers>
#include <stdexcept>

namespace soil {

double RayleighDamping::ratio_at(double f) const {
  const double w = 2 * std::numbers::pi * f;
  return alpha / (2 * w) + beta * w / 2;
}

RayleighDamping fit_rayleigh_damping(double xi, double f1, double f2) {
  if (!(f1 > 0) || !(f2 > f1)) throw std::invalid_argument("Rayleigh damping: needs 0 < f1 < f2");
  if (!(xi >= 0))
    throw std::invalid_argument("Rayleigh damping: the damping ratio must not be negative");
  const double w1 = 2 * std::numbers::pi * f1, w2 = 2 * std::numbers::pi * f2;
  return {2 * xi * w1 * w2 / (w1 + w2), 2 * xi / (w1 + w2)};
}

}  // namespace soil
