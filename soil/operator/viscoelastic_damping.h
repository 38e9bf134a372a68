#pragma once
// Damping of the ground as a viscoelastic solid, instead of Rayleigh damping (whose stiffness
// part, far past critical at the mesh's highest frequencies, shortened the explicit step): a
// generalised Maxwell body (Emmerich and Korn 1987; Moczo and Kristek 2005) of L mechanisms
// with relaxation frequencies w_l,
//   sigma = C_U : (eps - sum_l Y_l zeta_l),   d zeta_l / dt + w_l zeta_l = w_l eps,
// one set of weights Y_l for P and S waves (Q_P = Q_S = 1 / (2 xi)), so that
//   M(w) / M_U = 1 - sum_l Y_l w_l / (w_l + i w)   (time factor exp(i w t)).
// Two fits of the weights (site.damping_model):
//  - constant Q (fit_constant_q): Q^-1 = 2 xi over [1 Hz, f_max], the unrelaxed moduli set so
//    that the given speeds hold at the reference frequency; dispersive across the band, as
//    any causal constant Q (Kramers-Kronig);
//  - hysteretic (hysteretic_damping_fit.h): M(w) / M_h = 1 + 2 i xi itself, real and imaginary
//    parts, over the band where the loads have their energy, M_h the given speeds' modulus.
#include <complex>
#include <vector>

#include "setup/damping_choice.h"

namespace soil {

struct ViscoelasticDamping {
  DampingModel model = DampingModel::constant_q;
  double damping_ratio = 0;                    // the xi it was fitted to
  double reference_frequency = 1;              // [Hz] constant Q: where the given speeds hold
  double band_low = 1, band_high = 2;          // [Hz] the band fitted over
  std::vector<double> relaxation_frequencies;  // w_l [rad/s]
  std::vector<double> weights;                 // Y_l, for xi (scaled for other ratios)
  double fitted_unrelaxed = 1;                 // hysteretic: the fit's a = M_U / M_h

  bool active() const { return !weights.empty(); }
  // M / M_U at the angular frequency w (complex allowed: w - i eta) with the weights scaled by
  // `scale` (a layer's xi over this xi).
  std::complex<double> ratio_at_angular(std::complex<double> w, double scale = 1) const;
  // M(f) / M_U.
  std::complex<double> modulus_ratio(double frequency, double scale = 1) const;
  // The damping ratio achieved at f: Im M / (2 Re M).
  double ratio_at(double frequency, double scale = 1) const;
  // The weights' scale for a layer of damping ratio `ratio` times this xi: constant Q, the
  // ratio; hysteretic, the ratio a / (1 + ratio (a - 1)), so that the layer's modulus is the
  // fit to its own xi exactly (the fit is linear in xi: a - 1 and b scale with it, Y = b / a
  // does not).
  double layer_scale(double ratio) const;
  // M_U over the given speed's modulus M_h: constant Q, the given speed at the reference
  // frequency (>= 1); hysteretic, 1 + ratio (a - 1) for the layer of this scale.
  double unrelaxed_factor(double scale = 1) const;
  double weight_sum() const;  // sum of Y_l: the relaxed modulus is M_U (1 - this)
  // The phase speed at f over the given speed (constant Q: 1 at the reference frequency).
  double speed_ratio(double frequency, double scale = 1) const;
};

// Throws std::invalid_argument unless 0 <= xi < 0.5 and 0 < f1 < f2. xi = 0 gives none.
ViscoelasticDamping fit_constant_q(double xi, double f1_hz, double f2_hz, int mechanisms = 3);

}  // namespace soil
