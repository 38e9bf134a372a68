#pragma once
// The viscoelastic ground (viscoelastic_damping.h) fitted to the hysteretic modulus itself:
// soil dynamics gives a site's damping as M_h (1 + 2 i xi), frequency-independent speeds and
// losses, which no causal solid has over all frequencies; over a band it can come close. With
//   M(w) / M_h = a - sum_l b_l w_l / (w_l + i w),   a = M_U / M_h, b_l = a Y_l >= 0 (passive),
// sum_k q_k |M(w_k) / M_h - (1 + 2 i xi)|^2 over the band's frequencies is linear least
// squares in (a, b) with b >= 0. Real and imaginary parts alike: an error dM in M moves the
// complex wavenumber by dM / (2 M) either way (speed or attenuation). Mechanisms inside the
// band make Q flat but the speeds rise across it (Kramers-Kronig); mechanisms outside it give
// losses like A / f + B f with little dispersion: the fit trades the two. The problem is
// linear in xi (a - 1 and b scale with it): a layer's modulus is the fit to its own xi exactly
// with its weights scaled (ViscoelasticDamping::layer_scale) and its own M_U.
#include <functional>

#include "operator/viscoelastic_damping.h"

namespace soil {

struct HysteresisFit {
  int mechanisms = 4;
  // Relaxation frequencies log-spaced from f1 / spread to f2 * spread.
  double spread = 4;
  // q(f): the weight of frequency f in the band (the loads' spectrum); empty: uniform in log f.
  std::function<double(double)> weight = {};
};

// Throws std::invalid_argument unless 0 <= xi < 0.5, 0 < f1 < f2, mechanisms in [1, 8] and
// spread >= 1. xi = 0 gives none.
ViscoelasticDamping fit_hysteretic(double xi, double f1_hz, double f2_hz,
                                   const HysteresisFit& options = {});

}  // namespace soil
