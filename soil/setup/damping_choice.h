#pragma once
// How the causal ground stands in for the site's hysteretic damping (site.damping_model;
// operator/viscoelastic_damping.h): constant Q over [1 Hz, f_max] with the given speeds at one
// frequency, or the hysteretic modulus itself fitted over a band, weighted by the spectrum of
// the loads there (or uniformly in log f over a band given in the run file).
#include <vector>

namespace soil {

enum class DampingModel { constant_q, hysteretic };

struct DampingBand {
  double low = 0, high = 0;  // [Hz]
  // The weight per log f at these frequencies [Hz], linear between them; empty: uniform.
  std::vector<double> frequencies, weights;
};

}  // namespace soil
