// The hemisphere mesh and the assembled ground model against checks by hand.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "explicit_stepper.h"
#include "finite_element_model.h"
#include "hex8_element.h"
#include "newmark_stepper.h"
#include "surface_load.h"

using namespace soil;

TEST_CASE("hemisphere mesh: a half-ball with a flat top and positive elements") {
  const HemisphereMesh mesh = make_hemisphere_mesh(10.0, 16);
  double surface = 0;
  for (const auto& f : mesh.surface) {
    const Eigen::Vector2d a = f.corner[2] - f.corner[0], b = f.corner[3] - f.corner[1];
    surface += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
  }
  // A disk of radius R at the middle of the cube's faces, bulging to 1.07 R at its corners.
  CHECK(surface > std::numbers::pi * 100);
  CHECK(surface < std::numbers::pi * 100 * 1.075 * 1.075);
  for (const auto& p : mesh.nodes) CHECK(p.norm() <= 10.0 * 1.075);
  for (const auto& f : mesh.border)
    for (int n : f.nodes) {
      CHECK(mesh.nodes[n].norm() >= 10.0 * (1 - 1e-12));
      CHECK(mesh.nodes[n].norm() <= 10.0 * 1.075);
    }
  // Every cell is a proper hexahedron, at every size (det J > 0 at the Gauss points).
  for (int n : {4, 8, 16, 32, 64}) {
    const HemisphereMesh m = make_hemisphere_mesh(10.0, n);
    double volume = 0;
    for (const auto& e : m.elements) {
      ElementNodes x;
      for (int i = 0; i < 8; ++i) x.row(i) = m.nodes[e[i]];
      volume += hex8_lumped_mass(x, 1.0).sum();  // throws on an inverted cell
    }
    INFO(n << " cells across");
    CHECK(volume > 2.0 / 3.0 * std::numbers::pi * 1000 * 0.9);
  }
}

TEST_CASE("assembly: mass is the ground's, and a rigid shift meets only the border springs") {
  const Material m{200, 400, 1800, 0.02};
  const FiniteElementModel model = assemble(make_hemisphere_mesh(6.0, 8), SoilProfile({}, m));
  double volume = 0;
  for (const auto& e : model.mesh.elements) {
    ElementNodes x;
    for (int i = 0; i < 8; ++i) x.row(i) = model.mesh.nodes[e[i]];
    volume += hex8_lumped_mass(x, 1.0).sum();
  }
  CHECK(model.lumped_mass.sum() == Approx(3 * 1800 * volume));
  // Elements carry no force in a rigid translation: the resultant is the border springs'.
  Eigen::VectorXd u(model.dofs());
  for (int i = 0; i < model.dofs(); ++i) u[i] = i % 3 == 2 ? 1e-3 : 0.0;
  const Eigen::VectorXd f = model.stiffness * u;
  double expected = 0, total = 0;
  for (const BorderNode& b : model.border)
    expected += (b.stiffness() * Eigen::Vector3d(0, 0, 1e-3)).z();
  for (int i = 2; i < model.dofs(); i += 3) total += f[i];
  CHECK(total == Approx(expected).epsilon(1e-9));
  CHECK((Eigen::MatrixXd(model.stiffness) - Eigen::MatrixXd(model.stiffness).transpose()).norm() <
        1e-9 * Eigen::MatrixXd(model.stiffness).norm());
  // The border's areas add up to the curved surface's (between the hemisphere's 2 pi R^2
  // and the cube-like bulge's), and its normals point outwards.
  double area = 0;
  for (const BorderNode& b : model.border) {
    area += b.area;
    CHECK(b.normal.dot(model.mesh.nodes[b.node]) > 0);
  }
  CHECK(area > 2 * std::numbers::pi * 36 * 0.98);
  CHECK(area < 2 * std::numbers::pi * 36 * 1.25);
}

TEST_CASE("static settlement under a surface load follows Boussinesq within 5 %") {
  // w(r) = P (1 - nu) / (2 pi G r) on the surface of an elastic half-space under a point load.
  const double cs = 200, nu = 1.0 / 3.0, rho = 1800;
  const Material m{cs, Material::pressure_speed_from(cs, nu), rho, 0.02};
  const FiniteElementModel model = assemble(make_hemisphere_mesh(8.0, 32), SoilProfile({}, m));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  const double P = 10e3;
  SurfaceLoadIntegrator(model.mesh.surface).add({0, 0, 0.15, 0.15, P, 0, 0}, f);
  const Eigen::VectorXd u = solve_static(model, f);
  const double G = rho * cs * cs;
  for (double r : {1.0, 2.0, 3.0}) {
    int node = -1;  // the surface node at (r, 0): cells are exactly 0.5 m along the axes
    for (std::size_t i = 0; i < model.mesh.nodes.size(); ++i)
      if ((model.mesh.nodes[i] - Eigen::Vector3d(r, 0, 0)).norm() < 1e-9)
        node = static_cast<int>(i);
    REQUIRE(node >= 0);
    const double expected = P * (1 - nu) / (2 * std::numbers::pi * G * r);
    INFO("r = " << r << " m: settlement " << -u[3 * node + 2] << " m, Boussinesq " << expected
                << " m");
    CHECK(-u[3 * node + 2] == Approx(expected).epsilon(0.05));
  }
}

namespace {

using Stepper = void (*)(const FiniteElementModel&, const RayleighDamping&, double, double,
                         const std::function<void(double, Eigen::VectorXd&)>&,
                         const std::function<void(const ExplicitState&)>&, const Eigen::VectorXd&);

void check_lamb(Stepper run, bool implicit) {
  // A vertical Hann pulse P sin^2(pi t / T) on a small patch of a homogeneous half-space with
  // nu = 1/4, where c_R = 0.9194 c_s in closed form. The Rayleigh pulse's peak moves from 4 m to
  // 7 m at c_R; no receiver moves before the P wave can reach it.
  const Material m{100, Material::pressure_speed_from(100, 0.25), 2000, 0.0};
  const FiniteElementModel model = assemble(make_hemisphere_mesh(10.0, 40), SoilProfile({}, m));
  const RayleighDamping undamped{0, 0};
  const double dt = implicit ? 1e-3 : stable_time_step(model, undamped), T = 0.1;
  Eigen::VectorXd pulse = Eigen::VectorXd::Zero(model.dofs());
  SurfaceLoadIntegrator(model.mesh.surface).add({0, 0, 0.25, 0.25, 1000, 0, 0}, pulse);
  std::vector<int> receivers;
  for (double r : {4.0, 7.0})
    for (std::size_t i = 0; i < model.mesh.nodes.size(); ++i)
      if ((model.mesh.nodes[i] - Eigen::Vector3d(r, 0, 0)).norm() < 1e-9)
        receivers.push_back(static_cast<int>(i));
  REQUIRE(receivers.size() == 2);
  std::vector<double> peak(2, 0), peak_time(2, 0);
  std::vector<std::vector<std::pair<double, double>>> history(2);
  run(
      model, undamped, dt, 0.17,
      [&](double t, Eigen::VectorXd& f) {
        if (t < T) f = pulse * std::pow(std::sin(std::numbers::pi * t / T), 2);
      },
      [&](const ExplicitState& s) {
        for (int k = 0; k < 2; ++k) {
          const double uz = s.u[3 * receivers[k] + 2];
          history[k].emplace_back(s.t, uz);
          if (uz < peak[k]) peak[k] = uz, peak_time[k] = s.t;
        }
      },
      Eigen::VectorXd());
  const double c_rayleigh = 0.919402 * 100;  // root of the Rayleigh equation for nu = 1/4
  const double speed = 3.0 / (peak_time[1] - peak_time[0]);
  INFO("Rayleigh peak at " << peak_time[0] << " s (4 m) and " << peak_time[1]
                           << " s (7 m): " << speed << " m/s");
  CHECK(speed == Approx(c_rayleigh).epsilon(0.02));
  for (int k = 0; k < 2; ++k) {
    const double r = k == 0 ? 4.0 : 7.0, p_arrival = (r - 0.25) / m.pressure_wave_speed;
    for (const auto& [t, uz] : history[k])
      if (t < 0.9 * p_arrival) CHECK(std::abs(uz) < 1e-3 * std::abs(peak[k]));
  }
}

}  // namespace

TEST_CASE("explicit scheme: Lamb's problem gives the Rayleigh wave speed, no motion before P") {
  check_lamb(run_explicit, false);
}

TEST_CASE("Newmark scheme: Lamb's problem gives the Rayleigh wave speed, no motion before P") {
  check_lamb(run_newmark, true);
}

TEST_CASE("soilfe runs a pulse end to end: PPV falls with distance, files complete") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bumpwave-soilfe-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.json") << R"({
    "site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
    "domain": {"radius": 10},
    "resolution": {"fmax": 20},
    "time": {"duration": 0.12, "scheme": "explicit"},
    "load": {"pulse": {"kind": "hann", "amplitude": 10000, "duration": 0.04}},
    "receivers": {"line": {"distances": [2, 4, 8]}}
  })";
  const std::string command = std::string(SOILFE) + " " + (dir / "run.json").string() + " --out " +
                              (dir / "out").string() + " >/dev/null 2>&1";
  REQUIRE(WEXITSTATUS(std::system(command.c_str())) == 0);
  std::ifstream in(dir / "out" / "ppv.csv");
  std::string line;
  std::getline(in, line);
  CHECK(line == "receiver,x,y,distance,ppv_x,ppv_y,ppv_z,ppv");
  std::vector<double> ppv;
  while (std::getline(in, line)) ppv.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  REQUIRE(ppv.size() == 3);
  CHECK(ppv[0] > ppv[1]);
  CHECK(ppv[1] > ppv[2]);
  CHECK(ppv[2] > 0);
  CHECK(std::filesystem::file_size(dir / "out" / "receivers.csv") > 1000);
  CHECK(std::filesystem::file_size(dir / "out" / "spectra.csv") > 1000);
  CHECK(std::filesystem::file_size(dir / "out" / "third_octaves.csv") > 100);
  std::filesystem::remove_all(dir);
}
