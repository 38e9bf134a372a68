#pragma once
// Damping of the ground as a viscoelastic solid with near-constant Q over the band, instead
// of Rayleigh damping (whose stiffness part, far past critical at the mesh's highest
// frequencies, shortened the explicit step): a generalised Maxwell body (Emmerich and Korn
// 1987; Moczo and Kristek 2005) of L mechanisms with relaxation frequencies w_l spread over
// the band,
//   sigma = C_U : (eps - sum_l Y_l zeta_l),   d zeta_l / dt + w_l zeta_l = w_l eps,
// one set of weights Y_l for P and S waves (Q_P = Q_S = 1 / (2 xi)). The weights are fitted
// by least squares to Q^-1 = 2 xi over the band; the unrelaxed moduli C_U are set so that the
// given wave speeds hold at the reference frequency (the band's geometric centre).
#include <complex>
#include <vector>

namespace soil {

struct ViscoelasticDamping {
  double damping_ratio = 0;                    // the xi it was fitted to
  double reference_frequency = 1;              // [Hz] where the given speeds hold
  std::vector<double> relaxation_frequencies;  // w_l [rad/s]
  std::vector<double> weights;                 // Y_l, for xi (scaled for other ratios)

  bool active() const { return !weights.empty(); }
  // M(f) / M_U with the weights scaled by `scale` (a layer's xi over this xi).
  std::complex<double> modulus_ratio(double frequency, double scale = 1) const;
  // The damping ratio achieved at f: Im M / (2 Re M).
  double ratio_at(double frequency, double scale = 1) const;
  // M_U over the modulus of the given speed at the reference frequency (>= 1).
  double unrelaxed_factor(double scale = 1) const;
  double weight_sum() const;  // sum of Y_l: the relaxed modulus is M_U (1 - this)
  // The phase speed at f over the given speed (1 at the reference frequency).
  double speed_ratio(double frequency, double scale = 1) const;
};

// Throws std::invalid_argument unless 0 <= xi < 0.5 and 0 < f1 < f2. xi = 0 gives none.
ViscoelasticDamping fit_constant_q(double xi, double f1_hz, double f2_hz, int mechanisms = 3);

}  // namespace soil
