#include "spectral_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "infinite_element.h"
#include "static_preconditioner.h"

namespace soil {

std::vector<BorderNode> spectral_border(const SpectralMesh& mesh, const SoilProfile& site) {
  const int n = mesh.order() + 1;
  const auto& x = mesh.basis.points;
  const auto& w = mesh.basis.weights;
  std::map<int, double> area;
  std::map<int, Eigen::Vector3d> normal;
  for (std::size_t f = 0; f < mesh.hex.border.size(); ++f) {
    std::array<Eigen::Vector3d, 4> c;
    for (int a = 0; a < 4; ++a) c[a] = mesh.hex.nodes[mesh.hex.border[f].nodes[a]];
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Eigen::Vector3d ds, dt;
        const Eigen::Vector3d p = bilinear_point(c, x[i], x[j], &ds, &dt);
        Eigen::Vector3d nw = w[i] * w[j] * ds.cross(dt);
        if (nw.dot(p - mesh.hex.centre) < 0) nw = -nw;  // outward whichever the numbering
        const int id = mesh.border_nodes[f][i + n * j];
        area[id] += nw.norm();
        normal.emplace(id, Eigen::Vector3d::Zero()).first->second += nw;
      }
  }
  // A hanging node's share of the border goes to its masters (lumped like the mass: C^T D C's
  // row sums), so that the dashpots and springs act on free nodes only.
  for (const HangingNode& h : mesh.hanging)
    if (auto it = area.find(h.node); it != area.end()) {
      for (std::size_t i = 0; i < h.masters.size(); ++i) {
        area[h.masters[i]] += h.weights[i] * it->second;
        normal.emplace(h.masters[i], Eigen::Vector3d::Zero()).first->second +=
            h.weights[i] * normal.at(h.node);
      }
      area.erase(h.node);
      normal.erase(h.node);
    }
  std::vector<BorderNode> border;
  for (const auto& [node, a] : area) {
    const Material& m = site.at_depth(-mesh.nodes[node].z());
    const double rho = m.density, G = m.shear_modulus(), R = mesh.hex.radius;
    border.push_back({node, normal.at(node).normalized(), a, rho * m.pressure_wave_speed * a,
                      rho * m.shear_wave_speed * a, 4 * G / R * a, 3 * G / R * a});
  }
  return border;
}

namespace {

ViscoelasticDamping damping_for(const SoilProfile& site, double max_frequency) {
  return fit_constant_q(site.largest_damping_ratio(), 1.0, std::max(max_frequency, 2.0));
}

MaterialAt unrelaxed(const SoilProfile& site, const ViscoelasticDamping& damping) {
  const double largest = site.largest_damping_ratio();
  return [&site, &damping, largest](const Eigen::Vector3d& p) {
    const Material& m = site.at_depth(-p.z());
    const double scale = largest > 0 ? m.damping_ratio / largest : 0.0;
    const double factor = damping.active() ? damping.unrelaxed_factor(scale) : 1.0;
    return PointMaterial{factor * m.lame_lambda(), factor * m.shear_modulus(), m.density, scale};
  };
}

}  // namespace

SpectralModel::SpectralModel(SpectralMesh mesh, const SoilProfile& site, double max_frequency,
                             const std::vector<int>& owner, int rank,
                             const PerfectlyMatchedLayer& layer)
    : mesh_(std::move(mesh)),
      site_(site),
      damping_(damping_for(site, max_frequency)),
      stiffness_(mesh_, unrelaxed(site, damping_), owner, rank, layer),
      border_(spectral_border(mesh_, site)),
      layer_(layer) {
  std::vector<char> hanging(mesh_.nodes.size(), 0);
  for (const HangingNode& h : mesh_.hanging) hanging[h.node] = 1;
  if (layer_.active())
    for (int node : stiffness_.nodes())
      if (const auto p = layer_.at(mesh_.nodes[node]); p.d > 0 && !hanging[node])
        layer_nodes_.push_back({node, p.d + 2 * p.a, 2 * p.a * p.d + p.a * p.a, p.a * p.a * p.d});
  // Hanging nodes follow their masters (fill_hanging): no unknowns of their own.
  for (int node : mesh_.symmetry_nodes)
    if (!hanging[node]) constrained_dofs_.push_back(3 * node + 1);
  for (const HangingNode& h : mesh_.hanging)
    for (int c = 0; c < 3; ++c) constrained_dofs_.push_back(3 * h.node + c);
  std::sort(constrained_dofs_.begin(), constrained_dofs_.end());
  if (!owner.empty()) {  // this process's border nodes only
    std::vector<char> local(mesh_.nodes.size(), 0);
    for (int node : stiffness_.nodes()) local[node] = 1;
    std::erase_if(border_, [&](const BorderNode& b) { return !local[b.node]; });
  }
  std::vector<Eigen::Triplet<double>> springs;
  for (const BorderNode& b : border_) {
    const Eigen::Matrix3d k = b.stiffness();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) springs.emplace_back(3 * b.node + i, 3 * b.node + j, k(i, j));
  }
  Eigen::SparseMatrix<double> spring_matrix(dofs(), dofs());
  spring_matrix.setFromTriplets(springs.begin(), springs.end());
  if (mesh_.hanging.empty()) {
    far_field_static_ = infinite_elements(mesh_, site) - spring_matrix;
  } else {
    const Eigen::SparseMatrix<double> C =
        constraint_matrix(mesh_.hanging, static_cast<int>(mesh_.nodes.size()));
    far_field_static_ =
        Eigen::SparseMatrix<double>(C.transpose() * infinite_elements(mesh_, site) * C) -
        spring_matrix;
  }
  far_field_static_.makeCompressed();
  for (const BorderNode& b : border_)
    for (int c = 0; c < 3; ++c) border_dofs_.push_back(3L * b.node + c);
}

void SpectralModel::add_far_field(const CaseMatrix& x, CaseMatrix& y) const {
  const long rows = static_cast<long>(border_dofs_.size()), k = x.cols();
  const int* start = far_field_static_.outerIndexPtr();
  const int* column = far_field_static_.innerIndexPtr();
  const double* value = far_field_static_.valuePtr();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < rows; ++i) {
    const long row = border_dofs_[i];
    for (long j = 0; j < k; ++j) {
      double sum = 0;
      for (int s = start[row]; s < start[row + 1]; ++s)
        sum += value[s] * x.data()[column[s] * k + j];
      y.data()[row * k + j] += sum;
    }
  }
}

void SpectralModel::internal_forces(const CaseMatrix& x, const CaseMatrix* z, CaseMatrix& y,
                                    LayerState* layer) const {
  const long k = x.cols();
  y.resize(x.rows(), k);
  for (long j = 0; j < k; ++j)
    if (layer)
      stiffness_.apply(x.data() + j, z ? z->data() + j : nullptr, y.data() + j, k, *layer,
                       static_cast<int>(j));
    else
      stiffness_.apply(x.data() + j, z ? z->data() + j : nullptr, y.data() + j, k);
#pragma omp parallel for schedule(static)
  for (const BorderNode& b : border_)
    y.middleRows<3>(3 * b.node) += b.stiffness() * x.middleRows<3>(3 * b.node);
}

CaseMatrix solve_static(const SpectralModel& model, const CaseMatrix& f, double tolerance,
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

CaseMatrix held_border_forces(const SpectralModel& model, const CaseMatrix& u0) {
  CaseMatrix held = CaseMatrix::Zero(u0.rows(), u0.cols());
  model.add_far_field(-u0, held);
  model.constrain(held);
  return held;
}

double stable_time_step(const SpectralModel& model) {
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
    x /= x.norm();
    CaseMatrix scaled = s.asDiagonal() * x;
    model.fill_hanging(scaled);
    model.internal_forces(scaled, nullptr, y);
    y = s.asDiagonal() * y;
    model.constrain(y);
    lambda = x.col(0).dot(y.col(0));
    x = y;
  }
  return 0.85 * 2 / std::sqrt(lambda);
}

void run_spectral_explicit(const SpectralModel& model, double dt, double duration,
                           const CaseForces& forces, const StateSampler& sample,
                           const CaseMatrix& initial) {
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
  std::vector<double> displacement_integral(layer_nodes.size() * 3 * k, 0.0);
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
      for (long e = first; e < first + 3 * k; ++e)
        R[e] += mass[e / k] * (layer_nodes[i].stiffness * U[e] +
                               layer_nodes[i].integral * I[3 * i * k + e - first]);
    };
    auto integrate = [&](std::size_t i) {
      const long first = 3L * layer_nodes[i].node * k;
      for (long e = first; e < first + 3 * k; ++e)
        I[3 * i * k + e - first] += 0.5 * dt * (U[e] + N[e]);
    };
    // The three kinds of node are disjoint: one parallel region, no barrier between them.
#pragma omp parallel
    {
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < layer_nodes.size(); ++i) {
        const long node = layer_nodes[i].node;
        if (on_border[node]) continue;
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
        if (on_border[node] || layer_index[node] >= 0) continue;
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
    }
    // Hanging nodes (held above) take their masters' new state.
    model.fill_hanging(next);
    model.fill_hanging(s.v);
    if (mechanisms) model.fill_hanging(z);
    // Divergence, once there, fills the mesh within steps: a look every 64 steps finds it.
    if (step % 64 == 0 && !s.v.allFinite())
      throw std::runtime_error(
          fmt::format("explicit scheme: the solution diverged at t = {:.4g} s", s.t));
    sample(s);
    s.u.swap(next);
    s.t += dt;
  }
}

}  // namespace soil
