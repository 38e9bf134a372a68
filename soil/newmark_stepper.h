#pragma once
// Implicit Newmark integration, average acceleration (gamma = 1/2, beta = 1/4: no numerical
// damping, unconditionally stable), the default scheme of soilfe. The effective stiffness
// K + C gamma/(beta dt) + M / (beta dt^2), with C = alpha M + beta_R K plus the border's
// dashpots, is factorised once by CHOLMOD; each step is one pair of triangular solves.
#include <functional>

#include "explicit_stepper.h"  // ExplicitState: t, u, v
#include "finite_element_model.h"
#include "rayleigh_damping.h"

namespace soil {

void run_newmark(const FiniteElementModel& model, const RayleighDamping& damping, double dt,
                 double duration, const std::function<void(double t, Eigen::VectorXd& f)>& forces,
                 const std::function<void(const ExplicitState&)>& sample,
                 const Eigen::VectorXd& initial = Eigen::VectorXd());

}  // namespace soil
