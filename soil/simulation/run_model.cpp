#include "simulation/run_model.h"

#include <cmath>

#include "operator/element_kernel.h"
#include "parallel/element_partition.h"
#include "parallel/parallel.h"
#include "stepping/local_time_stepper.h"
#include "stepping/stable_time_step.h"

namespace soil {

std::unique_ptr<GroundModel> whole_model(const PreparedRun& p, const PerfectlyMatchedLayer& layer) {
  return std::make_unique<GroundModel>(make_nodal_mesh(p.mesh, p.run.order), p.run.site,
                                       p.run.max_frequency, std::vector<int>{}, 0, layer);
}

std::unique_ptr<GroundModel> process_part(const PreparedRun& p,
                                          const PerfectlyMatchedLayer& layer) {
  const Processes processes = world();
  if (processes.size == 1) return nullptr;
  return std::make_unique<GroundModel>(
      make_nodal_mesh(p.mesh, p.run.order), p.run.site, p.run.max_frequency,
      partition_elements(p.mesh, processes.size, kernel_lanes), processes.rank, layer);
}

std::optional<double> symmetry_plane(const PreparedRun& p) {
  return p.layout.mesh.half ? std::optional<double>(p.mesh.centre.y()) : std::nullopt;
}

PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p) {
  const double thickness = p.layout.absorbing_layer;
  if (thickness <= 0) return {};
  if (p.mesh.shape == DomainShape::box)
    return PerfectlyMatchedLayer::design_box(p.mesh.centre, p.mesh.extent, thickness,
                                             p.run.site.fastest_pressure_speed(),
                                             p.run.layer_reflection);
  return PerfectlyMatchedLayer::design(p.mesh.centre, p.mesh.radius, thickness,
                                       p.run.site.fastest_pressure_speed(), p.run.layer_reflection);
}

namespace {

constexpr double coarse_step_margin = 0.6;

}  // namespace

TimeLevels time_levels(const GroundModel& whole, const RunDescription& run, double limit) {
  if ((run.time_step && run.local_steps != true) || run.local_steps == false) return {};
  // Where features are, only when asked: under the truck's loads a concrete slab's run diverged
  // at 0.25 s even with the coarse step's margin (a pulse's had not); layers alone have held.
  if (!run.local_steps && !run.site.features().empty()) return {};
  TimeLevels levels = choose_time_levels(whole.mesh(), run.site, limit);
  if (!levels.active() || (!run.local_steps && levels.estimated_speedup < 2)) return {};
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
  if (!run.local_steps && levels.estimated_speedup < 2) return {};
  return levels;
}

}  // namespace soil
