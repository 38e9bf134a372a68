#include "stepping/time_levels.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace soil {

std::vector<double> element_step_estimates(const NodalMesh& mesh, const SoilProfile& site) {
  const int n = mesh.order() + 1;
  const std::vector<double>& x = mesh.basis.points;
  // The natural gap to a GLL point's closer neighbour, per index.
  std::vector<double> gap(n);
  for (int i = 0; i < n; ++i)
    gap[i] = std::min(i > 0 ? x[i] - x[i - 1] : 2.0, i + 1 < n ? x[i + 1] - x[i] : 2.0);
  std::vector<double> estimate(mesh.elements());
  for (int e = 0; e < mesh.elements(); ++e) {
    double smallest = INFINITY;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector3d r(x[i], x[j], x[k]);
          const Eigen::Matrix3d J = mesh.jacobian(e, r);
          const int index[3] = {i, j, k};
          double inverse_square = 0;
          for (int d = 0; d < 3; ++d) {
            const double h = J.col(d).norm() * gap[index[d]];
            inverse_square += 1 / (h * h);
          }
          // Just inside the cell, as the operator takes its material.
          const Eigen::Vector3d p = mesh.position(e, (1 - 1e-9) * r);
          const double cp = site.at(p.x(), p.y(), -p.z()).pressure_wave_speed;
          smallest = std::min(smallest, 1 / (cp * std::sqrt(inverse_square)));
        }
    estimate[e] = smallest;
  }
  return estimate;
}

namespace {

// Where a point's share goes: a node, or a hanging node's masters.
std::vector<std::vector<int>> unknowns_of_nodes(const NodalMesh& mesh) {
  std::vector<std::vector<int>> of(mesh.nodes.size());
  for (std::size_t i = 0; i < of.size(); ++i) of[i] = {static_cast<int>(i)};
  for (const HangingNode& h : mesh.hanging) of[h.node] = h.masters;
  return of;
}

}  // namespace

void mark_time_levels(const NodalMesh& mesh, std::vector<char> fine, TimeLevels& levels) {
  const int q = mesh.nodes_per_element(), elements = mesh.elements();
  const auto unknowns = unknowns_of_nodes(mesh);
  auto visit = [&](int e, auto&& f) {
    for (int p = 0; p < q; ++p)
      for (int u : unknowns[mesh.element_nodes[std::size_t(e) * q + p]]) f(u);
  };
  levels.fine_node.assign(mesh.nodes.size(), 0);
  levels.inner_node.assign(mesh.nodes.size(), 0);
  levels.inner_element.assign(elements, 0);
  for (int e = 0; e < elements; ++e)
    if (fine[e]) visit(e, [&](int u) { levels.fine_node[u] = 1; });
  for (int e = 0; e < elements; ++e) {
    bool reaches = false;
    visit(e, [&](int u) { reaches = reaches || levels.fine_node[u]; });
    levels.inner_element[e] = reaches;
  }
  for (int e = 0; e < elements; ++e)
    if (levels.inner_element[e]) visit(e, [&](int u) { levels.inner_node[u] = 1; });
  levels.fine_elements = static_cast<int>(std::count(fine.begin(), fine.end(), 1));
  levels.inner_elements =
      static_cast<int>(std::count(levels.inner_element.begin(), levels.inner_element.end(), 1));
  levels.fine_element = std::move(fine);
}

TimeLevels choose_time_levels(const NodalMesh& mesh, const SoilProfile& site, double stable_step) {
  const std::vector<double> estimate = element_step_estimates(mesh, site);
  const int elements = mesh.elements();
  const double smallest = *std::min_element(estimate.begin(), estimate.end());
  const double scale = stable_step / smallest;  // estimate -> step, by the stiffest element
  const double single_cost = elements / stable_step;
  TimeLevels best;
  best.step = stable_step;
  double best_cost = single_cost;
  // Candidate coarse steps a quarter octave apart: every element below one is fine.
  std::vector<char> fine(elements);
  for (double threshold = smallest * std::pow(2.0, 0.25);
       threshold < *std::max_element(estimate.begin(), estimate.end());
       threshold *= std::pow(2.0, 0.25)) {
    for (int e = 0; e < elements; ++e) fine[e] = estimate[e] < threshold;
    const double coarse_step = scale * threshold;
    const int ratio = static_cast<int>(std::ceil(coarse_step / stable_step * (1 - 1e-12)));
    if (ratio < 2) continue;
    TimeLevels candidate;
    mark_time_levels(mesh, fine, candidate);
    const double cost =
        (elements - candidate.fine_elements + double(ratio) * candidate.inner_elements) /
        coarse_step;
    if (cost < best_cost) {
      best = std::move(candidate);
      best.ratio = ratio, best.step = coarse_step, best_cost = cost;
    }
  }
  best.estimated_speedup = single_cost / best_cost;
  return best;
}

}  // namespace soil
