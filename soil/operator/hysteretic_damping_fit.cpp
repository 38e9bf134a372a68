#include "operator/hysteretic_damping_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace soil {

ViscoelasticDamping fit_hysteretic(double xi, double f1, double f2, const HysteresisFit& o) {
  if (!(xi >= 0 && xi < 0.5)) throw std::invalid_argument("damping: xi must be in [0, 0.5)");
  if (!(f1 > 0 && f2 > f1)) throw std::invalid_argument("damping: the band must be 0 < f1 < f2");
  if (o.mechanisms < 1 || o.mechanisms > 8)
    throw std::invalid_argument("damping: 1 to 8 mechanisms");
  if (!(o.spread >= 1)) throw std::invalid_argument("damping: the spread must be >= 1");
  ViscoelasticDamping d;
  d.model = DampingModel::hysteretic;
  d.damping_ratio = xi;
  d.band_low = f1, d.band_high = f2;
  d.reference_frequency = std::sqrt(f1 * f2);
  if (xi == 0) return d;
  const int L = o.mechanisms, K = std::max(32, 8 * L);
  const double two_pi = 2 * std::numbers::pi, low = f1 / o.spread, high = f2 * o.spread;
  for (int l = 0; l < L; ++l)
    d.relaxation_frequencies.push_back(two_pi * low *
                                       std::pow(high / low, L == 1 ? 0.5 : double(l) / (L - 1)));
  std::vector<double> frequencies, weights;
  for (int k = 0; k < K; ++k) {
    const double f = f1 * std::pow(f2 / f1, double(k) / (K - 1));
    frequencies.push_back(f), weights.push_back(o.weight ? o.weight(f) : 1.0);
  }
  // Rows: sqrt(q) (Re, Im) of [1, -phi_l(w)] x = (1, 2 xi), phi_l = w_l / (w_l + i w).
  Eigen::MatrixXd A(2 * K, L + 1);
  Eigen::VectorXd rhs(2 * K);
  for (int k = 0; k < K; ++k) {
    const double w = two_pi * frequencies[k], s = std::sqrt(weights[k]);
    A(2 * k, 0) = s, A(2 * k + 1, 0) = 0;
    for (int l = 0; l < L; ++l) {
      const double wl = d.relaxation_frequencies[l];
      const std::complex<double> phi = wl / std::complex<double>(wl, w);
      A(2 * k, l + 1) = -s * phi.real(), A(2 * k + 1, l + 1) = -s * phi.imag();
    }
    rhs[2 * k] = s, rhs[2 * k + 1] = s * 2 * xi;
  }
  // b >= 0 by trial of every set of mechanisms (at most 2^8): the non-negative optimum is the
  // unconstrained optimum over its own support, which is feasible there.
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x_best;
  for (unsigned set = 1; set < (1u << L); ++set) {
    std::vector<int> columns{0};
    for (int l = 0; l < L; ++l)
      if (set & (1u << l)) columns.push_back(l + 1);
    Eigen::MatrixXd As(2 * K, static_cast<long>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) As.col(c) = A.col(columns[c]);
    const Eigen::VectorXd xs = As.colPivHouseholderQr().solve(rhs);
    if ((xs.tail(xs.size() - 1).array() < 0).any()) continue;
    const double residual = (As * xs - rhs).squaredNorm();
    if (residual < best) {
      best = residual, x_best = Eigen::VectorXd::Zero(L + 1);
      for (std::size_t c = 0; c < columns.size(); ++c) x_best[columns[c]] = xs[c];
    }
  }
  if (x_best.size() == 0) throw std::runtime_error("damping: no passive fit");
  // Unused mechanisms are dropped: each costs a memory field per DOF.
  std::vector<double> used;
  for (int l = 0; l < L; ++l)
    if (x_best[l + 1] > 0)
      used.push_back(d.relaxation_frequencies[l]), d.weights.push_back(x_best[l + 1] / x_best[0]);
  d.relaxation_frequencies = used;
  d.fitted_unrelaxed = x_best[0];
  return d;
}

}  // namespace soil
