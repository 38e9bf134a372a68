// A folder swapped in whole: committed, the new folder replaces the old one (nothing of the
// old one remains); abandoned, the old one stays as it was and the staging folder goes; the
// leftovers of a killed run are cleared by the next.
#include "io/staged_folder.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace bumpwave;
namespace fs = std::filesystem;

TEST_CASE("a staged folder replaces the old one whole, or leaves it as it was") {
  const fs::path dir =
      fs::temp_directory_path() / ("bumpwave-staged-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path out = dir / "results";
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "old\n";
  {
    StagedFolder abandoned(out);  // a failed or interrupted run
    std::ofstream(abandoned.path() / "new.txt") << "new\n";
  }
  CHECK(fs::exists(out / "old.txt"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  {
    StagedFolder staged(out);
    std::ofstream(staged.path() / "new.txt") << "new\n";
    staged.commit();
  }
  CHECK(fs::exists(out / "new.txt"));
  CHECK_FALSE(fs::exists(out / "old.txt"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  // A killed run's staging folder (of a process that no longer exists) is cleared.
  fs::create_directories(dir / "results.staging-999999999");
  StagedFolder next(out);
  CHECK_FALSE(fs::exists(dir / "results.staging-999999999"));
  fs::remove_all(dir);
}
