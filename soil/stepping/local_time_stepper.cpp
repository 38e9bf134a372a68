#include "stepping/local_time_stepper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "stepping/layer_growth_watch.h"
#include "stepping/stable_time_step.h"

namespace soil {
namespace {

// A field with the rows of `nodes` only (the others zero), and the hanging nodes' interpolation.
void keep_rows(const CaseMatrix& from, CaseMatrix& to, const std::vector<int>& nodes,
               const GroundModel& model) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nodes.size(); ++i)
    to.middleRows<3>(3L * nodes[i]) = from.middleRows<3>(3L * nodes[i]);
  model.fill_hanging(to);
}

// A field less the rows of `nodes`, and the hanging nodes' interpolation of the rest.
void drop_rows(const CaseMatrix& from, CaseMatrix& to, const std::vector<int>& nodes,
               const GroundModel& model) {
  to = from;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nodes.size(); ++i) to.middleRows<3>(3L * nodes[i]).setZero();
  model.fill_hanging(to);
}

// y = K x for one operator, every case (column), its layer's memory advanced once.
void apply_cases(const ElasticOperator& op, const CaseMatrix& x, const CaseMatrix* z, CaseMatrix& y,
                 LayerState& layer) {
  const long k = x.cols();
  for (long j = 0; j < k; ++j)
    op.apply(x.data() + j, z ? z->data() + j : nullptr, y.data() + j, k, layer,
             static_cast<int>(j));
}

// One rate (the step or the substep): what the node-by-node update needs.
struct Rate {
  double dt = 0, leak = 1;
  std::vector<double> keep, take;  // the memory variables' trapezoidal rule
  // Per border node, (M + dt/2 C)^-1 and M - dt/2 C (a constrained component out of both).
  std::vector<Eigen::Matrix3d> implicit_inverse, explicit_part;
};

// The node-by-node part of the scheme, at either rate: the springs' and the layer's forces
// into a residual, and a node's kick and drift (velocity then displacement, the memory
// variables and the layer's integrals after them).
class NodeUpdate {
 public:
  // Nodes marked in `plain` take none of the layer's mass terms.
  NodeUpdate(const GroundModel& model, int cases, const std::vector<char>* plain = nullptr)
      : model_(model), k_(cases) {
    const Eigen::VectorXd& mass = model.stiffness().lumped_mass();
    const long n = model.dofs();
    inverse_mass_ = (mass.array() > 0).select(mass.cwiseInverse(), 0.0);
    CaseMatrix fixed = CaseMatrix::Ones(n, 1);
    model.constrain(fixed);
    inverse_mass_.array() *= fixed.col(0).array();
    layer_index_.assign(n / 3, -1);
    for (std::size_t i = 0; i < model.layer_nodes().size(); ++i)
      if (const int node = model.layer_nodes()[i].node; !plain || !(*plain)[node])
        layer_index_[node] = int(i);
    border_index_.assign(n / 3, -1);
    for (std::size_t i = 0; i < model.border().size(); ++i)
      border_index_[model.border()[i].node] = int(i);
    shift_ = model.layer().frequency_shift;
    integrals_ = shift_ > 0 ? 3 : 1;
    integral_.assign(model.layer_nodes().size() * 3 * k_ * integrals_, 0.0);
  }

  Rate rate(double dt) const {
    Rate r{dt, std::exp(-shift_ * dt), {}, {}, {}, {}};
    const Eigen::VectorXd& mass = model_.stiffness().lumped_mass();
    for (const BorderNode& border : model_.border()) {
      const int node = border.node, i = layer_index_[node];
      const Eigen::Matrix3d M = mass.segment<3>(3 * node).asDiagonal();
      const Eigen::Matrix3d C =
          border.damping() + (i >= 0 ? model_.layer_nodes()[i].damping : 0.0) * M;
      Eigen::Matrix3d implicit = M + 0.5 * dt * C, explicit_part = M - 0.5 * dt * C;
      for (int c = 0; c < 3; ++c)
        if (inverse_mass_[3 * node + c] == 0) {
          implicit.row(c).setZero(), implicit.col(c).setZero(), implicit(c, c) = 1;
          explicit_part.row(c).setZero();
        }
      Eigen::Matrix3d inverse = implicit.inverse();
      for (int c = 0; c < 3; ++c)
        if (inverse_mass_[3 * node + c] == 0) inverse.col(c).setZero();
      r.implicit_inverse.push_back(inverse), r.explicit_part.push_back(explicit_part);
    }
    const ViscoelasticDamping& d = model_.damping();
    for (double frequency : d.relaxation_frequencies) {
      const double h = 0.5 * dt * frequency;
      r.keep.push_back((1 - h) / (1 + h)), r.take.push_back(h / (1 + h));
    }
    return r;
  }

  // F -= springs x + the layer's mass terms other than rho u'' (its damping is taken at the
  // new velocity, in the kick), at `node`'s DOFs.
  void subtract_node_forces(int node, const CaseMatrix& x, CaseMatrix& f) const {
    if (const int b = border_index_[node]; b >= 0)
      f.middleRows<3>(3L * node) -= model_.border()[b].stiffness() * x.middleRows<3>(3L * node);
    const int i = layer_index_[node];
    if (i < 0) return;
    const GroundModel::LayerNode& l = model_.layer_nodes()[i];
    const Eigen::VectorXd& mass = model_.stiffness().lumped_mass();
    const long first = 3L * node * k_;
    const double* I = integral_.data() + 3L * integrals_ * i * k_;
    const double* X = x.data();
    double* F = f.data();
    for (long e = first; e < first + 3 * k_; ++e) {
      const long j = e - first;
      double sum = l.stiffness * X[e] + l.integral * I[j];
      if (integrals_ == 3) sum += l.second * I[3 * k_ + j] + l.third * I[6 * k_ + j];
      F[e] -= mass[e / k_] * sum;
    }
  }

  // Kick and drift of `node` over r.dt: its half-step velocity v from v- by the increment
  // dv (the undamped scheme's, per entry), its damping taken implicitly; x holds its
  // displacement, overwritten; `mean` the velocity at the kick (the mean of the half-steps
  // around it).
  void advance(int node, const Rate& r, const double* dv, double* x, double* v, double* mean,
               CaseMatrix& z, std::vector<CaseMatrix>& memory) const {
    const long first = 3L * node * k_, last = first + 3 * k_;
    thread_local std::vector<double> previous;
    previous.resize(3 * k_);
    for (long e = first; e < last; ++e) previous[e - first] = v[e];
    kick(node, r, dv + first, v);
    const int i = layer_index_[node];
    for (long e = first; e < last; ++e) {
      mean[e] = 0.5 * (previous[e - first] + v[e]);
      const double before = x[e];
      x[e] = before + r.dt * v[e];
      if (!memory.empty()) relax(e, before + x[e], r, z, memory);
      if (i >= 0) integrate(i, e - first, before, x[e], r);
    }
  }

  const Eigen::VectorXd& inverse_mass() const { return inverse_mass_; }

 private:
  // v+ from v- and the undamped increment: plain, with the layer's damping, or through a
  // dashpot (3 x 3), by the trapezoidal rule.
  void kick(int node, const Rate& r, const double* dv, double* v) const {
    const long first = 3L * node * k_;
    const int i = layer_index_[node], b = border_index_[node];
    const double layer_damping = i >= 0 ? model_.layer_nodes()[i].damping : 0.0;
    if (b < 0) {
      const double h = 0.5 * r.dt * layer_damping;
      for (long e = first; e < first + 3 * k_; ++e) {
        const double im = inverse_mass_[e / k_];
        const double next = ((1 - h) * v[e] + dv[e - first]) / (1 + h);
        v[e] = im == 0 ? 0.0 : next;
      }
      return;
    }
    const Eigen::Matrix3d M = model_.stiffness().lumped_mass().segment<3>(3 * node).asDiagonal();
    const Eigen::Matrix3d& inverse = r.implicit_inverse[b];
    const Eigen::Matrix3d& explicit_part = r.explicit_part[b];
    for (long j = 0; j < k_; ++j) {
      Eigen::Vector3d previous, increment;
      for (int c = 0; c < 3; ++c)
        previous[c] = v[first + c * k_ + j], increment[c] = dv[c * k_ + j];
      const Eigen::Vector3d next = inverse * (explicit_part * previous + M * increment);
      for (int c = 0; c < 3; ++c) v[first + c * k_ + j] = next[c];
    }
  }

  void relax(long e, double sum, const Rate& r, CaseMatrix& z,
             std::vector<CaseMatrix>& memory) const {
    const std::vector<double>& Y = model_.damping().weights;
    double zeta = 0;
    for (std::size_t l = 0; l < memory.size(); ++l) {
      double& m = memory[l].data()[e];
      m = r.keep[l] * m + r.take[l] * sum;
      zeta += Y[l] * m;
    }
    z.data()[e] = zeta;
  }

  // The trapezoidal rule, for leaky integrals with their exact decay over the step.
  void integrate(int i, long j, double before, double after, const Rate& r) const {
    double* I = integral_.data() + 3L * integrals_ * i * k_;
    if (integrals_ == 1) {
      I[j] += 0.5 * r.dt * (before + after);
      return;
    }
    for (int m = 0; m < 3; ++m) {
      double& value = I[3 * k_ * m + j];
      const double old = value;
      value = r.leak * value + 0.5 * r.dt * (r.leak * before + after);
      before = old, after = value;
    }
  }

  const GroundModel& model_;
  long k_;
  Eigen::VectorXd inverse_mass_;
  std::vector<int> layer_index_, border_index_;
  double shift_ = 0;
  int integrals_ = 1;
  mutable std::vector<double> integral_;  // per layer node, 3 k values per integral
};

// This process's unknowns (never a hanging node), by level: the coarse ones the fine elements
// never reach, the inner ones, and among those the fine ones.
struct NodeLists {
  std::vector<int> coarse, inner, fine;
};

NodeLists node_lists(const GroundModel& model, const TimeLevels& levels) {
  std::vector<char> hanging(model.mesh().nodes.size(), 0);
  for (const HangingNode& h : model.mesh().hanging) hanging[h.node] = 1;
  NodeLists lists;
  for (int node : model.stiffness().nodes()) {
    if (hanging[node]) continue;
    (levels.inner_node[node] ? lists.inner : lists.coarse).push_back(node);
    if (levels.fine_node[node]) lists.fine.push_back(node);
  }
  return lists;
}

}  // namespace

double coarse_stable_step(const GroundModel& whole, const TimeLevels& levels) {
  std::vector<char> coarse(levels.fine_element.size());
  for (std::size_t e = 0; e < coarse.size(); ++e) coarse[e] = !levels.fine_element[e];
  const ElasticOperator op = whole.part_stiffness(coarse);
  const NodeLists lists = node_lists(whole, levels);
  std::vector<char> fine_node(whole.mesh().nodes.size(), 0);
  for (int node : lists.fine) fine_node[node] = 1;
  // (The springs with the stiffness, as in stable_time_step(model).)
  return stable_time_step(whole, [&](const CaseMatrix& x, CaseMatrix& y) {
    CaseMatrix masked;
    drop_rows(x, masked, lists.fine, whole);
    y = CaseMatrix::Zero(x.rows(), 1);
    op.apply(masked.data(), nullptr, y.data(), 1);
    for (const BorderNode& b : whole.border())
      if (!fine_node[b.node])
        y.middleRows<3>(3L * b.node) += b.stiffness() * masked.middleRows<3>(3L * b.node);
    for (int node : lists.fine) y.middleRows<3>(3L * node).setZero();
  });
}

void step_local_time_steps(const GroundModel& model, const TimeLevels& levels, double duration,
                           const CaseForces& forces, const StateSampler& sample,
                           const CaseMatrix& initial, const StopCondition& stop) {
  const long n = model.dofs(), k = initial.cols();
  const double dt = levels.step, substep = dt / levels.ratio;
  if (!(dt > 0) || !(duration > 0) || initial.rows() != n)
    throw std::invalid_argument("local time stepping: bad step, duration or initial state");
  std::vector<char> coarse_elements(levels.fine_element.size());
  for (std::size_t e = 0; e < coarse_elements.size(); ++e)
    coarse_elements[e] = !levels.fine_element[e];
  const ElasticOperator coarse_op = model.part_stiffness(coarse_elements);
  // The substeps take the inner elements' plain elastic stress, and their fine nodes none of
  // the layer's mass terms: where a stiff layer runs into the absorbing layer it is plain
  // ground, its waves taken by the dashpots on the border and the layer beneath. (The layer's
  // memory cannot follow the substeps, which restart from rest at every step.)
  // The fine elements elastic, at their given speeds: their memory variables' force, held
  // over a step, would act on them at the coarse rate (the stiff layer's damping against the
  // ground's: measured, a concrete slab's grew without bound).
  const ElasticOperator fine_op =
      model.part_stiffness(levels.inner_element, true, levels.fine_element);
  LayerState coarse_layer = coarse_op.start_layer(dt, static_cast<int>(k));
  LayerState fine_layer = fine_op.start_layer(substep, static_cast<int>(k));
  const NodeLists lists = node_lists(model, levels);
  NodeUpdate update(model, static_cast<int>(k), &levels.fine_node);
  const Rate rate = update.rate(dt);
  const Eigen::VectorXd& inverse_mass = update.inverse_mass();
  const int mechanisms = static_cast<int>(model.damping().weights.size());
  std::vector<CaseMatrix> memory(mechanisms, initial);
  CaseMatrix z = mechanisms ? CaseMatrix(model.damping().weight_sum() * initial) : CaseMatrix();
  SteppingState s{0, initial, CaseMatrix::Zero(n, k)};
  CaseMatrix velocity = CaseMatrix::Zero(n, k), f = CaseMatrix::Zero(n, k), next = initial;
  CaseMatrix coarse_force = CaseMatrix::Zero(n, k), fine_force = CaseMatrix::Zero(n, k);
  CaseMatrix increment = CaseMatrix::Zero(n, k), inner_velocity = CaseMatrix::Zero(n, k);
  CaseMatrix masked, masked_memory, fine_field = CaseMatrix::Zero(n, k), fine_memory;
  if (mechanisms) fine_memory = CaseMatrix::Zero(n, k);
  const long steps = std::lround(std::ceil(duration / dt));
  // Divergence, once there, fills the mesh within steps; under local time stepping it can
  // also grow slowly from the stiff elements: a velocity no traffic gives the ground (10 m/s)
  // is taken as its sign.
  LayerGrowthWatch watch(model, "local time stepping", 10,
                         " (run again with time.stiff_elements \"implicit\" or \"explicit\")");
  for (long step = 0; step < steps; ++step) {
    forces(s.t, f);
    // The coarse part, held over the step: the loads less the forces of the field without the
    // fine unknowns, and the springs' and the layer's node by node. (Rows an operator never
    // writes stay zero: each takes only the nodes its elements reach.)
    drop_rows(s.u, masked, lists.fine, model);
    if (mechanisms) drop_rows(z, masked_memory, lists.fine, model);
    apply_cases(coarse_op, masked, mechanisms ? &masked_memory : nullptr, coarse_force,
                coarse_layer);
    if (mechanisms) keep_rows(z, fine_memory, lists.fine, model);
    const std::vector<int>& all = model.stiffness().nodes();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < all.size(); ++i) {
      const long r = 3L * all[i];
      f.middleRows<3>(r) -= coarse_force.middleRows<3>(r);
      update.subtract_node_forces(all[i], s.u, f);
    }
    // The unknowns the fine elements never reach: the plain step's increment.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < lists.coarse.size(); ++i)
      for (long e = 3L * lists.coarse[i] * k; e < 3L * (lists.coarse[i] + 1) * k; ++e)
        increment.data()[e] = dt * inverse_mass[e / k] * f.data()[e];
        // The others: substeps from rest at u_n under the held force and the fine part (the
        // field of the fine unknowns only); the two-step scheme's u_{n+1} = 2 y_p - u_{n-1} is the
        // increment 2 (y_p - u_n) / dt of the half-step velocity.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < lists.inner.size(); ++i) {
      const long r = 3L * lists.inner[i];
      next.middleRows<3>(r) = s.u.middleRows<3>(r);
      inner_velocity.middleRows<3>(r).setZero();
    }
    for (int m = 0; m < levels.ratio; ++m) {
      keep_rows(next, fine_field, lists.fine, model);
      apply_cases(fine_op, fine_field, mechanisms ? &fine_memory : nullptr, fine_force, fine_layer);
      const double kick = m == 0 ? 0.5 * substep : substep;
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < lists.inner.size(); ++i)
        for (long e = 3L * lists.inner[i] * k; e < 3L * (lists.inner[i] + 1) * k; ++e) {
          inner_velocity.data()[e] +=
              kick * inverse_mass[e / k] * (f.data()[e] - fine_force.data()[e]);
          next.data()[e] += substep * inner_velocity.data()[e];
        }
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < lists.inner.size(); ++i)
      for (long e = 3L * lists.inner[i] * k; e < 3L * (lists.inner[i] + 1) * k; ++e)
        increment.data()[e] = 2 * (next.data()[e] - s.u.data()[e]) / dt;
        // Every unknown: its velocity (damping implicit), displacement and memory.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < all.size(); ++i) {
      const int node = all[i];
      next.middleRows<3>(3L * node) = s.u.middleRows<3>(3L * node);
      update.advance(node, rate, increment.data(), next.data(), velocity.data(), s.v.data(), z,
                     memory);
    }
    f.setZero();
    if (mechanisms)
      model.fill_hanging({&next, &s.v, &z});
    else
      model.fill_hanging({&next, &s.v});
    if (step % LayerGrowthWatch::look_every == 0) watch.look(s);
    sample(s);
    if (stop && stop()) return;
    s.u.swap(next);
    s.t += dt;
  }
}

}  // namespace soil
