#pragma once
// The road's strip: the surface nodes the tyres' patches can load, those of every surface face
// that meets a tyre's lateral band along the load path (a patch's half-length and a margin
// beyond). A transfer run records the ground's response there (transfer_run.h); any load case
// whose patches stay on it is then a sum over these nodes (transfer_receivers.h).
#include <vector>

#include "loads/load_history.h"
#include "mesh/nodal_mesh.h"

namespace soil {

// The strip's nodes, ascending, of the loads' footprint, load case i's up to t_end[i].
std::vector<int> road_strip_nodes(const NodalMesh& mesh, const std::vector<LoadHistory>& loads,
                                  const std::vector<double>& t_end);

}  // namespace soil
