#pragma once
// The sampling both sides of the transfer functions share: a window's samples at the
// receivers' rate, and the transform's length that holds a window's loads, their taper to
// zero after it and the recorded response without wrapping round.
#include <cmath>

#include "simulation/run_model.h"  // window_samples

namespace soil {

// The loads' change is tapered to zero over this long after the window: a sudden removal
// would ring through the band limit's filter into the window's end.
constexpr double load_taper_seconds = 0.1;

inline long taper_samples(double sample_step) {
  return std::lround(std::ceil(load_taper_seconds / sample_step));
}

// The smallest 2^a 3^b 5^c at least window + taper + recorded and a taper's length more, for
// the band limit's spread in time (fast transforms).
inline int transform_length(long window, long recorded, double sample_step) {
  const long least = window + 2 * taper_samples(sample_step) + recorded;
  for (long n = least;; ++n) {
    long m = n;
    for (long f : {2L, 3L, 5L})
      while (m % f == 0) m /= f;
    if (m == 1) return static_cast<int>(n);
  }
}

}  // namespace soil
