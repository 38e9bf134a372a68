#include "setup/resolution.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/gll_basis.h"

namespace soil {

double slowest_shear_speed_below(const SoilProfile& site, double depth) {
  double slowest = site.half_space().shear_wave_speed, top = 0;
  for (const Layer& l : site.layers()) {
    if (top + l.thickness > depth) slowest = std::min(slowest, l.material.shear_wave_speed);
    top += l.thickness;
  }
  return slowest;
}

namespace {

// Level by level, the shallowest interface below which cells of 2^L the size resolve the
// ground, a wavelength of the slowest ground above it deeper (the slow layer's surface waves
// reach into the faster ground with their own short wavelength, decaying within about one),
// and each level at least a cell of the level above below the last.
std::vector<double> automatic_coarsening(const RunDescription& run, double element_size) {
  std::vector<double> depths;
  const std::vector<double> interfaces = run.site.interface_depths();
  for (int level = 1; level <= 4; ++level) {
    double found = 0;
    for (double depth : interfaces) {
      const double below = wanted_element_size(run, slowest_shear_speed_below(run.site, depth));
      if (below < (1 << level) * element_size * (1 - 1e-12)) continue;
      double above = run.site.half_space().shear_wave_speed, top = 0;
      for (const Layer& l : run.site.layers())
        if (top < depth) above = std::min(above, l.material.shear_wave_speed), top += l.thickness;
      found = depth + above / run.max_frequency;
      break;
    }
    if (found == 0) break;
    if (!depths.empty())  // a cell of the level above between the two sheets
      found = std::max(found, depths.back() + (1 << (level - 1)) * element_size);
    depths.push_back(found);
  }
  return depths;
}

}  // namespace

double wanted_element_size(const RunDescription& run, double shear_speed) {
  const double wavelength = shear_speed / run.max_frequency;
  return run.elements_per_wavelength_given ? wavelength / run.elements_per_wavelength
                                           : run.order * wavelength / run.points_per_wavelength;
}

Resolution resolve(const RunDescription& run) {
  Resolution r{};
  r.shortest_wavelength = run.site.slowest_shear_speed() / run.max_frequency;
  const double wanted = wanted_element_size(run, run.site.slowest_shear_speed());
  r.element_size = run.element_size.value_or(wanted);
  r.coarsening_depths = run.coarsening_depths.value_or(automatic_coarsening(run, r.element_size));
  r.under_resolved = r.element_size > wanted * (1 + 1e-12);
  // As for cubes of the closest GLL nodes' spacing (x_1 - x_0 of the element): dt <= h /
  // (c_p sqrt(3)), with a safety factor (the mesh's own limit comes once it is built).
  const GllBasis basis = make_gll_basis(run.order);
  const double closest = 0.5 * (basis.points[1] - basis.points[0]);
  r.explicit_stable_step =
      0.9 * closest * r.element_size / (run.site.fastest_pressure_speed() * std::sqrt(3.0));
  r.time_step = run.time_step.value_or(r.explicit_stable_step);
  return r;
}

bool coarse_level_under_resolved(const RunDescription& run, const Resolution& r, int level,
                                 double depth) {
  return (1 << level) * r.element_size >
         wanted_element_size(run, slowest_shear_speed_below(run.site, depth)) * (1 + 1e-12);
}

}  // namespace soil
