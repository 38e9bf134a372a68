#include "loads/moving_loads.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {

MovingLoads::MovingLoads(const SurfaceLoadIntegrator& surface, std::optional<TestPulse> pulse,
                         LoadHistory history)
    : surface_(surface), pulse_(std::move(pulse)), history_(std::move(history)) {
  if (!pulse_ && history_.times.empty())
    throw std::invalid_argument("moving loads: neither a test pulse nor a load history");
}

void MovingLoads::add(double t, NodalForces forces) const {
  if (pulse_) {
    const double h = pulse_->half_size;
    surface_.add({pulse_->x, pulse_->y, h, h, pulse_->amplitude * pulse_shape(*pulse_, t), 0, 0},
                 forces);
    return;
  }
  // Linear between the samples around t; held at the ends.
  const auto& times = history_.times;
  const double tc = std::clamp(t, times.front(), times.back());
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), tc) - times.begin()),
      times.size() - 1);
  const std::size_t i0 = i == 0 ? 0 : i - 1;
  const double w = times[i] > times[i0] ? (tc - times[i0]) / (times[i] - times[i0]) : 0.0;
  for (const TyreHistory& tyre : history_.tyres) {
    const ContactSample &a = tyre.samples[i0], &b = tyre.samples[i];
    auto mix = [&](double p, double q) { return (1 - w) * p + w * q; };
    const double fz = mix(a.fz, b.fz);
    if (fz <= 0) continue;  // airborne
    // A patch of at least 2 cm, so that a point-like contact still spreads over a surface.
    surface_.add({mix(a.x, b.x), mix(a.y, b.y), std::max(0.02, mix(a.a, b.a)),
                  std::max(0.02, mix(a.b, b.b)), fz, mix(a.fx, b.fx), mix(a.fy, b.fy)},
                 forces);
  }
}

}  // namespace soil
