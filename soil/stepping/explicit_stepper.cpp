#include "stepping/explicit_stepper.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "parallel/parallel.h"
#include "stepping/layer_growth_watch.h"

namespace soil {

void step_central_differences(const GroundModel& model, double dt, double duration,
                              const CaseForces& forces, const StateSampler& sample,
                              const CaseMatrix& initial, const StopCondition& stop,
                              const ImplicitSystem* implicit) {
  if (!(dt > 0) || !(duration > 0))
    throw std::invalid_argument("explicit scheme: dt and duration must be positive");
  const long n = model.dofs(), k = initial.cols();
  if (initial.rows() != n || k < 1)
    throw std::invalid_argument("explicit scheme: initial state must be DOFs x cases");
  const Eigen::VectorXd& mass = model.stiffness().lumped_mass();
  // A constrained DOF (u_y on the symmetry plane) has no inverse mass: it never moves. (Nodes
  // of other processes have no mass here, and are never stepped.)
  Eigen::VectorXd inverse_mass = (mass.array() > 0).select(mass.cwiseInverse(), 0.0);
  CaseMatrix fixed = CaseMatrix::Ones(n, 1);
  model.constrain(fixed);
  inverse_mass.array() *= fixed.col(0).array();
  // The layer's nodes: their own damping (implicit like the dashpots) and the integral of
  // their displacement (trapezoidal rule).
  std::vector<int> layer_index(n / 3, -1);
  const auto& layer_nodes = model.layer_nodes();
  for (std::size_t i = 0; i < layer_nodes.size(); ++i) layer_index[layer_nodes[i].node] = int(i);
  // A box's layer keeps three leaky integrals (L u, L^2 u, L^3 u, L = 1 / (w0 + i w)) where a
  // sphere's keeps the plain one.
  const double shift = model.layer().frequency_shift, leak = std::exp(-shift * dt);
  const int integrals = shift > 0 ? 3 : 1;
  std::vector<double> displacement_integral(layer_nodes.size() * 3 * k * integrals, 0.0);
  LayerState layer_state = model.stiffness().start_layer(dt, static_cast<int>(k));
  LayerState* layer = model.layer().active() ? &layer_state : nullptr;
  // The border's dashpots, 3x3 per node, by the trapezoidal rule over the step:
  // (M + dt/2 C) v+ = (M - dt/2 C) v- + dt r, node by node after the sweep over the others.
  struct Dashpot {
    int node;
    Eigen::Matrix3d implicit_inverse, explicit_part;
  };
  std::vector<Dashpot> dashpots;
  std::vector<char> on_border(n / 3, 0);
  for (const BorderNode& b : model.border()) {
    const Eigen::Matrix3d M = mass.segment<3>(3 * b.node).asDiagonal();
    Eigen::Matrix3d C = b.damping();
    if (const int i = layer_index[b.node]; i >= 0) C += layer_nodes[i].damping * M;
    Eigen::Matrix3d implicit = M + 0.5 * dt * C, explicit_part = M - 0.5 * dt * C;
    // A constrained component (u_y on the symmetry plane) stays at rest: out of the system,
    // so that neither its reaction nor its dashpot reaches the others.
    for (int c = 0; c < 3; ++c)
      if (inverse_mass[3 * b.node + c] == 0) {
        implicit.row(c).setZero(), implicit.col(c).setZero(), implicit(c, c) = 1;
        explicit_part.row(c).setZero();
      }
    Eigen::Matrix3d implicit_inverse = implicit.inverse();
    for (int c = 0; c < 3; ++c)
      if (inverse_mass[3 * b.node + c] == 0) implicit_inverse.col(c).setZero();
    dashpots.push_back({b.node, implicit_inverse, explicit_part});
    on_border[b.node] = 1;
  }
  // The implicit elements' unknowns held here, and whether this process supplies their
  // residual to the system (the lowest that holds the node: every process solves it alike).
  if (implicit && implicit->dt() != dt)
    throw std::invalid_argument("explicit scheme: the implicit system is for another step");
  struct ImplicitNode {
    int node;
    bool supplies;
    Eigen::Matrix3d damping;  // C: the dashpots' and the layer's
  };
  std::vector<ImplicitNode> implicit_nodes;
  std::vector<char> is_implicit(n / 3, 0);
  Eigen::MatrixXd implicit_rhs;
  if (implicit) {
    std::vector<char> held(n / 3, 0);
    for (int node : model.stiffness().nodes()) held[node] = 1;
    std::vector<char> mine;
    for (int node : implicit->nodes()) mine.push_back(held[node]);
    const std::vector<int> supplier = lowest_ranks_where(mine);
    for (std::size_t i = 0; i < implicit->nodes().size(); ++i) {
      const int node = implicit->nodes()[i];
      if (!held[node]) continue;
      implicit_nodes.push_back({node, supplier[i] == world().rank, implicit->node_damping(i)});
      is_implicit[node] = 1;
    }
    implicit_rhs.setZero(implicit->size(), k);
  }
  // With every unknown on one process (simulation/run_model.h's process_part), that one alone
  // solves, its right-hand side whole without a sum over the processes.
  bool summed = false, solves = implicit != nullptr;
  if (implicit && world().size > 1) {
    double holders = implicit_nodes.empty() ? 0 : 1;
    sum_over_processes(&holders, 1);
    summed = holders > 1;
    solves = summed || !implicit_nodes.empty();
  }
  // Memory variables (displacement-like, one field per mechanism), at rest on the static
  // state: zeta_l = u; z = sum_l Y_l zeta_l enters the stress.
  const ViscoelasticDamping& damping = model.damping();
  const int mechanisms = static_cast<int>(damping.weights.size());
  std::vector<CaseMatrix> memory(mechanisms, initial);
  std::vector<double> keep(mechanisms), take(mechanisms);
  for (int l = 0; l < mechanisms; ++l) {
    const double h = 0.5 * dt * damping.relaxation_frequencies[l];
    keep[l] = (1 - h) / (1 + h), take[l] = h / (1 + h);
  }
  CaseMatrix z = damping.weight_sum() * initial;
  SteppingState s{0, initial, CaseMatrix::Zero(n, k)};
  CaseMatrix half_velocity = CaseMatrix::Zero(n, k), f = CaseMatrix::Zero(n, k), r(n, k),
             next = initial;
  const std::vector<int>& nodes = model.stiffness().nodes();
  const long node_count = static_cast<long>(nodes.size());
  if (mechanisms == 0) z.resize(0, 0);
  std::vector<double*> M;
  for (CaseMatrix& m : memory) M.push_back(m.data());
  const std::vector<double>& Y = damping.weights;
  // One pass over every DOF: velocity and displacement updated together, the force consumed
  // (left zero for the next step's loads), the memory variables after them; the layer's and
  // the border's nodes each in their own loop.
  LayerGrowthWatch watch(model, "explicit scheme");
  const long steps = std::lround(std::ceil(duration / dt));
  for (long step = 0; step < steps; ++step) {
    forces(s.t, f);
    model.internal_forces(s.u, mechanisms ? &z : nullptr, r, layer);
    double* F = f.data();
    double* R = r.data();
    double* V = half_velocity.data();
    double* U = s.u.data();
    double* N = next.data();
    double* S = s.v.data();
    double* Z = z.data();
    // The memory variables of entry e, once its new displacement N[e] is known.
    auto relax = [&](long e) {
      const double sum = U[e] + N[e];
      double zeta = 0;
      for (int l = 0; l < mechanisms; ++l) {
        double& m = M[l][e];
        m = keep[l] * m + take[l] * sum;
        zeta += Y[l] * m;
      }
      Z[e] = zeta;
    };
    // The layer's mass terms other than rho u'' into a node's residual (its damping is taken
    // at the new velocity), and its displacement's integral once the new one is known.
    double* I = displacement_integral.data();
    auto layer_residual = [&](std::size_t i) {
      const long first = 3L * layer_nodes[i].node * k;
      const GroundModel::LayerNode& l = layer_nodes[i];
      if (integrals == 1) {
        for (long e = first; e < first + 3 * k; ++e)
          R[e] += mass[e / k] * (l.stiffness * U[e] + l.integral * I[3 * i * k + e - first]);
        return;
      }
      const double* L = I + 9 * i * k;
      for (long e = first; e < first + 3 * k; ++e) {
        const long j = e - first;
        R[e] += mass[e / k] * (l.stiffness * U[e] + l.integral * L[j] + l.second * L[3 * k + j] +
                               l.third * L[6 * k + j]);
      }
    };
    // The trapezoidal rule, for leaky integrals with their exact decay over the step.
    auto integrate = [&](std::size_t i) {
      const long first = 3L * layer_nodes[i].node * k;
      if (integrals == 1) {
        for (long e = first; e < first + 3 * k; ++e)
          I[3 * i * k + e - first] += 0.5 * dt * (U[e] + N[e]);
        return;
      }
      double* L = I + 9 * i * k;
      for (long e = first; e < first + 3 * k; ++e) {
        const long j = e - first;
        double before = U[e], after = N[e];
        for (int m = 0; m < 3; ++m) {
          double& value = L[3 * k * m + j];
          const double old = value;
          value = leak * value + 0.5 * dt * (leak * before + after);
          before = old, after = value;
        }
      }
    };
    // The three kinds of node are disjoint: one parallel region, no barrier between them.
#pragma omp parallel
    {
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < layer_nodes.size(); ++i) {
        const long node = layer_nodes[i].node;
        if (on_border[node] || is_implicit[node]) continue;
        layer_residual(i);
        const double h = 0.5 * dt * layer_nodes[i].damping;
        for (long e = 3 * node * k; e < 3 * (node + 1) * k; ++e) {
          const double im = inverse_mass[e / k];
          const double previous = V[e],
                       v = ((1 - h) * previous + dt * im * (F[e] - R[e])) / (1 + h);
          F[e] = 0;
          V[e] = im == 0 ? 0.0 : v;
          S[e] = 0.5 * (previous + V[e]);
          N[e] = U[e] + dt * V[e];
          if (mechanisms) relax(e);
        }
        integrate(i);
      }
#pragma omp for schedule(static) nowait
      for (long i = 0; i < node_count; ++i) {
        const long node = nodes[i];
        if (on_border[node] || layer_index[node] >= 0 || is_implicit[node]) continue;
        for (long c = 0; c < 3; ++c) {
          const double im = inverse_mass[3 * node + c];
          for (long e = (3 * node + c) * k; e < (3 * node + c + 1) * k; ++e) {
            const double previous = V[e], v = previous + dt * im * (F[e] - R[e]);
            F[e] = 0;
            V[e] = v;
            S[e] = 0.5 * (previous + v);
            N[e] = U[e] + dt * v;
            if (mechanisms) relax(e);
          }
        }
      }
#pragma omp for schedule(static) nowait
      for (const Dashpot& d : dashpots) {
        if (is_implicit[d.node]) continue;
        const int i = layer_index[d.node];
        if (i >= 0) layer_residual(i);
        for (long j = 0; j < k; ++j) {
          Eigen::Vector3d previous, residual;
          for (int c = 0; c < 3; ++c) {
            const long e = (3 * d.node + c) * k + j;
            previous[c] = V[e], residual[c] = F[e] - R[e];
            F[e] = 0;
          }
          const Eigen::Vector3d v =
              d.implicit_inverse * (d.explicit_part * previous + dt * residual);
          for (int c = 0; c < 3; ++c) {
            const long e = (3 * d.node + c) * k + j;
            V[e] = v[c];
            S[e] = 0.5 * (previous[c] + V[e]);
            N[e] = U[e] + dt * V[e];
            if (mechanisms) relax(e);
          }
        }
        if (i >= 0) integrate(i);
      }
      // The implicit unknowns' right-hand side dt (f - K u - C v-), rows of the system.
#pragma omp for schedule(static) nowait
      for (const ImplicitNode& in : implicit_nodes) {
        const int i = layer_index[in.node];
        if (i >= 0) layer_residual(i);
        for (long j = 0; j < k; ++j) {
          Eigen::Vector3d previous;
          for (int c = 0; c < 3; ++c) previous[c] = V[(3 * in.node + c) * k + j];
          const Eigen::Vector3d damped = in.damping * previous;
          for (int c = 0; c < 3; ++c) {
            const long e = (3 * in.node + c) * k + j;
            const int row = implicit->index(3L * in.node + c);
            // (+ 0.0: a negative zero would sum to a positive one over the processes.)
            if (row >= 0 && in.supplies)
              implicit_rhs(row, j) = dt * (F[e] - R[e] - damped[c]) + 0.0;
            F[e] = 0;
          }
        }
      }
    }
    if (solves) {
      if (summed) sum_over_processes(implicit_rhs.data(), implicit_rhs.size());
      implicit->solve(implicit_rhs);
#pragma omp parallel for schedule(static)
      for (const ImplicitNode& in : implicit_nodes) {
        for (int c = 0; c < 3; ++c) {
          const int row = implicit->index(3L * in.node + c);
          for (long j = 0; j < k; ++j) {
            const long e = (3 * in.node + c) * k + j;
            const double previous = V[e];
            V[e] = row >= 0 ? previous + implicit_rhs(row, j) : 0.0;
            S[e] = 0.5 * (previous + V[e]);
            N[e] = U[e] + dt * V[e];
            if (mechanisms) relax(e);
          }
        }
        if (const int i = layer_index[in.node]; i >= 0) integrate(i);
      }
      implicit_rhs.setZero();
    }
    // Hanging nodes (held above) take their masters' new state.
    if (mechanisms)
      model.fill_hanging({&next, &s.v, &z});
    else
      model.fill_hanging({&next, &s.v});
    // Divergence, once there, fills the mesh within steps: a look every so many finds it.
    if (step % LayerGrowthWatch::look_every == 0) watch.look(s);
    sample(s);
    if (stop && stop()) return;
    s.u.swap(next);
    s.t += dt;
  }
}

}  // namespace soil
