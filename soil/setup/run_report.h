#pragma once
// soilfe's account of a prepared run on standard output: the loads, the site, the damping,
// the resolution, the mesh, its border and the estimate.
#include "setup/prepared_run.h"

namespace soil {

void print_report(const PreparedRun& prepared);

}  // namespace soil
