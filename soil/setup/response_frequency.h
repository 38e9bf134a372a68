#pragma once
// Where the ground's response to the run's loads has its energy: the frequency at which the
// site's given wave speeds hold with site.reference_frequency "loads". A damped ground is
// dispersive;
// a causal constant-Q model matches a site characterised at one frequency best near the
// frequencies the loads excite (docs/validation.md: against the hysteretic layered reference,
// a Ricker of 20 Hz arrives 3.1 ms early at 16 m with the speeds held at 7.07 Hz, 0.7 ms at
// 20 Hz, 0.2 ms at 25 Hz).
#include <vector>

#include "loads/load_history.h"
#include "setup/run_description.h"

namespace soil {

// The energy-weighted mean frequency of the loads' velocity-like spectrum, (2 pi f |F(f)|)^2
// over [1 Hz, f_max], F the change of the total vertical load from its start (the test pulse's
// load, or every case's summed), within the damping's band. 23.5 Hz for a 20 Hz Ricker.
double response_frequency(const RunDescription& run, const std::vector<LoadHistory>& loads);

// The hysteretic damping's band (site.damping_model "hysteretic"): where 98 % of the same
// spectrum's energy lies (1 % below, 1 % above; at least a factor 2 wide), and its weight per
// log f, f^3 (2 pi f |F|)^2: 11.1-42.8 Hz for a 20 Hz Ricker.
DampingBand loads_band(const RunDescription& run, const std::vector<LoadHistory>& loads);

}  // namespace soil
