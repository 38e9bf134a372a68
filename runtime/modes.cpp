#include "modes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "equations_of_motion.h"
#include "statics.h"

namespace bumpwave {

Linearisation linearise(const VehicleModel& model, Workspace& ws, double t,
                        const Eigen::VectorXd& q) {
  const int n = model.free_count();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Linearisation lin;
  Eigen::VectorXd f(n);
  residual(model, ws, t, q, zero, zero, f);
  lin.M = mass_matrix(model, ws);
  lin.K = -residual_jacobian(model, ws, t, q, zero, zero, Wrt::coordinates);
  lin.C = -residual_jacobian(model, ws, t, q, zero, zero, Wrt::rates);
  return lin;
}

std::vector<Mode> modes(const Linearisation& s) {
  const Eigen::Index n = s.M.rows();
  const Eigen::MatrixXd K = 0.5 * (s.K + s.K.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> undamped(K, s.M);
  if (undamped.info() != Eigen::Success)
    throw std::runtime_error("modes: the mass matrix is not positive definite");
  // First-order form x' = A x with x = (q, qd).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  const auto Minv = s.M.ldlt();
  A.bottomLeftCorner(n, n) = -Minv.solve(s.K);
  A.bottomRightCorner(n, n) = -Minv.solve(s.C);
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();

  std::vector<Mode> result;
  std::vector<bool> used(static_cast<std::size_t>(lambda.size()), false);
  for (Eigen::Index i = 0; i < n; ++i) {
    Mode m;
    const double w2 = std::max(0.0, undamped.eigenvalues()[i]);
    m.frequency_hz = std::sqrt(w2) / (2 * std::numbers::pi);
    // The damped eigenvalue nearest this undamped frequency, each used once.
    std::complex<double> best = 0;
    double distance = 1e300;
    Eigen::Index chosen = -1;
    for (Eigen::Index j = 0; j < lambda.size(); ++j) {
      if (lambda[j].imag() < 0 || used[static_cast<std::size_t>(j)]) continue;
      const double d = std::abs(std::abs(lambda[j]) - std::sqrt(w2));
      if (d < distance) distance = d, best = lambda[j], chosen = j;
    }
    if (chosen >= 0) used[static_cast<std::size_t>(chosen)] = true;
    m.damped_frequency_hz = best.imag() / (2 * std::numbers::pi);
    m.damping_ratio = std::abs(best) > 0 ? -best.real() / std::abs(best) : 0;
    m.shape = undamped.eigenvectors().col(i);
    Eigen::Index largest;
    m.shape.cwiseAbs().maxCoeff(&largest);
    m.shape /= m.shape[largest];
    result.push_back(m);
  }
  return result;
}

std::string describe_shape(const ModelDefinition& model, const Eigen::VectorXd& shape) {
  std::vector<std::pair<double, std::string>> parts;
  for (const auto& c : model.coordinates)
    if (c.free_index >= 0) parts.emplace_back(shape[c.free_index], std::string(c.name));
  std::stable_sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) {
    return std::abs(a.first) > std::abs(b.first);
  });
  std::string text;
  for (const auto& [value, name] : parts) {
    if (std::abs(value) < 0.05) break;
    text += fmt::format("{}{} {:+.2f}", text.empty() ? "" : ", ", name, value);
  }
  return text;
}

}  // namespace bumpwave
