// mbsgen as users run it: exit codes, messages, files written or not, determinism.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Run {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bumpwave-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Run mbsgen(const std::string& arguments, const fs::path& work) {
  const std::string command = std::string(MBSGEN_EXECUTABLE) + " " + arguments + " >" +
                              (work / "stdout").string() + " 2>" + (work / "stderr").string();
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), slurp(work / "stdout"), slurp(work / "stderr")};
}

const std::string models = std::string(BUMPWAVE_SOURCE_DIR) + "/models/";
const std::string generated = std::string(BUMPWAVE_SOURCE_DIR) + "/generated/";

}  // namespace

TEST_CASE("bad model files: message with position, exit 1, no file written") {
  const fs::path work = scratch("bad");
  const std::pair<const char*, const char*> cases[] = {
      {"model m\ncoord q free\nbody b parent ground\n  transform Trotz(q) Tdisp(1, 0, *)\nend\n",
       "bad.mbs:4:34: error: unexpected '*'"},
      {"model m\nbody b parent ghost\nend\n", "bad.mbs:2:15: error: unknown parent 'ghost'"},
      {"model m\nparam a = 1\nparam a = 2\nbody b parent ground\nend\n",
       "bad.mbs:3:7: error: duplicate name 'a'"},
      // GiNaC folds 10^400 to an exact integer; as a double it would be emitted as inf.
      {"model m\ncoord q free\nbody b parent ground\n  transform Tdisp(10^400*q, 0, 0)\nend\n",
       "bad.mbs:4:19: error: a number in this expression is beyond the range of a double"},
      {"", "bad.mbs:1:1: error: missing 'model NAME' statement"},
  };
  for (const auto& [text, message] : cases) {
    std::ofstream(work / "bad.mbs") << text;
    // Relative paths, as users type them, so that the message names the file as given.
    const std::string command =
        "cd " + work.string() + " && " + MBSGEN_EXECUTABLE + " bad.mbs --out out 2>stderr";
    const int status = std::system(command.c_str());
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_THAT(slurp(work / "stderr"), Catch::StartsWith(message));
    CHECK_FALSE(fs::exists(work / "out"));
  }
  fs::create_directories(work / "folder.mbs");
  const std::string command =
      "cd " + work.string() + " && " + MBSGEN_EXECUTABLE + " folder.mbs --out out 2>stderr";
  CHECK(WEXITSTATUS(std::system(command.c_str())) == 1);
  CHECK_THAT(slurp(work / "stderr"), Catch::StartsWith("folder.mbs: error: is a directory"));
}

TEST_CASE("generation is byte-identical from run to run and equals the committed code") {
  const fs::path work = scratch("determinism");
  for (const char* model : {"truck3d", "fl6_planar", "spinning_top", "pendulum_cart20"}) {
    for (int run = 0; run < 3; ++run) {
      // Separate processes: GiNaC's term order depends on addresses, which differ per run.
      const fs::path out = work / (std::string(model) + std::to_string(run));
      REQUIRE(mbsgen(models + model + ".mbs --out " + out.string(), work).exit_code == 0);
      for (const char* suffix : {"_model.h", "_model.cpp"}) {
        const std::string name = std::string(model) + suffix;
        INFO(name << " run " << run);
        CHECK(slurp(out / name) == slurp(generated + model + "/" + name));
      }
    }
  }
}

TEST_CASE("check mode passes on current code and shows a diff on stale code") {
  const fs::path work = scratch("check");
  REQUIRE(mbsgen(models + "pendulum.mbs --out " + (work / "p").string(), work).exit_code == 0);
  CHECK(
      mbsgen(models + "pendulum.mbs --out " + (work / "p").string() + " --check", work).exit_code ==
      0);

  const fs::path source = work / "p" / "pendulum_model.cpp";
  std::string text = slurp(source);
  text.replace(text.find("std::sin(th)"), 12, "std::cos(th)");
  std::ofstream(source, std::ios::trunc) << text;
  const Run stale =
      mbsgen(models + "pendulum.mbs --out " + (work / "p").string() + " --check", work);
  CHECK(stale.exit_code == 1);
  CHECK_THAT(stale.out, Catch::Contains("@@"));
  CHECK_THAT(stale.out, Catch::Contains("-  const double t_656110 = std::cos(th);"));
  CHECK_THAT(stale.out, Catch::Contains("+  const double t_656110 = std::sin(th);"));
  CHECK_THAT(stale.err, Catch::Contains("regenerate with"));
  CHECK(slurp(source) == text);  // --check writes nothing
}

// The review workflow's bar: an edit to one frame changes only that frame's code and what reads
// it, not temporaries' numbers to the end of the file.
TEST_CASE("a one-line edit of truck3d changes few generated lines") {
  const fs::path work = scratch("ripple");
  const std::string model = slurp(models + "truck3d.mbs");
  auto changed_lines = [&](const std::string& from, const std::string& to) {
    std::string text = model;
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
    std::ofstream(work / "truck3d.mbs") << text;
    const Run r =
        mbsgen((work / "truck3d.mbs").string() + " --check --out " + generated + "truck3d", work);
    REQUIRE(r.exit_code == 1);
    std::pair<int, int> counts{0, 0};  // added, removed
    std::istringstream diff(r.out);
    for (std::string line; std::getline(diff, line);) {
      if (line.starts_with("+++") || line.starts_with("---")) continue;
      counts.first += line.starts_with("+"), counts.second += line.starts_with("-");
    }
    return counts;
  };
  const auto [added, removed] =
      changed_lines("  transform Tdisp(0, -track/2, 0) Troty(s_rr)",
                    "  transform Tdisp(0, -track/2 - 0.01, 0) Troty(s_rr)");
  CHECK(added + removed <= 150);  // 811 when temporaries were numbered through the file
  const auto [new_point, moved] =
      changed_lines("  point mount_rr_upper Tdisp(x_mr - x_c, -b_m, z_m0 - z_c0)\n",
                    "  point mount_rr_upper Tdisp(x_mr - x_c, -b_m, z_m0 - z_c0)\n"
                    "  point mirror_left Tdisp(x_mf - x_c, b_m + 0.3, z_m0 - z_c0 + 0.5)\n");
  CHECK(new_point > 50);
  CHECK(new_point + moved <= 2 * (new_point - moved));  // changed <= 2x the content added
}

TEST_CASE("stats report the model size and operation counts") {
  const fs::path work = scratch("stats");
  const Run run = mbsgen(models + "fl6_planar.mbs --stats", work);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("bodies           4"));
  CHECK_THAT(run.out, Catch::Contains("coordinates      7 (6 free, 1 prescribed, 0 locked)"));
  CHECK_THAT(run.out, Catch::Contains("after CSE"));
}
