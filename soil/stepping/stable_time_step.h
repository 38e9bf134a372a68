#pragma once
// The largest stable step of central differences on the ground model.
#include "stepping/ground_model.h"

namespace soil {

// The explicit step: 0.85 * 2 / w_max, w_max of M^-1 (K_U + springs) by power iteration.
double stable_time_step(const GroundModel& model);

}  // namespace soil
