#pragma once
// Local time stepping's two levels. A thin stiff layer (asphalt under the road) or a stiff
// feature (a concrete barrier, a foundation) would set the step of the whole model; instead its
// elements take `ratio` substeps per step of the rest (stepping/local_time_stepper.h). The
// fine unknowns are those the fine elements reach; the elements that reach any of them (the
// fine ones and a seam of coarse ones) are evaluated at every substep.
#include <vector>

#include "mesh/nodal_mesh.h"
#include "setup/soil_profile.h"

namespace soil {

struct TimeLevels {
  int ratio = 1;                    // substeps per step (1: one level, plain central differences)
  double step = 0;                  // the coarse step [s]; the fine one is step / ratio
  std::vector<char> fine_element;   // per element: steps at the fine rate
  std::vector<char> inner_element;  // per element: reaches a fine unknown (evaluated each substep)
  std::vector<char> fine_node;      // per node: a fine unknown (never a hanging node)
  std::vector<char> inner_node;     // per node: an unknown the inner elements reach
  int fine_elements = 0, inner_elements = 0;
  double estimated_speedup = 1;  // element evaluations per simulated second, one level / two

  bool active() const { return ratio > 1; }
};

// Per element, the step its own cells and material allow, up to a common factor: the closest
// GLL spacing seen by the fastest wave, min over points of 1 / (c_p |1/h|).
std::vector<double> element_step_estimates(const NodalMesh& mesh, const SoilProfile& site);

// The two levels that evaluate the fewest elements per simulated second, given the whole
// model's stable step (that of its stiffest elements). One level when nothing is gained.
TimeLevels choose_time_levels(const NodalMesh& mesh, const SoilProfile& site, double stable_step);

// The element and node sets of `fine` (per element) on this mesh.
void mark_time_levels(const NodalMesh& mesh, std::vector<char> fine, TimeLevels& levels);

}  // namespace soil
