#include "resolution.h"

#include <cmath>
#include <numbers>

#include "gll_basis.h"

namespace soil {

Resolution resolve(const RunDescription& run) {
  Resolution r{};
  r.shortest_wavelength = run.site.slowest_shear_speed() / run.max_frequency;
  const double wanted = run.elements_per_wavelength_given
                            ? r.shortest_wavelength / run.elements_per_wavelength
                            : run.order * r.shortest_wavelength / run.points_per_wavelength;
  r.element_size = run.element_size.value_or(wanted);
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

}  // namespace soil
