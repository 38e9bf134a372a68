#pragma once
// Human response to the ground's motion after BS 6472-1 (2008): the vibration dose value
// VDV = (integral of a_w^4 dt)^(1/4) of the frequency-weighted acceleration, W_b for the
// vertical and W_d for the horizontal components (BS 6841 / ISO 2631-1 weightings, their
// band limits 0.4-100 Hz), from a velocity history. A day's VDV of N equal events is
// N^(1/4) times one's; BS 6472-1's Table 1 ranges for residential buildings are compared
// against it. Here on the free field: a building's own floors can amplify or reduce it.
#include <complex>
#include <vector>

namespace report {

enum class Weighting { wb_vertical, wd_horizontal };

// |W(f)| (the weighting's modulus, dimensionless).
double weighting(Weighting w, double frequency);

// VDV [m/s^1.75] of the weighted acceleration derived from the velocity v [m/s] sampled at dt.
double vibration_dose(const std::vector<double>& velocity, double dt, Weighting w);

// BS 6472-1 Table 1, residential buildings: the lower bound of "low probability of adverse
// comment" (0.2 m/s^1.75 over a 16 h day, 0.1 over an 8 h night).
constexpr double vdv_day_low = 0.2, vdv_night_low = 0.1;

}  // namespace report
