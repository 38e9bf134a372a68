#pragma once
// The programs a prediction runs and where they are: the vehicle solvers, soilfe, the report
// and the plots, in a build tree (--build-dir, default the one this program was built in) and
// the source tree (the plot scripts, the vehicles' list, the named sites' scenario files).
#include <filesystem>
#include <string>
#include <vector>

namespace bumpwave::driver {

struct Programs {
  std::filesystem::path source, build;

  // `build_dir` empty: the build tree holding this program (BUILD/tools/bumpwave/bumpwave).
  static Programs locate(const std::string& build_dir);

  std::string vehicle_solver(const std::string& vehicle) const;
  std::string prediction_report() const;
  std::string plot(const std::string& name) const;  // tools/plots/NAME
  // soilfe as one MPI process per core, one thread each, when mpirun is there: on the
  // reference case 1.4x faster than one process with a thread per core (the threads meet at
  // several barriers a step, the processes at one exchange). BUMPWAVE_SOIL_PROCESSES=N
  // chooses (1: one process, its threads on every core); throws std::invalid_argument when it
  // is not a whole number.
  std::vector<std::string> soilfe() const;
};

// The vehicles the build makes, by their bumpwave_add_vehicle NAME in models/CMakeLists.txt.
std::vector<std::string> built_vehicles(const std::filesystem::path& source);

}  // namespace bumpwave::driver
