#include "vibration_dose.h"

#include <cmath>
#include <numbers>

#include "io/spectra.h"

namespace report {
namespace {

using Complex = std::complex<double>;

// ISO 2631-1 Annex A: band limiting (high-pass f1, low-pass f2, second order Butterworth),
// the acceleration-velocity transition (f3, f4, Q4) and the upward step (f5, Q5, f6, Q6).
struct Parameters {
  double f1, f2, f3, f4, q4, f5, q5, f6, q6;
  bool step;
};

Parameters parameters_of(Weighting w) {
  if (w == Weighting::wb_vertical) return {0.4, 100, 16, 16, 0.55, 2.5, 0.9, 4, 0.95, true};
  return {0.4, 100, 2, 2, 0.63, 0, 0, 0, 0, false};  // W_d
}

Complex transfer(const Parameters& p, double f) {
  const double tau = 2 * std::numbers::pi;
  const Complex s(0, tau * f);
  const double w1 = tau * p.f1, w2 = tau * p.f2, w3 = tau * p.f3, w4 = tau * p.f4;
  const Complex high = 1.0 / (1.0 + std::sqrt(2.0) * w1 / s + (w1 / s) * (w1 / s));
  const Complex low = 1.0 / (1.0 + std::sqrt(2.0) * s / w2 + (s / w2) * (s / w2));
  const Complex transition = (1.0 + s / w3) / (1.0 + s / (p.q4 * w4) + (s / w4) * (s / w4));
  Complex step = 1;
  if (p.step) {
    const double w5 = tau * p.f5, w6 = tau * p.f6;
    step = (1.0 + s / (p.q5 * w5) + (s / w5) * (s / w5)) /
           (1.0 + s / (p.q6 * w6) + (s / w6) * (s / w6)) * (w5 / w6) * (w5 / w6);
  }
  return high * low * transition * step;
}

}  // namespace

double weighting(Weighting w, double frequency) {
  return std::abs(transfer(parameters_of(w), frequency));
}

// The acceleration i omega V weighted in the frequency domain (bumpwave::filtered), up to Nyquist.
double vibration_dose(const std::vector<double>& velocity, double dt, Weighting w) {
  if (velocity.empty() || !(dt > 0)) return 0;
  const Parameters p = parameters_of(w);
  const auto weighted_acceleration = [&](double f) {
    return f > 0 ? Complex(0, 2 * std::numbers::pi * f) * transfer(p, f) : Complex(0);
  };
  double dose = 0;
  for (double a : bumpwave::filtered(velocity, dt, weighted_acceleration, 1e300))
    dose += a * a * a * a * dt;
  return std::pow(dose, 0.25);
}

}  // namespace report
