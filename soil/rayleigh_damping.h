#pragma once
// Rayleigh damping C = alpha M + beta K fitted to a damping ratio xi over a frequency band:
// xi(f) = alpha / (2 w) + beta w / 2 equals xi at both ends of [f1, f2] and stays below it
// between them.
namespace soil {

struct RayleighDamping {
  double alpha;  // [1/s]
  double beta;   // [s]
  double ratio_at(double frequency_hz) const;
};

RayleighDamping fit_rayleigh_damping(double xi, double f1_hz, double f2_hz);

}  // namespace soil
