// main() of every <name>-sim. The vehicle's sources define bumpwave::vehicles::MODEL(),
// whose name the build passes as BUMPWAVE_VEHICLE.
#include "vehicle_cli.h"

namespace bumpwave::vehicles {
VehicleDescription BUMPWAVE_VEHICLE();
}

int main(int argc, char** argv) {
  return bumpwave::run_vehicle_cli(argc, argv, bumpwave::vehicles::BUMPWAVE_VEHICLE());
}
