#include "resolution.h"

#include <cmath>
#include <numbers>

#include "gll_basis.h"

namespace soil {

Resolution resolve(const RunDescription& run) {
  Resolution r{};
  r.shortest_wavelength = run.site.slowest_shear_speed() / run.max_frequency;
  const double wanted = run.order == 1 || run.elements_per_wavelength_given
                            ? r.shortest_wavelength / run.elements_per_wavelength
                            : run.order * r.shortest_wavelength / run.points_per_wavelength;
  r.element_size = run.element_size.value_or(wanted);
  r.under_resolved = r.element_size > wanted * (1 + 1e-12);
  // Trilinear hexahedra with lumped mass: dt <= h / (c_p sqrt(3)), with a safety factor.
  // Spectral elements: the closest GLL nodes (x_1 - x_0 of the element) set it instead.
  const GllBasis basis = make_gll_basis(run.order);
  const double closest = run.order == 1 ? 1.0 : 0.5 * (basis.points[1] - basis.points[0]);
  r.explicit_stable_step =
      0.9 * closest * r.element_size / (run.site.fastest_pressure_speed() * std::sqrt(3.0));
  r.implicit_step = 1.0 / (20.0 * run.max_frequency);
  r.time_step = run.time_step.value_or(
      run.scheme == Scheme::explicit_central ? r.explicit_stable_step : r.implicit_step);
  return r;
}

}  // namespace soil
