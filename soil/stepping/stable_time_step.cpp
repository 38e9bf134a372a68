#include "stepping/stable_time_step.h"

#include <cmath>

#include "io/interruption.h"

namespace soil {

double stable_time_step(const GroundModel& model, const StiffnessProduct& product) {
  // M^-1/2 (K + springs) M^-1/2 is symmetric: its largest eigenvalue by power iteration, from a
  // fixed pseudo-random start (so that runs repeat bit for bit).
  const Eigen::VectorXd& mass = model.stiffness().lumped_mass();
  // (A hanging node has no mass: its value comes from its masters.)
  const Eigen::VectorXd s = (mass.array() > 0).select(mass.cwiseSqrt().cwiseInverse(), 0.0);
  CaseMatrix x(model.dofs(), 1), y;
  unsigned state = 12345;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    state = state * 1664525u + 1013904223u;
    x(i, 0) = (state >> 8) / double(1 << 24) - 0.5;
  }
  model.constrain(x);
  double lambda = 0;
  for (int it = 0; it < 80; ++it) {
    bumpwave::stop_if_interrupted("the stable step's power iteration");
    if (x.norm() == 0) return INFINITY;
    x /= x.norm();
    CaseMatrix scaled = s.asDiagonal() * x;
    model.fill_hanging(scaled);
    product(scaled, y);
    y = s.asDiagonal() * y;
    model.constrain(y);
    lambda = x.col(0).dot(y.col(0));
    x = y;
  }
  // (A product that vanishes, no element in it, bounds no step.)
  return lambda > 0 ? 0.85 * 2 / std::sqrt(lambda) : INFINITY;
}

double stable_time_step(const GroundModel& model) {
  return stable_time_step(
      model, [&](const CaseMatrix& x, CaseMatrix& y) { model.internal_forces(x, nullptr, y); });
}

}  // namespace soil
