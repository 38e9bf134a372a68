#include "setup/run_estimate.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace soil {
namespace {

double physical_memory_mb() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(sysconf(_SC_PAGE_SIZE)) / 1e6;
}

constexpr double max_steps = 2e7;  // a day of stepping on the reference mesh

}  // namespace

// Measured on the reference case: spectral elements step at 0.47 of the cubes' limit, with
// about 22 ns per DOF and step on two cores (15 without the absorbing layer); per GLL point 14
// numbers (geometry, memory variables' weights) and, in the layer (about half the points), 24
// single-precision memory variables per case; per DOF and case 15 (state, forces, memory).
RunEstimate estimate_run(const RunDescription& run, const Resolution& resolution,
                         const DomainLayout& layout) {
  RunEstimate e;
  e.hexahedra = hemisphere_element_count(layout.mesh);
  const double p = run.order, cases = run.load_cases.size() + (run.pulse ? 1 : 0);
  const double nodes = 1.05 * e.hexahedra * p * p * p;
  e.dofs = static_cast<long>(3 * nodes);
  const double points = e.hexahedra * (p + 1) * (p + 1) * (p + 1);
  const bool layer = layout.absorbing_layer > 0;
  e.steps = std::ceil(run.duration / (0.47 * resolution.explicit_stable_step));
  e.memory_mb = 2.5 * ((14 + (layer ? 6 * cases : 0)) * points + 15 * e.dofs * cases) * 8 / 1e6 +
                30;  // + solvers, mesh
  e.stepping_seconds = e.steps * e.dofs * cases * (layer ? 22e-9 : 15e-9);
  const double available = 0.8 * physical_memory_mb();
  if (e.memory_mb > available)
    e.excess = fmt::format("about {:.0f} MB of memory, more than 80 % of this machine's {:.0f} MB",
                           e.memory_mb, available / 0.8);
  else if (e.steps > max_steps)
    e.excess = fmt::format("{:.3g} time steps, more than {:.0e}", e.steps, max_steps);
  return e;
}

}  // namespace soil
