#pragma once
// Where the hemisphere (or the box) goes and whether half of it will do: centred on the middle of
// the load path (or where the run file says), and cut at the vehicle's centre line when the loads
// are mirror images about it and every receiver lies on one side. Checks that the loads and the
// receivers lie inside the domain, naming the field, and warns of receivers beyond half the
// radius (where the border's echo grows past the few per cent measured within it).
#include <string>
#include <vector>

#include "loads/load_history.h"
#include "mesh/box_mesh.h"
#include "mesh/hemisphere_mesh.h"
#include "setup/resolution.h"
#include "setup/run_description.h"

namespace soil {

struct DomainLayout {
  DomainShape shape = DomainShape::hemisphere;
  MeshSpec mesh;              // a hemisphere's (its centre, size and interfaces also a box's)
  BoxSpec box;                // a box's
  std::string symmetry_note;  // why the full hemisphere is built, when symmetry was asked for
  std::vector<std::string> warnings;  // receivers where the border's echo is larger
  double absorbing_layer = 0;  // thickness of the border's perfectly matched layer [m] (0: none)
};

// The perfectly matched layer's default thickness (spectral elements): two elements (8 GLL
// intervals at order 4: 0.3 % echo measured, one element 1.4 %), at most a quarter of R.
inline double default_absorbing_layer(double radius, double element_size) {
  return element_size * 2 < radius / 4 ? element_size * 2 : radius / 4;
}

// `loads` are the run's load histories, one per case (none for a test pulse): one domain
// holds them all. Throws std::invalid_argument.
DomainLayout plan_domain(const RunDescription& run, const Resolution& resolution,
                         const std::vector<LoadHistory>& loads);

}  // namespace soil
