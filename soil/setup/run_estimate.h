#pragma once
// What a run will cost, from its description alone (nothing built): hexahedra, DOFs, steps,
// memory and stepping time, and whether that fits this machine and sane bounds. soilfe
// refuses a run that does not, before building anything, unless told to go ahead.
#include <string>

#include "setup/domain_layout.h"
#include "setup/resolution.h"
#include "setup/run_description.h"

namespace soil {

// The most time steps soilfe takes unless told to go ahead (a day on the reference mesh).
inline constexpr double max_run_steps = 2e7;

struct RunEstimate {
  long hexahedra = 0;
  long dofs = 0;
  double steps = 0;
  double memory_mb = 0;         // peak, roughly
  double stepping_seconds = 0;  // on two cores
  std::string excess;           // empty when the run fits; else what exceeds which bound
};

// `by_transfer`: the run's receivers by the ground's transfer functions (soilfe --transfer):
// one field stepped at a time (3 impulses per receiver, each assumed to die away within 1 s;
// the reference site's take 0.5-0.75 s), whatever the number of load cases.
RunEstimate estimate_run(const RunDescription& run, const Resolution& resolution,
                         const DomainLayout& layout, bool by_transfer = false);

}  // namespace soil
