#pragma once
// What a population of passages gives at a receiver: the PPV that a share of the passages
// does not exceed, and a period's vibration dose from the passages drawn.
#include <vector>

namespace report {

// The value that a share p in [0, 1] of the samples does not exceed, linear between the
// sorted samples (Hyndman and Fan's definition 7, the default of R and NumPy): p = 0 the
// least, 1 the largest. Throws std::invalid_argument for no samples or p outside [0, 1].
double percentile(std::vector<double> samples, double p);

// BS 6472-1: a period's VDV from its passages' VDVs, (sum of VDV^4)^(1/4); for `passages` in
// the period drawn like the N sampled, the sum is n / N times the sampled passages' sum.
double period_dose(const std::vector<double>& sampled_vdv, double passages);

}  // namespace report
