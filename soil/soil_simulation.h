#pragma once
// One soilfe run from its description: the loads, the resolution the physics asks for, the
// layout and mesh of the hemisphere (prepare), a report of all of it, and the time stepping
// with its receivers (simulate). soilfe's main is a thin shell around these.
#include <optional>
#include <string>
#include <vector>

#include "domain_layout.h"
#include "hemisphere_mesh.h"
#include "load_history.h"
#include "receivers.h"
#include "resolution.h"
#include "run_description.h"
#include "run_estimate.h"

namespace soil {

struct PreparedRun {
  RunDescription run;
  std::vector<LoadHistory> loads;  // one per load case; none for a test pulse
  Resolution resolution;
  DomainLayout layout;
  RunEstimate estimate;
  HemisphereMesh mesh;  // empty when the estimate exceeded the bounds and only a check was asked
};

struct PrepareOptions {
  bool check_only = false;   // a run too large is estimated and reported, not built
  bool allow_large = false;  // build and run it all the same
};

// Throws std::invalid_argument for bad input, and for a run whose estimate exceeds the
// machine or the bounds (RunEstimate::excess) unless allowed or only checked.
PreparedRun prepare(const RunDescription& run, const PrepareOptions& options = {});

// Where load case i's outputs go under `out`: out itself for a single unnamed case.
std::string case_directory(const RunDescription& run, const std::string& out, std::size_t i);
void print_report(const PreparedRun& prepared);

struct SimulationOptions {
  bool progress = true;           // a progress line on stderr
  double output_interval = 1e-3;  // receiver samples [s], at least one step
  std::string output_directory;   // where snapshots go, if the run asks for them
  bool limit_band = true;         // receivers low-passed at f_max (Receivers::limit_band)
};

struct SimulationSummary {
  long steps = 0;
  double time_step = 0, seconds_setup = 0, seconds_stepping = 0;
  int dofs = 0;
};

// Steps the prepared run's load cases together and returns their receivers, one per case
// (write them with Receivers::write).
std::vector<Receivers> simulate(const PreparedRun& prepared, const SimulationOptions& options,
                                SimulationSummary* summary = nullptr);

double peak_memory_mb();  // of this process so far

}  // namespace soil
