#pragma once
// soilfe's record of a run (run_record.json beside its results): what was computed, on what,
// and how, as data: the version, the run file, each load file's checksum, the site, the
// damping as fitted, the resolution and its levels, the mesh and its size, the border, the time
// steps, the static solve, the processes and the timings. The report, the study and the driver
// read this, never soilfe's log text (docs/soil-run-format.md).
#include <nlohmann/json.hpp>

#include "setup/prepared_run.h"
#include "simulation/simulation.h"

namespace soil {

nlohmann::json run_record(const PreparedRun& prepared, const SimulationSummary& summary);

}  // namespace soil
