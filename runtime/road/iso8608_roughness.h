#pragma once
// Random road roughness after ISO 8608: a displacement spectral density
// Gd(n) = Gd(n0) (n / n0)^-2, n0 = 0.1 cycle/m, with Gd(n0) = 16e-6 m^3 for class A and four
// times more per class (B 64e-6, C 256e-6, D 1024e-6, E 4096e-6). The profile is a sum of
// cosines over 0.011 to 2.83 cycle/m with random phases from a seeded generator whose output
// the C++ standard fixes, so a seed gives the same road everywhere. The sum is evaluated once
// on a 1 cm grid and interpolated (cubic Hermite from the exact heights and slopes, within
// 1e-5 of the waves' amplitude): a tyre samples the road thousands of times a step, and 400
// cosines each made a rough road's vehicle run 250 times slower than a smooth one's.
#include <vector>

#include "road/road_profile.h"

namespace bumpwave {

class Iso8608Roughness final : public RoadProfile {
 public:
  // class_letter 'A'..'E'; the roughness runs over [start, end] and fades in and out over 1 m.
  Iso8608Roughness(char class_letter, unsigned seed, double start, double end);
  double height(double s) const override;
  double slope(double s) const override;

  static double spectral_density_n0(char class_letter);  // Gd(n0) [m^3]
  double exact_height(double s) const;  // the sum of the cosines itself (window included)

 private:
  struct Wave {
    double amplitude, wavenumber, phase;  // z = A cos(k s + phase), k = 2 pi n
  };
  static constexpr double grid_step = 0.01;  // [m]; the shortest wave is 0.35 m long
  std::vector<Wave> waves_;
  double start_, end_;
  std::vector<double> grid_height_, grid_slope_;  // the sum at start_ + i grid_step
  void tabulate();
  double sum(double s) const;
  double raw(double s) const;
  double raw_slope(double s) const;
  double window(double s) const;
  double window_slope(double s) const;
};

}  // namespace bumpwave
