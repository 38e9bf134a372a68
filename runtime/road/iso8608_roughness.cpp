#include "road/iso8608_roughness.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

namespace bumpwave {

double Iso8608Roughness::spectral_density_n0(char c) {
  if (c < 'A' || c > 'E')
    throw std::invalid_argument("iso8608: class must be one of A, B, C, D, E");
  return 16e-6 * std::pow(4.0, c - 'A');
}

Iso8608Roughness::Iso8608Roughness(char class_letter, unsigned seed, double start, double end)
    : start_(start), end_(end) {
  const double g0 = spectral_density_n0(class_letter), n0 = 0.1;
  if (!(end > start + 2))
    throw std::invalid_argument("iso8608: the rough stretch must be longer than 2 m");
  std::mt19937_64 random(seed);
  const int count = 400;
  const double n_min = 0.011, n_max = 2.83;
  const double ratio = std::pow(n_max / n_min, 1.0 / count);  // geometric spacing
  for (int i = 0; i < count; ++i) {
    const double lo = n_min * std::pow(ratio, i), hi = lo * ratio, n = std::sqrt(lo * hi);
    const double gd = g0 * std::pow(n / n0, -2.0);
    // mt19937_64's output is fixed by the standard; its distributions are not.
    const double phase = 2 * std::numbers::pi * static_cast<double>(random() >> 11) * 0x1.0p-53;
    waves_.push_back({std::sqrt(2 * gd * (hi - lo)), 2 * std::numbers::pi * n, phase});
  }
  tabulate();
}

// Each wave's phasor turned by exp(i k h) from node to node, set afresh from its cosine every
// 1000 nodes (the turns' rounding then stays near 1e-13).
void Iso8608Roughness::tabulate() {
  const std::size_t nodes = static_cast<std::size_t>(std::ceil((end_ - start_) / grid_step)) + 2;
  grid_height_.assign(nodes, 0.0), grid_slope_.assign(nodes, 0.0);
  for (const Wave& w : waves_) {
    const std::complex<double> turn = std::polar(1.0, w.wavenumber * grid_step);
    std::complex<double> phasor;
    for (std::size_t i = 0; i < nodes; ++i) {
      if (i % 1000 == 0)
        phasor =
            std::polar(1.0, w.wavenumber * (start_ + static_cast<double>(i) * grid_step) + w.phase);
      grid_height_[i] += w.amplitude * phasor.real();
      grid_slope_[i] -= w.amplitude * w.wavenumber * phasor.imag();
      phasor *= turn;
    }
  }
}

double Iso8608Roughness::sum(double s) const {
  double z = 0;
  for (const Wave& w : waves_) z += w.amplitude * std::cos(w.wavenumber * s + w.phase);
  return z;
}

// The cubic Hermite interpolant of the grid and its exact derivative.
double Iso8608Roughness::raw(double s) const {
  const double u = (s - start_) / grid_step;
  const std::size_t i = std::min(static_cast<std::size_t>(u), grid_height_.size() - 2);
  const double t = u - static_cast<double>(i), h = grid_step;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t),
               h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  return h00 * grid_height_[i] + h10 * h * grid_slope_[i] + h01 * grid_height_[i + 1] +
         h11 * h * grid_slope_[i + 1];
}

double Iso8608Roughness::raw_slope(double s) const {
  const double u = (s - start_) / grid_step;
  const std::size_t i = std::min(static_cast<std::size_t>(u), grid_height_.size() - 2);
  const double t = u - static_cast<double>(i), h = grid_step;
  const double d00 = 6 * t * (t - 1), d10 = (1 - t) * (1 - 3 * t), d01 = -d00,
               d11 = t * (3 * t - 2);
  return (d00 * grid_height_[i] + d01 * grid_height_[i + 1]) / h + d10 * grid_slope_[i] +
         d11 * grid_slope_[i + 1];
}

// A smooth ramp of 1 m at each end, so the rough stretch starts without a step.
double Iso8608Roughness::window(double s) const {
  const double u = std::min(s - start_, end_ - s);
  if (u <= 0) return 0;
  if (u >= 1) return 1;
  return 0.5 - 0.5 * std::cos(std::numbers::pi * u);
}

double Iso8608Roughness::window_slope(double s) const {
  const double a = s - start_, b = end_ - s;
  const double u = std::min(a, b);
  if (u <= 0 || u >= 1) return 0;
  return (a < b ? 1 : -1) * 0.5 * std::numbers::pi * std::sin(std::numbers::pi * u);
}

double Iso8608Roughness::exact_height(double s) const {
  return window(s) * sum(s);
}

double Iso8608Roughness::height(double s) const {
  const double w = window(s);
  return w == 0 ? 0 : w * raw(s);
}

double Iso8608Roughness::slope(double s) const {
  if (window(s) == 0) return 0;
  return window(s) * raw_slope(s) + window_slope(s) * raw(s);
}

}  // namespace bumpwave
