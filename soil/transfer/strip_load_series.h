#pragma once
// A load case's change on the road strip's DOFs as the transfer functions' convolution takes
// it: the loads sampled at the functions' rate (a direct run's step), their last value tapered
// to zero after the window, then filtered by a triangle of 2m - 1 samples and kept every m-th
// (the impulse responses are recorded with the same weights). The patches' own sharp edges
// moving over the nodes give the series content up to the step's rate; kept point by point at
// a coarser rate it would alias into the band (2 % of a lateral PPV at 10 f_max), the
// triangle's zeros at the coarse rate's multiples take it out (and its droop in the band,
// known, is divided out of the spectra). The transforms are then m times shorter.
#include <Eigen/Dense>
#include <string>

#include "loads/moving_loads.h"

namespace soil {

struct StripLoadSeries {
  Eigen::MatrixXd change;   // row i: DOF i's change from t = 0, coarse samples (taper included)
  Eigen::VectorXd initial;  // the loads at t = 0
};

// The triangle's response at f for a decimation m over the fine step: dividing the coarse
// spectra by it (times m) gives the fine series' in the band.
double triangle_response(double f, double fine_step, int decimation);

// `window` fine samples of `fine_step`, the taper `taper` fine samples long. Throws
// std::invalid_argument naming `what` when a patch leaves the strip.
StripLoadSeries strip_load_series(const MovingLoads& loads, long strip_dofs, long window,
                                  long taper, double fine_step, int decimation,
                                  const std::string& what);

}  // namespace soil
