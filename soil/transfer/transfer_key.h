#pragma once
// What a set of transfer functions holds for: the site, its damping as fitted, the resolution,
// the mesh (its record and every node's position), the border and the receivers. A file whose
// key matches serves any load case on its road strip and within its window.
#include <string>

#include "mesh/nodal_mesh.h"
#include "setup/prepared_run.h"

namespace soil {

// FNV-1a 64-bit of those, as hexadecimal.
std::string transfer_key(const PreparedRun& p, const NodalMesh& mesh);

}  // namespace soil
