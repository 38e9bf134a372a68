// The loads' series of the transfer functions' convolution (transfer/strip_load_series.h),
// triangle-filtered and kept every m-th sample: its spectrum, times m over the triangle's
// response, is the point-sampled fine series' own (direct Fourier sums here) in the band the
// receivers keep, for a tyre rolling over the faces (the patch's edges crossing the nodes give
// content up to the fine rate) with a dynamic part in the band.
#include "transfer/strip_load_series.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

using namespace soil;

namespace {

// n x n square faces of size h from (-2, -1) m.
std::vector<SurfaceFace> squares(int n, double h) {
  std::vector<SurfaceFace> faces;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      SurfaceFace f{{a, a + 1, a + n + 2, a + n + 1}, {}};
      for (int k = 0; k < 4; ++k) {
        const int node = f.nodes[k];
        f.corner[k] = Eigen::Vector2d(-2 + h * (node % (n + 1)), -1 + h * (node / (n + 1)));
      }
      faces.push_back(f);
    }
  return faces;
}

// One tyre from x = -1 m at 4 m/s, 20 kN with a 30 Hz part of 5 kN, over 0.5 s at 1 kHz.
LoadHistory rolling_tyre() {
  LoadHistory h;
  h.tyres.push_back({"tyre", {}});
  for (int i = 0; i <= 500; ++i) {
    const double t = i * 1e-3;
    h.times.push_back(t);
    const double fz = 20000 + 5000 * std::sin(2 * std::numbers::pi * 30 * t);
    h.tyres[0].samples.push_back({-1 + 4 * t, 0.1, fz, 0.1 * fz, 0, 0.12, 0.1});
  }
  return h;
}

}  // namespace

TEST_CASE("the loads' series decimated by a triangle keep the fine series' spectrum in the band") {
  const int n = 16, m = 6;
  const SurfaceLoadIntegrator surface(squares(n, 0.25));
  const MovingLoads loads(surface, std::nullopt, rolling_tyre());
  const long dofs = 3L * (n + 1) * (n + 1), window = 1500, taper = 300, length = 3600;
  const double step = 1.0 / 3000, max_frequency = 50;
  const StripLoadSeries coarse = strip_load_series(loads, dofs, window, taper, step, m, "test");
  // The fine series, point samples: the window's change from t = 0, its last value tapered.
  Eigen::MatrixXd fine = Eigen::MatrixXd::Zero(dofs, window + taper);
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(dofs);
  loads.add(0, initial);
  for (long s = 0; s < window; ++s) {
    loads.add(s * step, fine.col(s));
    fine.col(s) -= initial;
  }
  for (long s = 0; s < taper; ++s)
    fine.col(window + s) =
        fine.col(window - 1) * (0.5 * (1 + std::cos(std::numbers::pi * (s + 1) / (taper + 1))));
  CHECK((coarse.initial - initial).norm() == 0);
  double misfit = 0, norm = 0, droop = 0;
  for (int k = 1; k / (length * step) <= 1.25 * max_frequency; ++k) {
    const double f = k / (length * step);
    const double scale = m / triangle_response(f, step, m);
    Eigen::VectorXcd phase(fine.cols());
    for (long s = 0; s < fine.cols(); ++s)
      phase[s] = std::polar(1.0, -2 * std::numbers::pi * k * s / length);
    for (long i = 0; i < dofs; ++i) {
      if (fine.row(i).isZero()) continue;
      std::complex<double> a = 0, b = 0;
      for (long s = 0; s < fine.cols(); ++s) a += fine(i, s) * phase[s];
      for (long s = 0; s < coarse.change.cols() && s * m < length; ++s)
        b += coarse.change(i, s) * std::polar(1.0, -2.0 * std::numbers::pi * k * s * m / length);
      misfit += std::norm(scale * b - a), norm += std::norm(a);
      droop += std::norm(double(m) * b - a);
    }
  }
  INFO("relative misfit " << std::sqrt(misfit / norm) << ", without the droop's division "
                          << std::sqrt(droop / norm));
  CHECK(std::sqrt(misfit / norm) < 1e-4);
  CHECK(std::sqrt(droop / norm) > 1e-3);  // the division matters: the check can tell
}
