#include "transfer/strip_load_series.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {
namespace {

// The loads at fine sample n into `column` (zeroed first).
void loads_at(const MovingLoads& loads, long n, double fine_step, const std::string& what,
              Eigen::VectorXd& column) {
  const double t = static_cast<double>(n) * fine_step;
  column.setZero();
  try {
    loads.add(t, column);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(fmt::format(
        "{}: at t = {:.3f} s a tyre's patch leaves the transfer functions' road strip (build "
        "them from these loads, or run directly)",
        what, t));
  }
}

}  // namespace

double triangle_response(double f, double fine_step, int decimation) {
  const double m = decimation, x = std::numbers::pi * f * fine_step;
  if (decimation == 1 || std::abs(std::sin(x)) < 1e-300) return 1;
  const double r = std::sin(m * x) / (m * std::sin(x));
  return r * r;
}

StripLoadSeries strip_load_series(const MovingLoads& loads, long strip_dofs, long window,
                                  long taper, double fine_step, int decimation,
                                  const std::string& what) {
  StripLoadSeries s;
  const long m = decimation;
  s.change = Eigen::MatrixXd::Zero(strip_dofs, (window + taper) / m + 2);
  Eigen::VectorXd column(strip_dofs);
  loads_at(loads, 0, fine_step, what, column);
  s.initial = column;
  // Fine sample n = q m + r goes to coarse q with weight (m - r) / m^2, to q + 1 with r / m^2.
  auto spread = [&](long n, const Eigen::VectorXd& value) {
    const long q = n / m, r = n % m;
    s.change.col(q) += (static_cast<double>(m - r) / double(m * m)) * value;
    if (r > 0) s.change.col(q + 1) += (static_cast<double>(r) / double(m * m)) * value;
  };
  Eigen::VectorXd last = Eigen::VectorXd::Zero(strip_dofs);
  for (long n = 0; n < window; ++n) {
    loads_at(loads, n, fine_step, what, column);
    last = column - s.initial;
    spread(n, last);
  }
  for (long n = 0; n < taper; ++n)
    spread(window + n, last * (0.5 * (1 + std::cos(std::numbers::pi * (n + 1) / (taper + 1)))));
  return s;
}

}  // namespace soil
