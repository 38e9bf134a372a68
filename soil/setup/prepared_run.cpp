#include "setup/prepared_run.h"

#include <fmt/format.h>

#include <stdexcept>

#include "io/interruption.h"
#include "setup/response_frequency.h"

namespace soil {

std::string case_directory(const RunDescription& run, const std::string& out, std::size_t i) {
  const std::string name = i < run.load_cases.size() ? run.load_cases[i].name : "";
  return name.empty() ? out : out + "/" + name;
}

PreparedRun prepare(const RunDescription& run, const PrepareOptions& options) {
  PreparedRun p{run, {}, resolve(run), {}, {}, {}};
  for (const LoadCase& c : run.load_cases) {
    p.loads.push_back(read_load_history(c.file));
    p.loads.back().check_covers(run.duration, c.file);
  }
  // The given speeds hold where the loads' response has its energy, unless the site says.
  p.reference_frequency_given = run.site.reference_frequency().has_value();
  if (!p.reference_frequency_given)
    p.run.site.set_reference_frequency(response_frequency(p.run, p.loads));
  p.layout = plan_domain(run, p.resolution, p.loads);
  p.estimate = estimate_run(run, p.resolution, p.layout);
  if (!p.estimate.excess.empty() && !options.allow_large) {
    if (options.check_only) return p;
    throw std::invalid_argument(fmt::format(
        "{}: the run would need {} ({} hexahedra, {} DOFs, {:.3g} steps, about {:.0f} s of "
        "stepping): lower resolution.fmax, domain.radius or time.duration, or run it all the same "
        "with --allow-large",
        run.file, p.estimate.excess, p.estimate.hexahedra, p.estimate.dofs, p.estimate.steps,
        p.estimate.stepping_seconds));
  }
  bumpwave::stop_if_interrupted("the run's estimate");
  p.mesh = make_hemisphere_mesh(p.layout.mesh);
  bumpwave::stop_if_interrupted("the mesh's construction");
  if (p.layout.absorbing_layer > 0)
    move_outer_cells_last(p.mesh, p.mesh.radius - p.layout.absorbing_layer);
  return p;
}

}  // namespace soil
