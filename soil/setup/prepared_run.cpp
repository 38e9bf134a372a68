#include "setup/prepared_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/interruption.h"
#include "setup/response_frequency.h"

namespace soil {

std::string case_directory(const RunDescription& run, const std::string& out, std::size_t i) {
  const std::string name = i < run.load_cases.size() ? run.load_cases[i].name : "";
  return name.empty() ? out : out + "/" + name;
}

PreparedRun prepare(const RunDescription& run, const PrepareOptions& options) {
  PreparedRun p{run, {}, resolve(run), {}, {}, {}, {}};
  for (std::size_t i = 0; i < run.load_cases.size(); ++i) {
    p.loads.push_back(read_load_history(run.load_cases[i].file));
    p.loads.back().check_covers(run.case_duration(i), run.load_cases[i].file);
  }
  p.layout = plan_domain(run, p.resolution, p.loads);
  p.estimate = estimate_run(run, p.resolution, p.layout, options.by_transfer);
  if (!p.estimate.excess.empty() && !options.allow_large) {
    if (options.check_only) return p;
    throw std::invalid_argument(fmt::format(
        "{}: the run would need {} ({} hexahedra, {} DOFs, {:.3g} steps, about {:.0f} s of "
        "stepping): lower resolution.fmax, domain.radius or time.duration, or run it all the same "
        "with --allow-large",
        run.file, p.estimate.excess, p.estimate.hexahedra, p.estimate.dofs, p.estimate.steps,
        p.estimate.stepping_seconds));
  }
  // Where the given speeds hold: as the site says, where the loads' response has its energy
  // (asked for with "loads"), or the damping band's centre.
  if (run.site.damping_model() == DampingModel::hysteretic) {
    if (run.damping_band) {
      p.run.site.set_damping_band({(*run.damping_band)[0], (*run.damping_band)[1], {}, {}});
      p.reference_frequency_source = "site.damping_band";
    } else {
      p.run.site.set_damping_band(loads_band(p.run, p.loads));
      p.reference_frequency_source = "the band of the loads' energy";
    }
  } else if (run.reference_frequency_from_loads) {
    p.run.site.set_reference_frequency(response_frequency(p.run, p.loads));
    p.reference_frequency_source = "where the loads' response has its energy";
  } else if (run.site.reference_frequency()) {
    p.reference_frequency_source = "site.reference_frequency";
  } else {
    p.run.site.set_reference_frequency(std::sqrt(std::max(run.max_frequency, 2.0)));
    p.reference_frequency_source = "the damping band's centre";
  }
  bumpwave::stop_if_interrupted("the run's estimate");
  if (p.layout.shape == DomainShape::box) {
    p.mesh = make_box_mesh(p.layout.box);
    if (p.run.site.dipping()) p.run.site.set_level_off(box_level_off(p.layout.box));
    bumpwave::stop_if_interrupted("the mesh's construction");
    const Eigen::Vector3d inner =
        p.mesh.extent - Eigen::Vector3d::Constant(p.layout.absorbing_layer);
    const Eigen::Vector3d c = p.mesh.centre;
    if (p.layout.absorbing_layer > 0)
      move_cells_last(p.mesh, [&](const Eigen::Vector3d& v) {
        return std::abs(v.x() - c.x()) > inner.x() || std::abs(v.y() - c.y()) > inner.y() ||
               -v.z() > inner.z();
      });
    return p;
  }
  p.mesh = make_hemisphere_mesh(p.layout.mesh);
  bumpwave::stop_if_interrupted("the mesh's construction");
  if (p.layout.absorbing_layer > 0)
    move_outer_cells_last(p.mesh, p.mesh.radius - p.layout.absorbing_layer);
  return p;
}

}  // namespace soil
