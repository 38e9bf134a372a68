#include "stepping/static_solve.h"

#include <fmt/format.h>

#include <stdexcept>

#include "io/interruption.h"
#include "operator/static_preconditioner.h"

namespace soil {

CaseMatrix solve_static(const GroundModel& model, const CaseMatrix& f, double tolerance,
                        int* iterations) {
  // The relaxed ground: memory variables at rest equal the displacement (zeta = eps).
  const double relaxed = model.damping().weight_sum();
  auto apply = [&](const CaseMatrix& x, CaseMatrix& y) {
    if (relaxed > 0) {
      const CaseMatrix z = relaxed * x;
      model.internal_forces(x, &z, y);
    } else {
      model.internal_forces(x, nullptr, y);
    }
    model.add_far_field(x, y);
    model.constrain(y);
  };
  Eigen::VectorXd diagonal = model.stiffness().diagonal() * (1 - relaxed);
  for (const BorderNode& b : model.border())
    diagonal.segment<3>(3 * b.node) += b.stiffness().diagonal();
  for (const BorderNode& b : model.border())
    for (int c = 0; c < 3; ++c)
      diagonal[3 * b.node + c] += model.far_field_diagonal(3L * b.node + c);
  // The operator is C' K C: a master's diagonal takes its hanging nodes' with the weights
  // squared (their cross terms left out). Without it, a master on a soft cell's face under a
  // stiff cell's hanging nodes (a concrete slab's edge) had a tenth of its stiffness, and CG
  // took 3598 iterations where 554 do.
  for (const HangingNode& h : model.mesh().hanging)
    for (std::size_t i = 0; i < h.masters.size(); ++i)
      diagonal.segment<3>(3 * h.masters[i]) +=
          h.weights[i] * h.weights[i] * diagonal.segment<3>(3 * h.node);
  const StaticPreconditioner preconditioner(model.mesh(), model.site(), diagonal,
                                            model.constrained_dofs());
  CaseMatrix b = f;
  model.constrain(b);
  const long k = b.cols();
  CaseMatrix u = CaseMatrix::Zero(b.rows(), k), r = b, z, p, q;
  // CG on the free DOFs: the preconditioned residual constrained, the search direction's
  // hanging nodes their interpolation (so u's are too).
  auto precondition = [&] {
    preconditioner.apply(r, z);
    model.constrain(z);
  };
  precondition();
  p = z;
  model.fill_hanging(p);
  // Each case its own step lengths (cases stepped together share the products only).
  Eigen::ArrayXd rz = (r.cwiseProduct(z)).colwise().sum().transpose();
  const Eigen::ArrayXd target = tolerance * b.colwise().norm().transpose().array();
  int it = 0;
  for (; it < 50000; ++it) {
    bumpwave::stop_if_interrupted("the static solve");
    if ((r.colwise().norm().transpose().array() <= target).all()) break;
    apply(p, q);
    const Eigen::ArrayXd pq = p.cwiseProduct(q).colwise().sum().transpose();
    for (long j = 0; j < k; ++j) {
      const double step = pq[j] > 0 ? rz[j] / pq[j] : 0.0;
      u.col(j) += step * p.col(j), r.col(j) -= step * q.col(j);
    }
    precondition();
    const Eigen::ArrayXd next = r.cwiseProduct(z).colwise().sum().transpose();
    for (long j = 0; j < k; ++j)
      p.col(j) = z.col(j) + (rz[j] > 0 ? next[j] / rz[j] : 0.0) * p.col(j);
    model.fill_hanging(p);
    rz = next;
  }
  if (iterations) *iterations = it;
  if (!(r.colwise().norm().transpose().array() <= target).all() || !u.allFinite())
    throw std::runtime_error(
        fmt::format("static solve: conjugate gradients did not converge in {} iterations", it));
  return u;
}

CaseMatrix held_border_forces(const GroundModel& model, const CaseMatrix& u0) {
  CaseMatrix held = CaseMatrix::Zero(u0.rows(), u0.cols());
  model.add_far_field(-u0, held);
  model.constrain(held);
  return held;
}

}  // namespace soil
