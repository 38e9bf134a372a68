#pragma once
// Explicit central differences with the lumped mass, the fast scheme of soilfe:
//   M a_n = F(t_n) - K u_n - C v_(n-1/2),  v_(n+1/2) = v_(n-1/2) + dt a_n,  u_(n+1) = u_n + dt
//   v_(n+1/2)
// with C the border's dashpots plus Rayleigh damping alpha M + beta K. Stable for dt below
// the estimate of stable_time_step(); the stepper refuses a larger one.
#include <Eigen/Sparse>
#include <functional>

#include "finite_element_model.h"
#include "rayleigh_damping.h"

namespace soil {

struct ExplicitState {
  double t = 0;
  Eigen::VectorXd u, v;  // displacement at t, velocity at t (mean of the half steps)
};

// dt = 0.95 * 2 / w_max (sqrt(1 + xi^2) - xi), with a guaranteed bound on w_max and xi the
// damping ratio of the stiffness-proportional damping and the strongest dashpot there.
double stable_time_step(const FiniteElementModel& model, const RayleighDamping& damping);

// Steps from rest to `duration`, calling `sample` after every step. `forces(t, f)` sets f.
void run_explicit(const FiniteElementModel& model, const RayleighDamping& damping, double dt,
                  double duration, const std::function<void(double t, Eigen::VectorXd& f)>& forces,
                  const std::function<void(const ExplicitState&)>& sample);

}  // namespace soil
