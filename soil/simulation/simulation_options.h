#pragma once
// How a prepared run is stepped and what it reports while it steps.
#include <string>

namespace soil {

struct SimulationOptions {
  bool progress = true;           // a progress line on stderr
  double output_interval = 1e-3;  // receiver samples [s], at least one step
  std::string output_directory;   // where snapshots go, if the run asks for them
  bool limit_band = true;         // receivers low-passed at f_max (Receivers::limit_band)
  bool allow_large = false;       // step even beyond the bound on the number of steps
};

}  // namespace soil
