#include "loads/test_pulse.h"

#include <cmath>
#include <numbers>

namespace soil {

double pulse_shape(const TestPulse& pulse, double t) {
  const double pi = std::numbers::pi;
  switch (pulse.kind) {
    case PulseKind::hann:
      return t < pulse.duration ? std::pow(std::sin(pi * t / pulse.duration), 2) : 0.0;
    case PulseKind::ricker: {
      const double a = pi * pulse.frequency * (t - 1.5 / pulse.frequency);  // centred at 1.5 / f0
      return (1 - 2 * a * a) * std::exp(-a * a);
    }
    case PulseKind::smoothed_step:
      return t < pulse.duration ? 0.5 - 0.5 * std::cos(pi * t / pulse.duration) : 1.0;
  }
  return 0;
}

}  // namespace soil
