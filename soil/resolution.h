#pragma once
// What the physics asks of the mesh and the time step, before anything is built: the element
// size from the shortest wavelength and an estimate of the explicit scheme's stable step.
#include "run_description.h"

namespace soil {

struct Resolution {
  double element_size;          // [m]
  double shortest_wavelength;   // c_s,min / f_max [m]
  bool under_resolved;          // fewer elements per wavelength than asked (a given size)
  double explicit_stable_step;  // [s], Courant limit of cubes of the closest GLL spacing
  double time_step;             // the one the run uses (until the mesh is built)
};

Resolution resolve(const RunDescription& run);

}  // namespace soil
