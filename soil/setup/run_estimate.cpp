#include "setup/run_estimate.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <numbers>

namespace soil {
namespace {

double physical_memory_mb() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(sysconf(_SC_PAGE_SIZE)) / 1e6;
}

// Beyond this many cells (by the domain's volume) counting them would itself take long, and
// no machine here holds them: the volume's figure is the estimate.
constexpr double max_counted_cells = 2e7;

// The hexahedra of the hemisphere, roughly: its volume over the core's cell (the shell's are
// larger, so this bounds the count from above).
double cells_by_volume(const MeshSpec& mesh) {
  const double volume = 2.0 / 3.0 * std::numbers::pi * std::pow(mesh.radius, 3);
  return (mesh.half ? 0.5 : 1.0) * volume / std::pow(mesh.element_size, 3);
}

// The box's: its volume over the surface's cell.
double cells_by_volume(const BoxSpec& box) {
  const double volume = 2 * box.half_length * (box.half ? 1 : 2) * box.half_width * box.depth;
  return volume / std::pow(box.element_size, 3);
}

}  // namespace

// Measured on the reference case: spectral elements step at 0.47 of the cubes' limit, with
// about 22 ns per DOF and step on two cores (15 without the absorbing layer); per GLL point 14
// numbers (geometry, memory variables' weights) and, in the layer (about half the points), 24
// single-precision memory variables per case; per DOF and case 15 (state, forces, memory).
RunEstimate estimate_run(const RunDescription& run, const Resolution& resolution,
                         const DomainLayout& layout, bool by_transfer) {
  RunEstimate e;
  const bool box = layout.shape == DomainShape::box;
  const double rough = box ? cells_by_volume(layout.box) : cells_by_volume(layout.mesh);
  e.hexahedra = rough > max_counted_cells ? static_cast<long>(std::min(rough, 9e18))
                : box                     ? box_element_count(layout.box)
                                          : hemisphere_element_count(layout.mesh);
  const double p = run.order,
               cases = by_transfer ? 1.0 : run.load_cases.size() + (run.pulse ? 1 : 0);
  const double nodes = 1.05 * e.hexahedra * p * p * p;
  e.dofs = static_cast<long>(3 * nodes);
  const double points = e.hexahedra * (p + 1) * (p + 1) * (p + 1);
  const bool layer = layout.absorbing_layer > 0;
  // The step the run will take: the mesh's stable one, or a smaller one the run file gives.
  // A box's thinnest cell (a feature's slab, a thin layer, the halved cells) sets its step:
  // measured 1.25-1.32 of the cubes' limit for its thinnest cell (the two-layer site, the open
  // trench), the hemisphere's O-grid 0.47 of its element size's.
  const double thinness =
      box ? 1.2 * std::min(1.0, box_thinnest_cell(layout.box) / resolution.element_size) : 0.47;
  const double step = std::min(thinness * resolution.explicit_stable_step,
                               run.time_step.value_or(resolution.explicit_stable_step));
  e.steps = std::ceil(run.duration / step);
  e.memory_mb = 2.5 * ((14 + (layer ? 6 * cases : 0)) * points + 15 * e.dofs * cases) * 8 / 1e6 +
                30;  // + solvers, mesh
  e.stepping_seconds = e.steps * e.dofs * cases * (layer ? 22e-9 : 15e-9);
  if (by_transfer)
    e.stepping_seconds *=
        3.0 * static_cast<double>(run.receivers.size()) * std::min(1.0, 1.0 / run.duration);
  const double available = 0.8 * physical_memory_mb();
  if (e.memory_mb > available)
    e.excess = fmt::format("about {:.0f} MB of memory, more than 80 % of this machine's {:.0f} MB",
                           e.memory_mb, available / 0.8);
  else if (e.steps > max_run_steps)
    e.excess = fmt::format("{:.3g} time steps, more than {:.0e}", e.steps, max_run_steps);
  return e;
}

}  // namespace soil
