#pragma once
// Time integration of Eq. (1) in residual form with SUNDIALS IDA (variable order BDF):
// y = [q; v], F(t, y, y') = [q' - v; f(q, v, v')] = 0. Output comes at a fixed rate from
// IDA's interpolation, without forcing the steps onto the output times.
#include <functional>

#include "vehicle_model.h"

namespace bumpwave {

struct IntegrationOptions {
  double start_time = 0;
  double duration = 5;
  double output_rate = 1000;  // [Hz]
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  long max_steps = 500000;  // over the whole run
  bool progress = false;    // a progress line on stderr for runs that take a while
};

struct IntegrationStatistics {
  long steps = 0, residual_evaluations = 0, jacobian_evaluations = 0;
  long nonlinear_iterations = 0, error_test_failures = 0;
  double wall_seconds = 0;
};

// One output sample; the workspace holds the kinematics and element outputs at (t, q, v, v').
using SampleSink = std::function<void(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                      const Eigen::VectorXd& vdot, const Workspace& ws)>;

// Integrates from (q0, v0) at start_time with consistent initial accelerations. Throws
// std::runtime_error on a non-finite state or an integrator failure, with time and cause.
IntegrationStatistics integrate(const VehicleModel& model, Workspace& ws, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& v0, const IntegrationOptions& options,
                                const SampleSink& sink);

// Accelerations that make the residual vanish at (t, q, v): v' = M^-1 f(q, v, 0).
Eigen::VectorXd consistent_accelerations(const VehicleModel& model, Workspace& ws, double t,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& v);

}  // namespace bumpwave
