#pragma once
// What the physics asks of the mesh and the time step, before anything is built: the element
// size from the shortest wavelength and an estimate of the explicit scheme's stable step.
#include <vector>

#include "setup/run_description.h"

namespace soil {

struct Resolution {
  double element_size;          // [m]
  double shortest_wavelength;   // c_s,min / f_max [m]
  bool under_resolved;          // fewer elements per wavelength than asked (a given size)
  double explicit_stable_step;  // [s], Courant limit of cubes of the closest GLL spacing
  double time_step;             // the one the run uses (until the mesh is built)
  // Cells 2^L element_size below the L-th of these depths [m] (none: one size).
  std::vector<double> coarsening_depths;
};

// The slowest shear speed at or below `depth` [m/s].
double slowest_shear_speed_below(const SoilProfile& site, double depth);

// The element size that resolves shear speed c as the run asks [m].
double wanted_element_size(const RunDescription& run, double shear_speed);

Resolution resolve(const RunDescription& run);

// Whether the cells of coarser level `level` (1, 2, ...), from `depth` down, resolve the ground
// there with fewer points than asked (a depth given where it is too slow for them).
bool coarse_level_under_resolved(const RunDescription& run, const Resolution& r, int level,
                                 double depth);

}  // namespace soil
