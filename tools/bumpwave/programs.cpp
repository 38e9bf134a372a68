#include "programs.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <stdexcept>

#include "processes.h"

namespace bumpwave::driver {

namespace fs = std::filesystem;

Programs Programs::locate(const std::string& build_dir) {
  Programs p;
  p.source = BUMPWAVE_SOURCE_DIR;
  if (!build_dir.empty())
    p.build = fs::absolute(build_dir);
  else
    p.build = fs::read_symlink("/proc/self/exe").parent_path().parent_path().parent_path();
  return p;
}

std::string Programs::vehicle_solver(const std::string& vehicle) const {
  return (build / "models" / (vehicle + "-sim")).string();
}

std::string Programs::prediction_report() const {
  return (build / "tools/report/prediction_report").string();
}

std::string Programs::plot(const std::string& name) const {
  return (source / "tools/plots" / name).string();
}

std::vector<std::string> Programs::soilfe() const {
  const char* given = std::getenv("BUMPWAVE_SOIL_PROCESSES");
  const std::string processes = given ? given : std::to_string(cores());
  if (!std::regex_match(processes, std::regex("[1-9][0-9]*")))
    throw std::invalid_argument(
        "BUMPWAVE_SOIL_PROCESSES must be a whole number of processes, got '" + processes + "'");
  const std::string program = (build / "soil/soilfe").string();
  const std::string mpirun = on_path("mpirun");
  if (processes == "1" || mpirun.empty()) return {program};
  std::vector<std::string> command = {mpirun};
  if (::geteuid() == 0) command.push_back("--allow-run-as-root");
  for (const char* a : {"--oversubscribe", "-np"}) command.push_back(a);
  command.push_back(processes);
  for (const char* a : {"-x", "OMP_NUM_THREADS=1"}) command.push_back(a);
  command.push_back(program);
  return command;
}

std::vector<std::string> built_vehicles(const fs::path& source) {
  std::ifstream in(source / "models/CMakeLists.txt");
  const std::regex declaration("bumpwave_add_vehicle\\(NAME ([a-z0-9_]*) .*");
  std::vector<std::string> names;
  std::smatch match;
  for (std::string line; std::getline(in, line);)
    if (std::regex_match(line, match, declaration)) names.push_back(match[1]);
  return names;
}

}  // namespace bumpwave::driver
