#pragma once
// The one command line of every vehicle solver (<name>-sim): parameters, statics, modes,
// and time integration to a CSV time history. See `<name>-sim --help`.
#include "vehicle_model.h"

namespace bumpwave {

int run_vehicle_cli(int argc, char** argv, const VehicleDescription& vehicle);

}  // namespace bumpwave
