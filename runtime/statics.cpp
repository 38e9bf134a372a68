#include "statics.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "equations_of_motion.h"

namespace bumpwave {

Eigen::MatrixXd residual_jacobian(const VehicleModel& model, Workspace& ws, double t,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd, Wrt wrt) {
  const int n = model.free_count();
  Eigen::MatrixXd J(n, n);
  Eigen::VectorXd up(n), down(n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd a = wrt == Wrt::coordinates ? q : qd, b = a;
    const double h = 1e-6 * std::max(1.0, std::abs(a[j]));
    a[j] += h, b[j] -= h;
    if (wrt == Wrt::coordinates) {
      residual(model, ws, t, a, qd, qdd, up);
      residual(model, ws, t, b, qd, qdd, down);
    } else {
      residual(model, ws, t, q, a, qdd, up);
      residual(model, ws, t, q, b, qdd, down);
    }
    J.col(j) = (up - down) / (2 * h);
  }
  return J;
}

StaticsResult solve_statics(const VehicleModel& model, Workspace& ws, double t, Eigen::VectorXd q,
                            double tolerance) {
  const int n = model.free_count();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd f(n);
  // Scale of the equations: the total weight, so that the tolerance is relative.
  double weight = 0;
  for (const auto& m : model.mass) weight += m.mass * model.gravity.norm();
  const double scale = std::max(1.0, weight);
  residual(model, ws, t, q, zero, zero, f);
  for (int iteration = 0; iteration < 50; ++iteration) {
    if (!f.allFinite()) throw std::runtime_error("statics: the residual is not finite");
    if (f.norm() <= tolerance * scale) return {q, f.norm(), iteration};
    const Eigen::MatrixXd J = residual_jacobian(model, ws, t, q, zero, zero, Wrt::coordinates);
    const Eigen::VectorXd step = J.fullPivLu().solve(-f);
    double lambda = 1;
    Eigen::VectorXd trial(n), f_trial(n);
    for (; lambda > 1e-6; lambda *= 0.5) {
      trial = q + lambda * step;
      residual(model, ws, t, trial, zero, zero, f_trial);
      if (f_trial.allFinite() && f_trial.norm() < f.norm()) break;
    }
    if (lambda <= 1e-6) break;
    q = trial, f = f_trial;
  }
  Eigen::Index worst;
  f.cwiseAbs().maxCoeff(&worst);
  int free_index = static_cast<int>(worst);
  std::string name = "?";
  for (const auto& c : model.definition->coordinates)
    if (c.free_index == free_index) name = std::string(c.name);
  throw std::runtime_error(fmt::format(
      "statics: no equilibrium found (|f| = {:.3g}; worst equation: coordinate '{}', {:.3g})",
      f.norm(), name, f[worst]));
}

}  // namespace bumpwave
