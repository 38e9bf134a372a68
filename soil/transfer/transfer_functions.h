#pragma once
// The ground's transfer functions for one site, mesh and receiver set, by reciprocity: the
// displacement along the road's strip (road_strip.h) under a unit impulse at each receiver in
// each direction equals, the operator being symmetric, the receiver's displacement in that
// direction under a unit impulse at the strip's node. Any load case on the strip is then a sum
// over its nodes of the loads against these (transfer_receivers.h). Kept as spectra, below
// 2 f_max (the receivers are low-passed at f_max): the file is docs/transfer-format.md.
#include <Eigen/Dense>
#include <array>
#include <complex>
#include <string>
#include <vector>

namespace soil {

struct TransferFunctions {
  std::string key;  // transfer_key(): site, damping, mesh, border, resolution, receivers
  std::vector<std::array<double, 2>> receivers;
  double time_step = 0;      // the run's step [s]
  int stride = 1;            // steps per sample of the functions (a divisor of output_stride)
  int output_stride = 1;     // steps per sample of the receivers (as a direct run records)
  double duration = 0;       // the longest window served [s]
  double recorded = 0;       // how long the impulses' response was stepped [s]
  int transform_length = 0;  // N: samples of the (zero-padded) transform
  int bins = 0;              // K: the frequencies k / (N sample_step()) below max_frequency
  double max_frequency = 0;
  std::vector<int> nodes;  // the strip's, ascending
  // Per case c = 3 r + d (receiver r, direction x, y, z), per strip DOF i = 3 (node index) +
  // component: the static displacement under a unit force (one column per case), and the
  // spectrum of the impulse response, Sum_n u_n exp(-2 pi i k n / N), at spectra[(c 3J + i) K + k].
  Eigen::MatrixXd statics;  // 3J x cases
  std::vector<std::complex<float>> spectra;

  int cases() const { return 3 * static_cast<int>(receivers.size()); }
  long strip_dofs() const { return 3L * static_cast<long>(nodes.size()); }
  double sample_step() const { return stride * time_step; }
  const std::complex<float>* spectrum(int c, long dof) const {
    return spectra.data() + (static_cast<long>(c) * strip_dofs() + dof) * bins;
  }
};

}  // namespace soil
