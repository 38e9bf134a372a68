#include "mesh/gll_basis.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {
namespace {

// P_n(x) and P_(n-1)(x) by the three-term recurrence.
std::pair<double, double> legendre(int n, double x) {
  double previous = 1, current = x;
  for (int k = 2; k <= n; ++k) {
    const double next = ((2 * k - 1) * x * current - (k - 1) * previous) / k;
    previous = current, current = next;
  }
  return {current, previous};
}

}  // namespace

GllBasis make_gll_basis(int p) {
  if (p < 1 || p > 10) throw std::invalid_argument("GLL basis: the order must be 1 to 10");
  GllBasis b;
  b.order = p;
  b.points.assign(p + 1, 0.0);
  b.weights.assign(p + 1, 0.0);
  // The interior points are the roots of P_p': Newton on (1 - x^2) P_p' from the
  // Chebyshev-Gauss-Lobatto points (x P_p - P_(p-1) vanishes with it), the lower half only,
  // mirrored so that the set is exactly symmetric.
  for (int i = 0; i <= p / 2; ++i) {
    double x = -std::cos(std::numbers::pi * i / p);
    if (i > 0)
      for (int it = 0; it < 100; ++it) {
        const auto [pn, pn1] = legendre(p, x);
        const double step = (x * pn - pn1) / ((p + 1) * pn);
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
    b.points[i] = x, b.points[p - i] = -x;
  }
  if (p % 2 == 0) b.points[p / 2] = 0;
  for (int i = 0; i <= p; ++i) {
    const double pn = legendre(p, b.points[i]).first;
    b.weights[i] = 2.0 / (p * (p + 1) * pn * pn);
  }
  b.derivative = Eigen::MatrixXd::Zero(p + 1, p + 1);
  for (int i = 0; i <= p; ++i)
    for (int j = 0; j <= p; ++j)
      if (i != j)
        b.derivative(i, j) = legendre(p, b.points[i]).first /
                             (legendre(p, b.points[j]).first * (b.points[i] - b.points[j]));
  b.derivative(0, 0) = -p * (p + 1) / 4.0;
  b.derivative(p, p) = p * (p + 1) / 4.0;
  return b;
}

Eigen::VectorXd GllBasis::values_at(double x) const {
  Eigen::VectorXd l = Eigen::VectorXd::Ones(order + 1);
  for (int j = 0; j <= order; ++j)
    for (int m = 0; m <= order; ++m)
      if (m != j) l[j] *= (x - points[m]) / (points[j] - points[m]);
  return l;
}

}  // namespace soil
