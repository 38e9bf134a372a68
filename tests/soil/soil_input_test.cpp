// soilfe's input: run files and load files with field-level errors, and the physics it
// derives before building anything, against hand values and closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "loads/load_history.h"
#include "setup/domain_layout.h"
#include "setup/resolution.h"
#include "setup/run_description.h"

using namespace soil;
namespace fs = std::filesystem;

namespace {

const char* reference_run = R"({
  "site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
  "domain": {"radius": 20},
  "resolution": {"fmax": 50, "elements_per_wavelength": 8},
  "time": {"duration": 1.5},
  "load": {"pulse": {"kind": "hann", "amplitude": 1000, "duration": 0.02}},
  "receivers": {"line": {"distances": [2, 4, 8, 16]}}
})";

// The first error from reading the run and laying out its domain (where loads and receivers
// are checked against the hemisphere).
std::string error_of(const std::string& json) {
  try {
    const RunDescription run = parse_run_description(json, "run.json");
    plan_domain(run, resolve(run), {});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = reference_run;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("the reference half-space: wave speeds and derived resolution") {
  const RunDescription run = parse_run_description(reference_run, "run.json");
  const Material& m = run.site.half_space();
  CHECK(m.pressure_wave_speed == Approx(400));  // nu = 1/3: c_p = 2 c_s
  CHECK(m.poisson_ratio() == Approx(1.0 / 3.0));
  CHECK(run.receivers.size() == 4);
  CHECK(run.receivers[3][1] == 16);
  const Resolution r = resolve(run);
  CHECK(r.shortest_wavelength == Approx(4.0));  // 200 m/s / 50 Hz
  CHECK(r.element_size == Approx(0.5));
  CHECK_FALSE(r.under_resolved);
  // Cubes of the closest GLL spacing at order 4: (1 - sqrt(3/7)) / 2 of the element.
  const double closest = 0.5 * (1 - std::sqrt(3.0 / 7.0)) * 0.5;
  CHECK(r.explicit_stable_step == Approx(0.9 * closest / (400 * std::sqrt(3.0))));
}

TEST_CASE(
    "spectral elements' resolution: order p, n GLL intervals per wavelength, h = p lambda / n") {
  const std::string order = "\"elements_per_wavelength\": 8";
  const Resolution r = resolve(parse_run_description(with(order, "\"order\": 4"), "run.json"));
  CHECK(r.element_size == Approx(4 * 4.0 / 5));  // the default: 5 per wavelength
  CHECK_FALSE(r.under_resolved);
  const std::string coarse = with(order, "\"order\": 4, \"element_size\": 4");
  CHECK(resolve(parse_run_description(coarse, "run.json")).under_resolved);
  CHECK_THAT(error_of(with(order, "\"order\": 2.5")),
             Catch::Contains("resolution.order: must be a whole number from 2 to 8 (got 2.5)"));
  CHECK_THAT(error_of(with(order, "\"order\": 1")),
             Catch::Contains("resolution.order: 1, the trilinear hexahedra, was removed"));
  CHECK(parse_run_description(with(order, "\"order\": 4"), "run.json").path_split == 2);
  CHECK_THAT(error_of(with(order, "\"order\": 4, \"path_split\": 5")),
             Catch::Contains("resolution.path_split: must be a whole number from 1 to 4 (got 5)"));
  CHECK_THAT(error_of(with("\"duration\": 1.5", "\"duration\": 1.5, \"scheme\": \"newmark\"")),
             Catch::Contains("time.scheme: must be explicit (newmark was the trilinear"));
}

TEST_CASE("Rayleigh wave speed: the classic ratio for nu = 1/4") {
  Material m{100, Material::pressure_speed_from(100, 0.25), 2000, 0};
  CHECK(m.pressure_wave_speed == Approx(100 * std::sqrt(3.0)));
  CHECK(m.rayleigh_wave_speed() == Approx(91.940).epsilon(1e-4));  // sqrt(2 - 2/sqrt(3)) c_s
}

TEST_CASE("bad run files name the field") {
  CHECK_THAT(error_of(with("\"nu\": 0.3333333333333333", "\"nu\": 0.5")),
             Catch::Contains("run.json: site.halfspace.nu: must be in [0, 0.5)"));
  CHECK_THAT(error_of(with("\"site\": {",
                           "\"site\": {\"layers\": [{\"thickness\": -2, \"cs\": 150, \"nu\": 0.3, "
                           "\"rho\": 1700, \"damping\": 0.02}], ")),
             Catch::Contains("site.layers[0].thickness: must be positive (got -2)"));
  CHECK_THAT(error_of(with("\"duration\": 1.5", "\"duration\": 1.5, \"hht_alpha\": -0.1")),
             Catch::Contains("time.hht_alpha: applied to the newmark scheme, removed in 0.7"));
  CHECK(error_of(with("\"duration\": 1.5", "\"duration\": 1.5, \"scheme\": \"explicit\"")) ==
        "no error");
  CHECK_THAT(error_of(with("\"radius\": 20", "\"radius\": 20, \"radious\": 3")),
             Catch::Contains("domain.radious: unknown field"));
  CHECK_THAT(error_of(with("[2, 4, 8, 16]", "[2, 4, 8, 26]")),
             Catch::Contains("run.json: receivers: receiver (0, 26) lies outside the domain"));
  const std::string centred = with("\"radius\": 20", "\"radius\": 20, \"centre\": [0, 0]");
  auto moved = [](std::string json) {
    const std::string pulse_end = "\"duration\": 0.02}";
    return json.replace(json.find(pulse_end), pulse_end.size(), "\"duration\": 0.02, \"x\": 30}");
  };
  CHECK_THAT(error_of(moved(centred)),
             Catch::Contains("run.json: load.pulse: the load lies outside the domain"));
  // By default the domain is centred on the pulse: then the receivers are too far from it.
  CHECK_THAT(error_of(moved(reference_run)),
             Catch::Contains("run.json: receivers: receiver (0, 2) lies outside the domain"));
  CHECK_THAT(error_of(with("\"radius\": 20", "\"radius\": 20, \"centre\": [1]")),
             Catch::Contains("run.json: domain.centre: must be [x, y]"));
  CHECK_THAT(error_of("{"), Catch::Contains("run.json: not valid JSON"));
  CHECK_THAT(error_of(with("\"radius\": 20", "\"radius\": 20, \"radius\": 40")),
             Catch::Contains("run.json: the key \"radius\" appears twice in one object"));
  CHECK_THAT(error_of(with("[2, 4, 8, 16]", "8")),
             Catch::Contains("run.json: receivers.line.distances: must be a list of numbers"));
  const std::string pulse = R"("pulse": {"kind": "hann", "amplitude": 1000, "duration": 0.02})";
  CHECK_THAT(error_of(with(pulse, R"("file": "a.csv", )" + pulse)),
             Catch::Contains("run.json: load: give one of file, cases or pulse"));
  CHECK_THAT(error_of(with(pulse, R"("cases": [])")),
             Catch::Contains("run.json: load.cases: must be a non-empty array"));
  CHECK_THAT(error_of(with(pulse, R"("cases": [{"name": "a", "file": "x.csv"},
                                               {"name": "a", "file": "y.csv"}])")),
             Catch::Contains("run.json: load.cases[1].name: appears twice"));
  CHECK_THAT(error_of(with(pulse, R"("cases": [{"name": "../up", "file": "x.csv"}])")),
             Catch::Contains("load.cases[0].name: must be a plain directory name"));
  const RunDescription cases =
      parse_run_description(with(pulse, R"("cases": [{"name": "v30", "file": "v30/loads.csv"},
                               {"name": "v60", "file": "v60/loads.csv"}])"),
                            "study/soil/run.json");
  REQUIRE(cases.load_cases.size() == 2);
  CHECK(cases.load_cases[1].name == "v60");
  CHECK(cases.load_cases[1].file == "study/soil/v60/loads.csv");
  // A given size coarser than 8 elements per wavelength asks (0.5 m) is used, and flagged.
  const std::string sized = with("\"elements_per_wavelength\": 8",
                                 "\"elements_per_wavelength\": 8, \"element_size\": 1.0");
  CHECK_THAT(error_of(sized), Catch::Contains("no error"));
  const RunDescription coarse = parse_run_description(sized, "r");
  CHECK(resolve(coarse).under_resolved);
}

std::string error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("load files: read per tyre; unsorted times and malformed rows are errors") {
  const fs::path dir = fs::temp_directory_path() / ("bumpwave-soil-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string header = "# bumpwave load file, format 1\nt,wheel,x,y,fz,fx,fy,a,b\n";
  std::ofstream(dir / "good.csv")
      << header << "0.000,front,0,1,24000,0,0,0.16,0.15\n0.000,rear,-4.5,1,40000,0,0,0.14,0.3\n"
      << "0.001,front,0.01,1,24100,0,0,0.16,0.15\n0.001,rear,-4.49,1,40100,0,0,0.14,0.3\n";
  const LoadHistory h = read_load_history((dir / "good.csv").string());
  REQUIRE(h.tyres.size() == 2);
  CHECK(h.times.size() == 2);
  CHECK(h.tyres[1].name == "rear");
  CHECK(h.tyres[1].samples[1].fz == 40100);
  CHECK(h.reach_from(0, 0) == Approx(std::hypot(4.5 + 0.14, 1 + 0.3)));
  CHECK(h.reach_from(-4.5, 1) == Approx(std::hypot(4.5 + 0.16 + 0.01, 0.15)));
  CHECK(h.x_range() == std::array<double, 2>{-4.5, 0.01});
  CHECK_FALSE(h.symmetric_about(0));  // both tyres on one side
  auto error = [&](const std::string& name, const std::string& rows) {
    std::ofstream(dir / name) << header << rows;
    try {
      read_load_history((dir / name).string());
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(
      error("unsorted.csv", "0.001,front,0,1,1,0,0,0.1,0.1\n0.000,front,0,1,1,0,0,0.1,0.1\n"),
      Catch::Contains("unsorted.csv:4: time 0 does not follow 0.001 (times must increase)"));
  CHECK_THAT(error("nan.csv", "0,front,0,1,nan,0,0,0.1,0.1\n0.001,front,0,1,1,0,0,0.1,0.1\n"),
             Catch::Contains("nan.csv:3: fz 'nan' is not a finite number"));
  CHECK_THAT(
      error("missing.csv",
            "0,front,0,1,1,0,0,0.1,0.1\n0,rear,0,1,1,0,0,0.1,0.1\n0.001,front,0,1,1,0,0,0.1,0.1\n"),
      Catch::Contains("the last sample lacks some tyres"));
  // Physical sense, row by row, with the row and the field named.
  const std::string ok = "0.001,front,0,1,1,0,0,0.1,0.1\n";
  CHECK_THAT(error("pull.csv", "0,front,0,1,-5,0,0,0.1,0.1\n" + ok),
             Catch::Contains("pull.csv:3: fz = -5 N: must not be negative"));
  CHECK_THAT(error("huge.csv", "0,front,0,1,1e300,0,0,0.1,0.1\n" + ok),
             Catch::Contains("huge.csv:3: fz = 1e+300 N: beyond 1e+07 N"));
  CHECK_THAT(error("flat.csv", "0,front,0,1,1000,0,0,0,0.1\n" + ok),
             Catch::Contains("flat.csv:3: a = 0 m while the tyre presses"));
  CHECK_THAT(error("anon.csv", "0,,0,1,1,0,0,0.1,0.1\n" + ok),
             Catch::Contains("anon.csv:3: wheel: the name is empty"));
  CHECK(error("lifted.csv", "0,front,0,1,0,0,0,0,0\n" + ok) == "no error");  // lift-off
  std::ofstream(dir / "v2.csv") << "# bumpwave load file, format 2 (docs/load-format.md)\n"
                                << "t,wheel,x,y,fz,fx,fy,a,b\n"
                                << ok;
  CHECK_THAT(
      error_text([&] { read_load_history((dir / "v2.csv").string()); }),
      Catch::Contains("v2.csv:1: load file format '2' is unknown (this soilfe reads format 1)"));
  // The samples must cover the soil run: from 0 to its duration.
  CHECK_NOTHROW(h.check_covers(0.001, "good.csv"));
  CHECK_THAT(error_text([&] { h.check_covers(1.5, "good.csv"); }),
             Catch::Contains("good.csv: the loads end at t = 0.001 s, before the run's "
                             "time.duration = 1.5 s"));
  std::ofstream(dir / "late.csv") << header << "0.5,front,0,1,1,0,0,0.1,0.1\n"
                                  << "0.501,front,0,1,1,0,0,0.1,0.1\n";
  CHECK_THAT(error_text([&] {
               read_load_history((dir / "late.csv").string()).check_covers(0.5, "late.csv");
             }),
             Catch::Contains("late.csv: the loads start at t = 0.5 s"));
  fs::remove_all(dir);
}

TEST_CASE("receivers beyond half the radius are warned of, those within are not") {
  // The reference run file: R = 20 m, receivers at 2, 4, 8, 16 m from the pulse (the centre).
  const RunDescription run = parse_run_description(reference_run, "run.json");
  const DomainLayout layout = plan_domain(run, resolve(run), {});
  REQUIRE(layout.warnings.size() == 1);
  CHECK(layout.warnings[0].find("16.0 m from the centre, beyond R/2 = 10.0 m") !=
        std::string::npos);
  const RunDescription wide =
      parse_run_description(with(R"("radius": 20)", R"("radius": 32)"), "run.json");
  CHECK(plan_domain(wide, resolve(wide), {}).warnings.empty());
}
