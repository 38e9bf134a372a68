// The FL6 over the reference bumps, through its command line: the load file, the dynamic
// load increment and its trends with speed and shape, and bad road input.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Run {
  int exit_code;
  std::string err;
  std::map<std::string, std::vector<std::pair<double, double>>> fz;  // wheel -> (t, fz)
  std::string header;
};

Run fl6(const std::string& args) {
  const fs::path dir =
      fs::temp_directory_path() / ("bumpwave-fl6-bump-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path loads = dir / "loads.csv", err = dir / "stderr";
  fs::remove(loads);
  const std::string command = std::string(FL6_SIM) + " " + args + " --quiet --loads " +
                              loads.string() + " 2>" + err.string();
  Run run{WEXITSTATUS(std::system(command.c_str())), {}, {}, {}};
  std::ifstream e(err);
  std::stringstream text;
  text << e.rdbuf();
  run.err = text.str();
  std::ifstream in(loads);
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("#")) {
      run.header += line + "\n";
      continue;
    }
    if (line.starts_with("t,")) continue;
    std::stringstream row(line);
    std::string t, wheel, x, y, fz;
    std::getline(row, t, ','), std::getline(row, wheel, ','), std::getline(row, x, ','),
        std::getline(row, y, ','), std::getline(row, fz, ',');
    run.fz[wheel].emplace_back(std::stod(t), std::stod(fz));
  }
  return run;
}

double dynamic_load_increment(const Run& r, const std::string& wheel) {
  const auto& h = r.fz.at(wheel);
  double peak = 0;
  for (const auto& [t, f] : h) peak = std::max(peak, f);
  return peak / h.front().second;
}

const std::string trapezoid = "--bump trapezoid:height=0.054,length=1.7,ramp=0.4";
const std::string halfsine = "--bump halfsine:height=0.054,length=1.7";

}  // namespace

TEST_CASE("the load file has its header, every wheel, and the static loads at the start") {
  const Run r = fl6("--speed-kmh 30 " + trapezoid);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.header, Catch::Contains("# model: fl6_planar"));
  CHECK_THAT(r.header, Catch::Contains("# speed: 8.33333 m/s (30 km/h)"));
  CHECK_THAT(r.header, Catch::Contains("trapezoid:height=0.054,length=1.7,ramp=0.4"));
  REQUIRE(r.fz.size() == 4);
  // Statics on a flat road before the bump: the hand-statics axle loads, halved per track.
  CHECK(r.fz.at("front_left_tyre").front().second == Approx(49.1e3 / 2).epsilon(0.01));
  CHECK(r.fz.at("rear_left_tyre").front().second == Approx(79.9e3 / 2).epsilon(0.01));
  // Quiet until the bump: the first 0.2 s stay within 0.1 % of the static load.
  for (const auto& [t, f] : r.fz.at("front_left_tyre"))
    if (t < 0.2) CHECK(f == Approx(r.fz.at("front_left_tyre").front().second).epsilon(1e-3));
  // Both axles crossed and the response decayed: the last loads are static again.
  CHECK(r.fz.at("rear_left_tyre").back().second ==
        Approx(r.fz.at("rear_left_tyre").front().second).epsilon(0.02));
}

TEST_CASE("the dynamic load increment grows from 30 to 60 km/h and depends on the shape") {
  const Run slow = fl6("--speed-kmh 30 " + trapezoid), fast = fl6("--speed-kmh 60 " + trapezoid);
  const Run sine = fl6("--speed-kmh 30 " + halfsine);
  REQUIRE(slow.exit_code == 0);
  REQUIRE(fast.exit_code == 0);
  REQUIRE(sine.exit_code == 0);
  for (const char* wheel : {"front_left_tyre", "rear_left_tyre"}) {
    const double a = dynamic_load_increment(slow, wheel), b = dynamic_load_increment(fast, wheel),
                 c = dynamic_load_increment(sine, wheel);
    INFO(wheel << ": trapezoid 30 km/h " << a << ", 60 km/h " << b << "; half-sine 30 km/h " << c);
    CHECK(a > 1.1);
    CHECK(b > a);
    CHECK(std::abs(c - a) > 0.05);
  }
}

TEST_CASE("bad road input is refused with a message") {
  Run r = fl6("--speed-kmh 30 --bump wave:height=1");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("unknown profile kind 'wave'"));
  r = fl6("--speed-kmh 30 --bump halfsine:height=0.05,length=-2");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("length must be positive"));
  r = fl6("--speed-kmh 30 --bump halfsine:height=0.05,length=1,at=-3");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("under or just ahead of the front tyre"));
  r = fl6("--speed-kmh 30 --duration 1 --bump halfsine:height=0.05,length=1,at=100");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("beyond the simulated road"));
  CHECK(r.fz.empty());  // no load file left behind
}
