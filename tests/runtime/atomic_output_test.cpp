// A run's outputs committed as one unit: a write that fails in any file leaves every earlier
// file as it was and no temporary behind; when all succeed, all are replaced; a set a SIGKILL
// split between two renames is completed from its journal by the next run.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_output_file.h"

using namespace bumpwave;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("outputs committed together: all replaced, or none when one cannot be written") {
  const fs::path dir =
      fs::temp_directory_path() / ("bumpwave-commit-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path a = dir / "history.csv", b = dir / "loads.csv";
  std::ofstream(a) << "old history\n";
  std::ofstream(b) << "old loads\n";
  {
    AtomicOutputFile new_a(a.string()), new_b(b.string());
    new_a.stream() << "new history\n";
    new_b.stream() << "new loads\n";
    new_b.stream().setstate(std::ios::badbit);  // as a full disk would leave it
    CHECK_THROWS_WITH(commit_together({&new_a, &new_b}),
                      Catch::Contains("loads.csv: cannot write"));
  }
  CHECK(slurp(a) == "old history\n");  // the first, though complete, was not published alone
  CHECK(slurp(b) == "old loads\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
  {
    AtomicOutputFile new_a(a.string()), new_b(b.string());
    new_a.stream() << "new history\n";
    new_b.stream() << "new loads\n";
    commit_together({&new_a, &new_b});
  }
  CHECK(slurp(a) == "new history\n");
  CHECK(slurp(b) == "new loads\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
  fs::remove_all(dir);
}

TEST_CASE("a set whose renames a SIGKILL cut short is completed by the next run to write it") {
  const fs::path dir =
      fs::temp_directory_path() / ("bumpwave-journal-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path a = dir / "history.csv", b = dir / "loads.csv";
  // A run that is gone (a child that has exited) renamed a and was killed before b: its
  // journal lies beside both, b's finished temporary still there.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  REQUIRE(gone > 0);
  ::waitpid(gone, nullptr, 0);
  const std::string pid = std::to_string(gone);
  std::ofstream(a) << "new history\n";
  std::ofstream(b) << "old loads\n";
  std::ofstream(b.string() + ".tmp" + pid) << "new loads\n";
  for (const fs::path& target : {a, b})
    std::ofstream(target.string() + ".commit" + pid)
        << a.string() + ".tmp" + pid << '\t' << a.string() << '\n'
        << b.string() + ".tmp" + pid << '\t' << b.string() << '\n';
  { AtomicOutputFile next(a.string()); }  // the next run writes (here: abandons) one of them
  CHECK(slurp(a) == "new history\n");
  CHECK(slurp(b) == "new loads\n");  // the set whole again, the killed run's
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
  fs::remove_all(dir);
}
