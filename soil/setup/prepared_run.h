#pragma once
// A soilfe run made ready from its description: the loads, the resolution the physics asks
// for, the layout and the mesh of the hemisphere, and the estimate of what it will cost.
#include <string>
#include <vector>

#include "loads/load_history.h"
#include "mesh/hemisphere_mesh.h"
#include "setup/domain_layout.h"
#include "setup/resolution.h"
#include "setup/run_description.h"
#include "setup/run_estimate.h"

namespace soil {

struct PreparedRun {
  RunDescription run;
  std::vector<LoadHistory> loads;  // one per load case; none for a test pulse
  Resolution resolution;
  DomainLayout layout;
  RunEstimate estimate;
  HexMesh mesh;  // empty when the estimate exceeded the bounds and only a check was asked
  // Where run.site's reference frequency came from (the site, the loads, the band's centre),
  // or the hysteretic damping's band (the site, the loads).
  std::string reference_frequency_source;
};

struct PrepareOptions {
  bool check_only = false;   // a run too large is estimated and reported, not built
  bool allow_large = false;  // build and run it all the same
  bool by_transfer = false;  // the receivers by transfer functions: estimated as such
};

// Throws std::invalid_argument for bad input, and for a run whose estimate exceeds the
// machine or the bounds (RunEstimate::excess) unless allowed or only checked.
PreparedRun prepare(const RunDescription& run, const PrepareOptions& options = {});

// Where load case i's outputs go under `out`: out itself for a single unnamed case.
std::string case_directory(const RunDescription& run, const std::string& out, std::size_t i);

}  // namespace soil
