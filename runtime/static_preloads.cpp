#include "static_preloads.h"

#include <fmt/format.h>

#include <stdexcept>

#include "equations_of_motion.h"

namespace bumpwave {
namespace {

class PreloadEquations {
 public:
  explicit PreloadEquations(const StaticPreloadProblem& p)
      : p_(p), n_(p.base.free_count()), m_(static_cast<int>(p.elements.size())), base_(p.base) {}
  int size() const { return n_ + m_; }

  // Equilibrium residual (n) then the static elements' extensions (m), at z = (q, P); the
  // generalised forces of unit preloads at q in `unit_forces` (n x m). The residual is linear
  // in P: the zero-preload residual plus P_i times element i's unit-preload forces.
  Eigen::VectorXd operator()(const Eigen::VectorXd& z, Eigen::MatrixXd* unit_forces = nullptr) {
    const Eigen::VectorXd q = z.head(n_), zero = Eigen::VectorXd::Zero(n_);
    Eigen::VectorXd F(n_ + m_), f(n_);
    residual(p_.base, base_, 0.0, q, zero, zero, f);
    F.head(n_) = f;
    const Kinematics& k = base_.kinematics;
    for (int i = 0; i < m_; ++i) {
      F[n_ + i] = p_.elements[i]->extension(k);
      BodyEfforts efforts(k.bodies.size());
      p_.unit[i]->apply(k, 0.0, efforts);
      const Eigen::VectorXd unit = generalised_forces(k, efforts);
      F.head(n_) += z[n_ + i] * unit;
      if (unit_forces) unit_forces->col(i) = unit;
    }
    return F;
  }

  Eigen::MatrixXd jacobian(const Eigen::VectorXd& z) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n_ + m_, n_ + m_), unit(n_, m_);
    for (int j = 0; j < n_; ++j) {
      Eigen::VectorXd a = z, b = z;
      const double h = 1e-6;
      a[j] += h, b[j] -= h;
      J.col(j) = ((*this)(a) - (*this)(b)) / (2 * h);
    }
    (*this)(z, &unit);
    J.topRightCorner(n_, m_) = unit;
    return J;
  }

 private:
  const StaticPreloadProblem& p_;
  int n_, m_;
  Workspace base_;
};

// The coordinate or element whose unknown the singular system leaves free.
std::string undetermined(const StaticPreloadProblem& p, const Eigen::MatrixXd& J) {
  const Eigen::VectorXd null = J.fullPivLu().kernel().col(0);
  Eigen::Index worst;
  null.cwiseAbs().maxCoeff(&worst);
  const int n = p.base.free_count();
  if (worst >= n)
    return fmt::format(
        "the preload of '{}' (another element acts in parallel with it, or "
        "nothing else carries the body it supports)",
        p.elements[worst - n]->name());
  for (const auto& c : p.base.definition->coordinates)
    if (c.free_index == worst) return fmt::format("coordinate '{}' (no element holds it)", c.name);
  return "?";
}

}  // namespace

Eigen::VectorXd solve_static_preloads(const StaticPreloadProblem& problem) {
  PreloadEquations equations(problem);
  const int n = problem.base.free_count();
  double weight = 0;
  for (const auto& m : problem.base.mass) weight += m.mass * problem.base.gravity.norm();
  const double force_scale = std::max(1.0, weight);
  auto norm = [&](const Eigen::VectorXd& F) {
    return std::max(F.head(n).cwiseAbs().maxCoeff() / force_scale,
                    F.size() > n ? F.tail(F.size() - n).cwiseAbs().maxCoeff() : 0.0);
  };
  Eigen::VectorXd z = Eigen::VectorXd::Zero(equations.size());
  Eigen::VectorXd F = equations(z);
  // Newton in scaled unknowns (preloads in units of the weight). Where the equations leave
  // some unknowns free, the minimum-norm step takes none of them: a cyclic coordinate (a
  // wheel's spin) stays put, and a wobbly table (a cab on four mounts) shares its load
  // evenly, as a stress-free assembly of a symmetric vehicle would.
  const int size = equations.size();
  Eigen::VectorXd row_scale = Eigen::VectorXd::Ones(size), column_scale = row_scale;
  row_scale.head(n).setConstant(1 / force_scale);
  column_scale.tail(size - n).setConstant(force_scale);
  Eigen::MatrixXd J;
  for (int iteration = 0; iteration < 30; ++iteration) {
    if (!F.allFinite()) throw std::runtime_error("static preloads: the residual is not finite");
    if (norm(F) <= 1e-11) return z.tail(z.size() - n);
    J = equations.jacobian(z);
    const Eigen::MatrixXd scaled = row_scale.asDiagonal() * J * column_scale.asDiagonal();
    const Eigen::VectorXd step =
        column_scale.asDiagonal() *
        scaled.completeOrthogonalDecomposition().solve(-(row_scale.asDiagonal() * F).eval());
    double lambda = 1;
    for (; lambda > 1e-4; lambda /= 2) {
      const Eigen::VectorXd trial = z + lambda * step, F_trial = equations(trial);
      if (F_trial.allFinite() && norm(F_trial) < norm(F)) {
        z = trial, F = F_trial;
        break;
      }
    }
    if (lambda <= 1e-4) break;
  }
  if (J.size() > 0 && J.fullPivLu().rank() < J.rows())
    throw std::runtime_error("static preloads: not determined: " + undetermined(problem, J));
  throw std::runtime_error(fmt::format(
      "static preloads: no equilibrium with the static elements at their lengths (residual "
      "{:.3g}); check the geometry and the tyres",
      norm(F)));
}

}  // namespace bumpwave
