#pragma once
// Static equilibrium: the free coordinates q at which the residual of Eq. (1) vanishes with
// qd = qdd = 0 (prescribed coordinates keep their motion at time t), by Newton's method
// with a finite-difference Jacobian and a backtracking line search.
#include <string>

#include "vehicle_model.h"

namespace bumpwave {

struct StaticsResult {
  Eigen::VectorXd q;     // equilibrium
  double residual_norm;  // |f| at q [N or N m]
  int iterations;
};

// Throws std::runtime_error when Newton does not converge, naming the worst equation.
StaticsResult solve_statics(const VehicleModel& model, Workspace& ws, double t,
                            Eigen::VectorXd q_start, double tolerance = 1e-8);

// df/dq or df/dqd by central differences at (t, q, qd, qdd).
enum class Wrt { coordinates, rates };
Eigen::MatrixXd residual_jacobian(const VehicleModel& model, Workspace& ws, double t,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd, Wrt wrt);

}  // namespace bumpwave
