#include "stepping/implicit_elements.h"

#include <fmt/format.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mesh/hanging_nodes.h"
#include "operator/element_stiffness.h"
#include "operator/single_threaded_blas.h"
#include "stepping/stable_time_step.h"
#include "stepping/time_levels.h"

namespace soil {

namespace {

// The factor's entries per implicit element grow with their number as m^0.4 (measured: 120,
// 155 and 200 thousand for 306, 336 and 1151 elements: a paved road, a concrete wall and its
// thin neighbours, a slab and half the ground around it).
constexpr double fill_growth = 0.4;
// The factor's largest size [GB]: a scenario's run must fit in 4 GB.
constexpr double largest_factor_gb = 2;
// Below this gain one explicit step for all is kept.
constexpr double least_speedup = 1.25;
// Elements whose estimated step is within this factor of the one asked are implicit too: the
// estimate is the cells' (time_levels.h), the explicit rest's own step a power iteration.
constexpr double step_margin = 1.25;

}  // namespace

ImplicitChoice implicit_elements_below(const NodalMesh& mesh, const SoilProfile& site,
                                       double stable_step, double step) {
  const std::vector<double> estimate = element_step_estimates(mesh, site);
  const double scale = stable_step / *std::min_element(estimate.begin(), estimate.end());
  ImplicitChoice choice;
  choice.element.assign(mesh.elements(), 0);
  for (int e = 0; e < mesh.elements(); ++e)
    if (scale * estimate[e] < step_margin * step) choice.element[e] = 1, ++choice.elements;
  choice.step = step;
  choice.estimated_speedup = step / stable_step;
  return choice;
}

ImplicitChoice choose_implicit_elements(const NodalMesh& mesh, const SoilProfile& site,
                                        double stable_step, double max_frequency,
                                        double solve_cost) {
  const std::vector<double> estimate = element_step_estimates(mesh, site);
  const int elements = mesh.elements();
  std::vector<double> sorted = estimate;
  std::sort(sorted.begin(), sorted.end());
  const double scale = stable_step / sorted.front();  // estimate -> step, by the stiffest
  const double single_cost = elements / stable_step;
  ImplicitChoice best;
  double best_cost = single_cost;
  // Implicit: the m stiffest elements; the step then that of the (m+1)-th, at most 1/40 of
  // f_max's period: the trapezoidal rule's period error there is (w dt)^2 / 12 = 0.2 %
  // (measured on a small paved box under the truck's loads, against a step of 5 us, its
  // receivers band-limited to f_max = 20 Hz: 0.1-0.4 % RMS at 1/140, 0.7-1.0 % at 1/70 and
  // 0.5-1.4 % at 1/36 of the period; the explicit scheme's own step is about 1/60).
  const double largest_step = 1 / (40 * max_frequency);
  for (int m = 1; m < elements; ++m) {
    if (sorted[m] == sorted[m - 1]) continue;
    const double step = std::min(scale * sorted[m], largest_step);
    const double cost = (elements + solve_cost * m * std::pow(m / 300.0, fill_growth)) / step;
    if (cost < best_cost) {
      best_cost = cost;
      best.elements = m, best.step = step;
    }
  }
  best.estimated_speedup = single_cost / best_cost;
  if (best.estimated_speedup < least_speedup) return {};
  const double threshold = best.step / scale;
  best.element.assign(elements, 0);
  for (int e = 0; e < elements; ++e) best.element[e] = estimate[e] < threshold;
  return best;
}

double implicit_explicit_stable_step(const GroundModel& whole, const std::vector<char>& implicit) {
  std::vector<char> explicit_elements(implicit.size());
  for (std::size_t e = 0; e < implicit.size(); ++e) explicit_elements[e] = !implicit[e];
  const ElasticOperator rest = whole.part_stiffness(explicit_elements, true);
  return stable_time_step(whole, [&](const CaseMatrix& x, CaseMatrix& y) {
    y.resize(x.rows(), x.cols());
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      rest.apply(x.data() + j, nullptr, y.data() + j, x.cols());
  });
}

struct ImplicitSystem::Factor {
  // The supernodal factor, its size readable.
  struct Llt : Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
    long entries() const { return m_cholmodFactor ? static_cast<long>(m_cholmodFactor->xsize) : 0; }
  } llt;
};

namespace {

using ConstraintRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// What an element's local DOF becomes among the unknowns: itself, or a hanging node's masters
// with their weights (C, mesh/hanging_nodes.h).
template <class Visit>
void for_each_unknown(const ConstraintRows& C, long dof, Visit visit) {
  for (ConstraintRows::InnerIterator it(C, dof); it; ++it) visit(it.col(), it.value());
}

}  // namespace

ImplicitSystem::ImplicitSystem(const GroundModel& whole, const std::vector<char>& implicit,
                               double dt)
    : dt_(dt), factor_(std::make_unique<Factor>()) {
  const NodalMesh& mesh = whole.mesh();
  const long n = whole.dofs();
  const int q = mesh.nodes_per_element();
  const Eigen::VectorXd& mass = whole.stiffness().lumped_mass();
  const ConstraintRows C = constraint_matrix(mesh.hanging, static_cast<int>(mesh.nodes.size()));
  std::vector<char> fixed(n, 0);
  for (int d : whole.constrained_dofs()) fixed[d] = 1;
  for (long d = 0; d < n; ++d) fixed[d] = fixed[d] || !(mass[d] > 0);
  std::vector<char> reached(n, 0);
  for (int e = 0; e < mesh.elements(); ++e)
    if (implicit[e])
      for (int p = 0; p < q; ++p)
        for (int c = 0; c < 3; ++c)
          for_each_unknown(C, 3L * mesh.element_nodes[std::size_t(e) * q + p] + c,
                           [&](long u, double) { reached[u] = !fixed[u]; });
  index_.assign(n, -1);
  for (long d = 0; d < n; ++d)
    if (reached[d]) {
      index_[d] = static_cast<int>(dofs_.size());
      dofs_.push_back(d);
      if (nodes_.empty() || nodes_.back() != d / 3) nodes_.push_back(static_cast<int>(d / 3));
    }
  if (dofs_.empty()) throw std::invalid_argument("implicit elements: no unknowns to step");
  const int m = size();
  // Node by node: M + dt/2 C (the dashpots' 3 x 3, the layer's damping times the mass).
  std::vector<Eigen::Matrix3d> damping(mesh.nodes.size(), Eigen::Matrix3d::Zero());
  for (const BorderNode& b : whole.border()) damping[b.node] += b.damping();
  for (const GroundModel::LayerNode& l : whole.layer_nodes())
    damping[l.node] += l.damping * Eigen::Matrix3d(mass.segment<3>(3L * l.node).asDiagonal());
  std::vector<Eigen::Triplet<double>> entries;
  for (int node : nodes_) {
    node_damping_.push_back(damping[node]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) {
        const int a = index_[3L * node + i], b = index_[3L * node + j];
        if (a < 0 || b < 0) continue;
        entries.emplace_back(a, b,
                             (i == j ? mass[3L * node + i] : 0.0) + 0.5 * dt * damping[node](i, j));
      }
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(entries.begin(), entries.end());
  // + dt^2/4 K_I, element by element (C^T K_e C through the hanging nodes), a chunk at a time.
  const MaterialAt material = whole.material();
  const double beta = 0.25 * dt * dt;
  std::vector<std::vector<std::pair<int, double>>> local(3 * q);
  int chunk = 0;
  entries.clear();
  auto flush = [&] {
    Eigen::SparseMatrix<double> part(m, m);
    part.setFromTriplets(entries.begin(), entries.end());
    A += part;
    entries.clear(), chunk = 0;
  };
  for (int e = 0; e < mesh.elements(); ++e) {
    if (!implicit[e]) continue;
    const Eigen::MatrixXd K = element_stiffness(mesh, e, material);
    for (int a = 0; a < 3 * q; ++a) {
      local[a].clear();
      for_each_unknown(C, 3L * mesh.element_nodes[std::size_t(e) * q + a / 3] + a % 3,
                       [&](long u, double w) {
                         if (index_[u] >= 0) local[a].emplace_back(index_[u], w);
                       });
    }
    for (int a = 0; a < 3 * q; ++a)
      for (int b = 0; b < 3 * q; ++b) {
        if (K(a, b) == 0) continue;
        for (const auto& [i, wi] : local[a])
          for (const auto& [j, wj] : local[b])
            if (i >= j) entries.emplace_back(i, j, beta * wi * wj * K(a, b));
      }
    if (++chunk == 32) flush();
  }
  flush();
  factorise(A);
}

void ImplicitSystem::factorise(const Eigen::SparseMatrix<double>& A) {
  single_threaded_blas();
  factor_->llt.analyzePattern(A);
  // The factor's size is known from its pattern: refused before it is allocated.
  if (const double gb = 8e-9 * static_cast<double>(factor_->llt.entries()); gb > largest_factor_gb)
    throw std::runtime_error(fmt::format(
        "implicit elements: the factor of their system ({} unknowns) would take {:.1f} GB (at "
        "most {:.0f}): give time.stiff_elements \"explicit\" or \"substeps\", or coarser cells",
        size(), gb, largest_factor_gb));
  factor_->llt.factorize(A);
  if (factor_->llt.info() != Eigen::Success)
    throw std::runtime_error("implicit elements: the system's factorisation failed");
  nonzeros_ = static_cast<int>(factor_->llt.entries());
}

ImplicitSystem::~ImplicitSystem() = default;
ImplicitSystem::ImplicitSystem(ImplicitSystem&&) noexcept = default;

void ImplicitSystem::solve(Eigen::MatrixXd& b) const {
  b = factor_->llt.solve(b).eval();
}

}  // namespace soil
