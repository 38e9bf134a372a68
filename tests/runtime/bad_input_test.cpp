// Bad input to the runtime gives a clear error, never a silent result.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "integrator.h"
#include "parameter_overrides.h"
#include "vehicles.h"

using namespace bumpwave;
namespace fs = std::filesystem;

namespace {

// An element that pushes with a NaN force once t passes 0.1 s: a stand-in for any model
// whose state goes bad.
class PoisonAfter final : public ForceElement {
 public:
  const std::string& name() const override { return name_; }
  ElementOutput apply(const Kinematics&, double t, BodyEfforts& e) const override {
    if (t > 0.1) e.force[0].z() = std::numeric_limits<double>::quiet_NaN();
    return {};
  }

 private:
  std::string name_ = "poison";
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("unknown parameters and malformed values in overrides are errors") {
  const auto& def = vehicles::fl6_planar().model;
  Eigen::VectorXd p = def.default_parameters();
  CHECK_THAT(error_of([&] { apply_assignment(def, p, "k_nope=3"); }),
             Catch::Contains("--set k_nope=3: unknown parameter 'k_nope'"));
  CHECK_THAT(error_of([&] { apply_assignment(def, p, "k_sf=fast"); }),
             Catch::Contains("'fast' is not a finite number"));
  CHECK_THAT(error_of([&] { apply_assignment(def, p, "k_sf=nan"); }),
             Catch::Contains("not a finite number"));
  const fs::path file = fs::temp_directory_path() / "bumpwave-bad-params.txt";
  std::ofstream(file) << "# overrides\nk_sf = 3e5\nm_z = 4\n";
  CHECK_THAT(error_of([&] { apply_parameter_file(def, p, file.string()); }),
             Catch::Contains(file.string() + ":3: unknown parameter 'm_z'"));
}

TEST_CASE("negative masses and impossible inertia tensors are refused, naming the body") {
  const VehicleDescription d = vehicles::fl6_planar();
  CHECK_THAT(error_of([&] {
               build_vehicle(d, testing::with(d.model, {{"m_s", -10}}));
             }),
             Catch::Contains("body 'chassis': mass -10 kg"));
  CHECK_THAT(error_of([&] {
               build_vehicle(d, testing::with(d.model, {{"Iyy_c", -5}}));
             }),
             Catch::Contains("body 'cab': inertia tensor is not positive definite"));
  // Principal moments 1, 1, 5 break the triangle inequality.
  CHECK_THAT(
      error_of([&] {
        build_vehicle(d, testing::with(d.model, {{"Ixx_c", 1}, {"Iyy_c", 1}, {"Izz_c", 5}}));
      }),
      Catch::Contains("body 'cab': inertia tensor is not positive definite or not physical"));
}

TEST_CASE("a state that becomes NaN and an integrator that gives up are reported") {
  const auto& def = generated::pendulum::definition();
  VehicleDescription poisoned{def, [](const ModelDefinition&, const VehicleSetup&) {
                                ForceElements e;
                                e.push_back(std::make_unique<PoisonAfter>());
                                return e;
                              }};
  const VehicleModel model = build_vehicle(poisoned, def.default_parameters());
  Workspace ws(model);
  IntegrationOptions o;
  o.duration = 1;
  auto run = [&] {
    integrate(model, ws, Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1), o,
              [](double, auto&, auto&, auto&, auto&) {});
  };
  CHECK_THAT(error_of(run), Catch::Contains("non-finite at t = 0.1"));

  const VehicleModel healthy = build_vehicle(testing::free_body(def), def.default_parameters());
  Workspace ws2(healthy);
  o.max_steps = 3;
  CHECK_THAT(error_of([&] {
               integrate(healthy, ws2, Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1),
                         o, [](double, auto&, auto&, auto&, auto&) {});
             }),
             Catch::Contains("integration gave up at t = ") && Catch::Contains("(--max-steps 3)"));
}

TEST_CASE("fl6-sim: bad input exits non-zero with a message and leaves no output file") {
  const fs::path dir = fs::temp_directory_path() / ("bumpwave-fl6-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "history.csv", err = dir / "stderr";
  auto run = [&](const std::string& args) {
    const std::string command =
        std::string(FL6_SIM) + " " + args + " --out " + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    return std::pair(WEXITSTATUS(status), text.str());
  };
  auto [code, message] = run("--set nope=1");
  CHECK(code == 1);
  CHECK_THAT(message, Catch::Contains("fl6-sim: error: --set nope=1: unknown parameter 'nope'"));
  std::tie(code, message) = run("--set m_c=-1");
  CHECK(code == 1);
  CHECK_THAT(message, Catch::Contains("body 'cab': mass -1 kg"));
  std::tie(code, message) = run("--duration 2 --init z_s=0.05 --no-settle --max-steps 5");
  CHECK(code == 1);
  CHECK_THAT(message, Catch::Contains("integration gave up"));
  CHECK_FALSE(fs::exists(out));
  std::tie(code, message) = run("--duration 0.5 --quiet");
  CHECK(code == 0);
  CHECK(fs::exists(out));
  fs::remove_all(dir);
}

// Each case: arguments (besides --out), and the message; none may write a file or run long.
TEST_CASE("fl6-sim: bad values, unbounded runs and colliding outputs are refused before work") {
  const fs::path dir = fs::temp_directory_path() / ("bumpwave-fl6b-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "history.csv").string(), loads = (dir / "loads.csv").string();
  std::ofstream(dir / "bad_profile.csv") << "1.0, abc\n2.0, 0.01\n3.0, 0\n";
  std::ofstream(dir / "high_profile.csv") << "s,z\n4.0, 0\n5.0, 0.8\n6.0, 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"--speed-kmh -30", "--speed-kmh: must lie in (0, 250] km/h, got -30"},
      {"--speed-kmh nan", "--speed-kmh: must lie in (0, 250] km/h, got nan"},
      {"--speed-kmh 1000", "--speed-kmh: must lie in (0, 250] km/h, got 1000"},
      {"--loads " + out, "--out and --loads name the same file"},
      {"--loads " + loads + " --pressures " + loads, "--loads and --pressures name the same file"},
      {"--loads " + (dir / "missing" / "l.csv").string(), "does not exist"},
      {"--bump ''", "--bump: empty value"},
      {"--bump trapezoid:height=0.05,height=0.06,length=1.7,ramp=0.4",
       "field 'height' given twice"},
      {"--bump trapezoid:height=2,length=3,ramp=0.4", "height must lie within -0.5 to 0.5 m"},
      {"--bump arc:height=0.5,length=0.6", "exceeds half the chord"},
      {"--bump iso8608:class=B,seed=1.5", "seed must be a whole number from 0 to 4294967295"},
      {"--bump iso8608:class=B,seed=-1", "seed must be a whole number"},
      {"--duration 1e9", "would write 1e+12 rows per file"},
      {"--set k_sr=-3e5", "rear_suspension: stiffness k_sr = -300000: must be greater than 0"},
      {"--set m_s=0", "body 'chassis': mass m_s = 0 kg: must be greater than 0"},
      {"--set k_mf=0", "front_cab_mount: stiffness k_mf = 0: must be greater than 0"},
      {"--set track=0", "parameter track = 0 m: must meet track > 0"},
      {"--set x_mf=-1 --set x_mr=-1",
       "parameters x_mf = -1 m, x_mr = -1 m: must meet x_mf != x_mr"},
      {"--set c_px=-1", "front_left_tyre: brush c_px = -1: must be greater than 0"},
      {"--set c_sf=-10", "front_suspension: damping c_sf = -10: must be 0 or more"},
      {"--set k_tf=-1", "front_left_tyre: stiffness k_tf/2 = -0.5: must be greater than 0"},
      {"--param " + dir.string(), "is a directory, not a parameter file"},
      {"--bump profile:file=" + (dir / "bad_profile.csv").string(),
       "bad_profile.csv:1: expected two numbers"},
      {"--bump profile:file=" + (dir / "high_profile.csv").string(),
       "height 0.8 m: must lie within"},
      {"--speed-kmh 0.001 --bump trapezoid:height=0.05,length=1.7,ramp=0.4", "rows per file"},
  };
  for (const auto& [args, expected] : cases) {
    INFO(args);
    const std::string command = std::string(FL6_SIM) + " " + args + " --quiet --out " + out +
                                " 2>" + (dir / "err").string();
    const int status = std::system(command.c_str());
    std::ifstream in(dir / "err");
    std::stringstream text;
    text << in.rdbuf();
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_THAT(text.str(), Catch::Contains(expected));
    CHECK_FALSE(fs::exists(out));
    CHECK_FALSE(fs::exists(loads));
    fs::remove(out), fs::remove(loads);
  }
  fs::remove_all(dir);
}
