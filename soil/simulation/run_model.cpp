#include "simulation/run_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "operator/element_kernel.h"
#include "parallel/element_partition.h"
#include "parallel/parallel.h"
#include "stepping/implicit_elements.h"
#include "stepping/local_time_stepper.h"
#include "stepping/stable_time_step.h"

namespace soil {

std::unique_ptr<GroundModel> whole_model(const PreparedRun& p, const PerfectlyMatchedLayer& layer) {
  return std::make_unique<GroundModel>(make_nodal_mesh(p.mesh, p.run.order), p.run.site,
                                       p.run.max_frequency, std::vector<int>{}, 0, layer);
}

namespace {

// The elements that read or write an unknown of the implicit system: at their nodes, or at
// the masters of their hanging nodes.
std::vector<char> elements_reaching(const NodalMesh& mesh, const ImplicitSystem& implicit) {
  std::vector<char> unknown(mesh.nodes.size(), 0), reaches(mesh.elements(), 0);
  for (int node : implicit.nodes()) unknown[node] = 1;
  std::vector<const HangingNode*> hanging(mesh.nodes.size(), nullptr);
  for (const HangingNode& h : mesh.hanging) hanging[h.node] = &h;
  const int q = mesh.nodes_per_element();
  for (int e = 0; e < mesh.elements(); ++e)
    for (int i = 0; i < q && !reaches[e]; ++i) {
      const int node = mesh.element_nodes[std::size_t(e) * q + i];
      reaches[e] = unknown[node];
      if (hanging[node])
        for (int m : hanging[node]->masters) reaches[e] |= unknown[m];
    }
  return reaches;
}

// Seconds of one `work()` (after one to warm up, the mean of three).
template <class Work>
double seconds_of(Work&& work) {
  using clock = std::chrono::steady_clock;
  work();
  const auto start = clock::now();
  for (int i = 0; i < 3; ++i) work();
  return std::chrono::duration<double>(clock::now() - start).count() / 3;
}

// The implicit solve's cost in element evaluations of the explicit step, by one process alone
// and by every process at once (they then share the memory's bandwidth: a factor larger than
// the cache is read from memory by each), timed against a stiffness product, taken as half of
// a step's work per element. The root's figures (the slowest process's at once), on all.
struct SolveCost {
  double alone = 0, at_once = 0;
};
SolveCost solve_in_elements(const GroundModel& whole, const ImplicitSystem& implicit) {
  const Processes processes = world();
  Eigen::MatrixXd b = Eigen::MatrixXd::Ones(implicit.size(), 1);
  wait_for_all();
  const double at_once = max_over_processes(seconds_of([&] { implicit.solve(b); }));
  double alone = 0, product = 0;
  if (processes.root()) {
    CaseMatrix x = CaseMatrix::Zero(whole.dofs(), 1), y;
    alone = seconds_of([&] { implicit.solve(b); });
    product = seconds_of([&] { whole.internal_forces(x, nullptr, y); });
  }
  const double per_element =
      2 * max_over_processes(product) / static_cast<double>(whole.mesh().elements());
  return {max_over_processes(alone) / per_element, at_once / per_element};
}

}  // namespace

std::unique_ptr<GroundModel> process_part(const PreparedRun& p, const PerfectlyMatchedLayer& layer,
                                          const GroundModel* whole,
                                          const ImplicitSystem* implicit) {
  const Processes processes = world();
  if (processes.size == 1) return nullptr;
  using Solve = RunDescription::ImplicitSolve;
  std::vector<char> together;
  SolveCost cost;
  if (whole && implicit && p.run.implicit_solve != Solve::every_process) {
    together = elements_reaching(whole->mesh(), *implicit);
    cost = solve_in_elements(*whole, *implicit);
  }
  // One process asked for: the plain partition's estimate never preferred.
  const double plain = p.run.implicit_solve == Solve::one_process
                           ? std::numeric_limits<double>::infinity()
                           : cost.at_once;
  const std::vector<int> owner =
      partition_elements(p.mesh, processes.size, kernel_lanes, together, cost.alone, plain);
  if (whole && implicit && together.empty() && processes.root()) {
    fmt::print(
        "implicit elements: their system solved by every process alike (as "
        "time.implicit_solve asks)\n");
    std::fflush(stdout);
  }
  if (!together.empty() && processes.root()) {
    std::vector<int> solvers;
    for (std::size_t e = 0; e < together.size(); ++e)
      if (together[e] && std::find(solvers.begin(), solvers.end(), owner[e]) == solvers.end())
        solvers.push_back(owner[e]);
    const std::string how = fmt::format(
        "the solve about {:.0f} element evaluations by one process alone, {:.0f} by each with "
        "all at once{}",
        cost.alone, cost.at_once,
        p.run.implicit_solve == Solve::one_process ? "; one process as time.implicit_solve asks"
                                                   : "");
    if (solvers.size() == 1)
      fmt::print(
          "implicit elements: their system solved by process {} alone, its part the "
          "lighter by the solve ({})\n",
          solvers[0], how);
    else
      fmt::print("implicit elements: their system solved by every process alike ({})\n", how);
    std::fflush(stdout);
  }
  return std::make_unique<GroundModel>(make_nodal_mesh(p.mesh, p.run.order), p.run.site,
                                       p.run.max_frequency, owner, processes.rank, layer);
}

std::optional<double> symmetry_plane(const PreparedRun& p) {
  return p.layout.mesh.half ? std::optional<double>(p.mesh.centre.y()) : std::nullopt;
}

PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p) {
  return absorbing_layer(p, p.run.site.fastest_pressure_speed());
}

PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p, double fastest_speed) {
  const double thickness = p.layout.absorbing_layer;
  if (thickness <= 0) return {};
  if (p.mesh.shape == DomainShape::box)
    return PerfectlyMatchedLayer::design_box(p.mesh.centre, p.mesh.extent, thickness, fastest_speed,
                                             p.run.layer_reflection);
  return PerfectlyMatchedLayer::design(p.mesh.centre, p.mesh.radius, thickness, fastest_speed,
                                       p.run.layer_reflection);
}

namespace {

constexpr double coarse_step_margin = 0.6;

}  // namespace

TimeLevels time_levels(const GroundModel& whole, const RunDescription& run, double limit) {
  // Only when asked: where features are, under the truck's loads a concrete slab's run diverged
  // at 0.25 s even with the coarse step's margin (a pulse's had not); the implicit elements
  // are stable by construction and, measured, cheaper on the paved site.
  if (run.stiff_elements != RunDescription::StiffElements::substeps) return {};
  TimeLevels levels = choose_time_levels(whole.mesh(), run.site, limit);
  if (!levels.active()) return {};
  // The coarse step as the coarse part of the operator and the cells' estimate allow it, with
  // a margin: at that step a slab's run (0.4 m of concrete at the surface) grew without bound
  // after 0.2 s, at 0.6 of it stayed bounded and decayed (measured; Diaz & Grote note that the
  // scheme's own limit lies below the coarse part's). A time.step given caps it as it is.
  const double coarse =
      std::min(coarse_step_margin * std::min(levels.step, coarse_stable_step(whole, levels)),
               run.time_step.value_or(INFINITY));
  const int elements = whole.mesh().elements();
  levels.ratio = static_cast<int>(std::ceil(coarse / limit * (1 - 1e-12)));
  levels.step = coarse;
  if (levels.ratio < 2) return {};
  levels.estimated_speedup =
      (elements / limit) /
      ((elements - levels.fine_elements + double(levels.ratio) * levels.inner_elements) / coarse);
  return levels;
}

ImplicitChoice implicit_elements(const GroundModel& whole, const RunDescription& run,
                                 double limit) {
  using Stiff = RunDescription::StiffElements;
  const bool asked = run.stiff_elements == Stiff::implicit;
  if (run.stiff_elements && !asked) return {};
  if (run.time_step && !asked) return {};  // a step given is the run's, for all elements
  if (run.time_step && *run.time_step <= limit) return {};  // nothing is too stiff for it
  ImplicitChoice choice =
      run.time_step ? implicit_elements_below(whole.mesh(), run.site, limit, *run.time_step)
                    : choose_implicit_elements(whole.mesh(), run.site, limit, run.max_frequency);
  if (!choice.active()) return {};
  // The estimate's step, made exact by the explicit part's own power iteration.
  const double estimated = choice.step;
  // (A step given is taken as it is, else at most 1/40 of f_max's period: implicit_elements.h.)
  choice.step = std::min(implicit_explicit_stable_step(whole, choice.element),
                         run.time_step.value_or(1 / (40 * run.max_frequency)));
  choice.estimated_speedup *= choice.step / estimated;
  if (!asked && choice.estimated_speedup < 1.25) return {};
  return choice;
}

void fit_layer_to_stretched_elements(const PreparedRun& p, const ImplicitChoice& choice,
                                     const TimeLevels& levels, PerfectlyMatchedLayer& layer,
                                     std::unique_ptr<GroundModel>& whole) {
  const std::vector<char>* plain = choice.active()   ? &choice.element
                                   : levels.active() ? &levels.fine_element
                                                     : nullptr;
  if (!plain || !layer.active()) return;
  // Its damping for the fastest wave it stretches: designed for the stiff elements' (the
  // asphalt's c_p, five times the ground's), its node terms would outrun the explicit step,
  // and its frequency shift (d0 / 6 at least) would rise above the band.
  const NodalMesh& mesh = whole->mesh();
  double fastest = 0;
  for (int e = 0; e < mesh.elements(); ++e)
    if (!(*plain)[e]) {
      const Eigen::Vector3d c = mesh.position(e, Eigen::Vector3d::Zero());
      fastest = std::max(fastest, p.run.site.at(c.x(), c.y(), -c.z()).pressure_wave_speed);
    }
  layer = absorbing_layer(p, fastest);
  // (The substeps leave their elements plain by themselves: local_time_stepper.cpp.)
  if (choice.active()) layer.plain_elements = choice.element;
  whole = whole_model(p, layer);
}

std::optional<ImplicitSystem> implicit_system(const GroundModel& whole,
                                              const ImplicitChoice& choice, double dt,
                                              double limit) {
  if (!choice.active()) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  std::optional<ImplicitSystem> system(std::in_place, whole, choice.element, dt);
  if (world().root()) {
    fmt::print(
        "implicit elements: {} of {} elements (their own step {:.3g} s) by the trapezoidal "
        "rule at the step of the others; {} unknowns, factor {:.1f} M entries ({:.1f} s); "
        "estimated {:.1f}x faster\n",
        choice.elements, whole.mesh().elements(), limit, system->size(),
        system->factor_nonzeros() / 1e6,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
        choice.estimated_speedup);
    std::fflush(stdout);
  }
  return system;
}

}  // namespace soil
