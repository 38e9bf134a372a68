// The output commit's recovery after a run killed outright, at each stage of it.
#include "io/output_staging.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An output folder holding the earlier set (ppv.csv "old", snapshots/ with two files) and
// the staging folder of a dead process (PID 4194305 lies beyond Linux's largest).
fs::path folder_with_dead_staging(const std::string& tag, bool complete) {
  const fs::path dir =
      fs::temp_directory_path() / ("bumpwave-staging-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "snapshots");
  std::ofstream(dir / "ppv.csv") << "old";
  std::ofstream(dir / "snapshots" / "surface_00000.vtu") << "old";
  std::ofstream(dir / "snapshots" / "surface_00001.vtu") << "old";
  std::ofstream(dir / "receivers.csv.tmp4194305") << "half a file";
  fs::create_directories(dir / "v30");
  std::ofstream(dir / "v30" / "loads.csv") << "the case's input";
  const fs::path staging = dir / ".soilfe-staging-4194305";
  fs::create_directories(staging / "snapshots");
  std::ofstream(staging / "ppv.csv") << "new";
  std::ofstream(staging / "snapshots" / "surface_00000.vtu") << "new";
  fs::create_directories(staging / "v30");
  std::ofstream(staging / "v30" / "ppv.csv") << "new";
  if (complete) std::ofstream(staging / ".complete") << "complete\n";
  return dir;
}

}  // namespace

TEST_CASE("outputs: a dead run's unfinished staging is removed, the earlier set kept") {
  const fs::path dir = folder_with_dead_staging("unmarked", false);
  bumpwave::recover_outputs(dir);
  CHECK(slurp(dir / "ppv.csv") == "old");
  CHECK(fs::exists(dir / "snapshots" / "surface_00001.vtu"));
  CHECK_FALSE(fs::exists(dir / ".soilfe-staging-4194305"));
  CHECK_FALSE(fs::exists(dir / "receivers.csv.tmp4194305"));
  fs::remove_all(dir);
}

TEST_CASE("outputs: a dead run's complete staging is moved in whole, folders replaced") {
  const fs::path dir = folder_with_dead_staging("marked", true);
  bumpwave::recover_outputs(dir);
  CHECK(slurp(dir / "ppv.csv") == "new");
  CHECK(slurp(dir / "snapshots" / "surface_00000.vtu") == "new");
  CHECK_FALSE(fs::exists(dir / "snapshots" / "surface_00001.vtu"));  // the old folder's
  CHECK(slurp(dir / "v30" / "ppv.csv") == "new");
  CHECK(slurp(dir / "v30" / "loads.csv") == "the case's input");  // merged, not replaced
  CHECK_FALSE(fs::exists(dir / ".soilfe-staging-4194305"));
  CHECK_FALSE(fs::exists(dir / ".complete"));
  fs::remove_all(dir);
}

TEST_CASE("outputs: a staging folder is removed unless committed, and commits whole") {
  const fs::path dir = folder_with_dead_staging("live", false);
  {
    bumpwave::OutputStaging staging(dir);
    std::ofstream(staging.path() / "ppv.csv") << "abandoned";
  }
  CHECK(slurp(dir / "ppv.csv") == "old");
  {
    bumpwave::OutputStaging staging(dir);
    std::ofstream(staging.path() / "ppv.csv") << "committed";
    staging.commit();
  }
  CHECK(slurp(dir / "ppv.csv") == "committed");
  std::size_t hidden = 0;
  for (const auto& e : fs::directory_iterator(dir))
    hidden += e.path().filename().string()[0] == '.';
  CHECK(hidden == 0);
  fs::remove_all(dir);
}
