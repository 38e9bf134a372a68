#include "integrator.h"

#include <fmt/format.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "equations_of_motion.h"

namespace bumpwave {
namespace {

using Map = Eigen::Map<Eigen::VectorXd>;

struct Problem {
  const VehicleModel& model;
  Workspace& ws;
  int n;
  std::string failure;  // why the residual refused, for the error message
};

int ida_residual(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  auto& p = *static_cast<Problem*>(user);
  const int n = p.n;
  Map Y(N_VGetArrayPointer(y), 2 * n), YP(N_VGetArrayPointer(yp), 2 * n),
      R(N_VGetArrayPointer(r), 2 * n);
  R.head(n) = YP.head(n) - Y.tail(n);
  residual(p.model, p.ws, t, Y.head(n), Y.tail(n), YP.tail(n), R.tail(n));
  if (!R.allFinite() || !Y.allFinite()) {
    p.failure = fmt::format("the state became non-finite at t = {:.6g} s", t);
    return -1;  // unrecoverable: IDA stops
  }
  return 0;
}

// SUNDIALS objects, released in reverse order whatever happens.
struct Ida {
  SUNContext context = nullptr;
  N_Vector y = nullptr, yp = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  ~Ida() {
    if (memory) IDAFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (A) SUNMatDestroy(A);
    if (yp) N_VDestroy(yp);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

void check(int flag, const char* call) {
  if (flag < 0)
    throw std::runtime_error(fmt::format("IDA: {} failed: {}", call, IDAGetReturnFlagName(flag)));
}

class ProgressLine {
 public:
  ProgressLine(bool enabled, double t0, double t1) : enabled_(enabled), t0_(t0), t1_(t1) {}
  void update(double t) {
    if (!enabled_) return;
    const double wall = seconds();
    if (wall < 1.0 || wall < last_ + 0.5) return;
    last_ = wall;
    std::fprintf(stderr, "\r  integrating: t = %.3f s of %.3f s (%3.0f%%)", t, t1_,
                 100 * (t - t0_) / (t1_ - t0_));
    shown_ = true;
  }
  ~ProgressLine() {
    if (shown_) std::fprintf(stderr, "\n");
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool enabled_, shown_ = false;
  double t0_, t1_, last_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

Eigen::VectorXd consistent_accelerations(const VehicleModel& model, Workspace& ws, double t,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const int n = model.free_count();
  Eigen::VectorXd f(n);
  residual(model, ws, t, q, v, Eigen::VectorXd::Zero(n), f);
  const Eigen::MatrixXd M = mass_matrix(model, ws);
  for (const auto& c : model.definition->coordinates)
    if (c.free_index >= 0 && !(M(c.free_index, c.free_index) > 0))
      throw std::runtime_error(
          fmt::format("coordinate '{}' moves no mass: the mass matrix is singular", c.name));
  const auto ldlt = M.ldlt();
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0))
    throw std::runtime_error("the mass matrix is singular: some coordinates move no mass");
  return ldlt.solve(f);
}

IntegrationStatistics integrate(const VehicleModel& model, Workspace& ws, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& v0, const IntegrationOptions& options,
                                const SampleSink& sink) {
  if (!(options.duration > 0) || !(options.output_rate > 0))
    throw std::invalid_argument("integration: duration and output rate must be positive");
  const int n = model.free_count();
  Problem problem{model, ws, n, {}};
  Ida ida;
  check(SUNContext_Create(nullptr, &ida.context), "SUNContext_Create");
  ida.y = N_VNew_Serial(2 * n, ida.context);
  ida.yp = N_VNew_Serial(2 * n, ida.context);
  Map Y(N_VGetArrayPointer(ida.y), 2 * n), YP(N_VGetArrayPointer(ida.yp), 2 * n);
  const double t0 = options.start_time;
  Y << q0, v0;
  YP << v0, consistent_accelerations(model, ws, t0, q0, v0);

  ida.memory = IDACreate(ida.context);
  check(IDAInit(ida.memory, ida_residual, t0, ida.y, ida.yp), "IDAInit");
  check(IDASStolerances(ida.memory, options.relative_tolerance, options.absolute_tolerance),
        "IDASStolerances");
  check(IDASetUserData(ida.memory, &problem), "IDASetUserData");
  check(IDASetErrFile(ida.memory, nullptr), "IDASetErrFile");  // failures are reported by us
  // A stall: more steps within one output interval than any vehicle motion needs (steps of
  // under 0.2 us on average), e.g. a tyre against a road higher than it can roll over. Such a
  // run would crawl for hours; it is ended with the reason instead.
  const double interval = 1 / options.output_rate;
  const long stall_steps = std::max(5000L, std::lround(std::ceil(interval / 2e-7)));
  check(IDASetMaxNumSteps(ida.memory, std::min(stall_steps, options.max_steps)),
        "IDASetMaxNumSteps");
  ida.A = SUNDenseMatrix(2 * n, 2 * n, ida.context);
  ida.solver = SUNLinSol_Dense(ida.y, ida.A, ida.context);
  check(IDASetLinearSolver(ida.memory, ida.solver, ida.A), "IDASetLinearSolver");

  const double t_end = t0 + options.duration;
  const long samples = std::lround(options.duration * options.output_rate);
  check(IDASetStopTime(ida.memory, t_end), "IDASetStopTime");
  ProgressLine progress(options.progress, t0, t_end);
  Eigen::VectorXd f(n);
  auto emit = [&](double t) {
    residual(model, ws, t, Y.head(n), Y.tail(n), YP.tail(n), f);  // fills ws at this sample
    sink(t, Y.head(n), Y.tail(n), YP.tail(n), ws);
  };
  emit(t0);
  for (long i = 1; i <= samples; ++i) {
    const double tout = t0 + static_cast<double>(i) / options.output_rate;
    realtype tret = 0;
    const int flag = IDASolve(ida.memory, std::min(tout, t_end), &tret, ida.y, ida.yp, IDA_NORMAL);
    long steps = 0;
    IDAGetNumSteps(ida.memory, &steps);
    if (flag == IDA_TOO_MUCH_WORK && steps < options.max_steps)
      throw std::runtime_error(fmt::format(
          "integration stalled at t = {:.6g} s: more than {} steps within {:.3g} s of simulated "
          "time, more than any vehicle motion needs; the road there is likely beyond what the "
          "tyres can roll over (a step or bump of a large part of the tyre's radius)",
          tret, stall_steps, interval));
    if (flag == IDA_TOO_MUCH_WORK || steps > options.max_steps)
      throw std::runtime_error(
          fmt::format("integration gave up at t = {:.6g} s after {} steps (--max-steps {})", tret,
                      steps, options.max_steps));
    if (flag < 0)
      throw std::runtime_error(
          fmt::format("integration failed at t = {:.6g} s: {}", tret,
                      problem.failure.empty() ? IDAGetReturnFlagName(flag) : problem.failure));
    emit(tret);
    progress.update(tret);
  }
  IntegrationStatistics stats;
  IDAGetNumSteps(ida.memory, &stats.steps);
  IDAGetNumResEvals(ida.memory, &stats.residual_evaluations);
  long jacobian_residuals = 0;
  IDAGetNumLinResEvals(ida.memory, &jacobian_residuals);
  stats.residual_evaluations += jacobian_residuals;
  IDAGetNumJacEvals(ida.memory, &stats.jacobian_evaluations);
  IDAGetNumNonlinSolvIters(ida.memory, &stats.nonlinear_iterations);
  IDAGetNumErrTestFails(ida.memory, &stats.error_test_failures);
  stats.wall_seconds = progress.seconds();
  return stats;
}

}  // namespace bumpwave
