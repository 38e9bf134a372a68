// The hemisphere mesh and the assembled ground model against checks by hand.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>

#include "explicit_stepper.h"
#include "finite_element_model.h"
#include "hex8_element.h"
#include "newmark_stepper.h"
#include "receivers.h"
#include "sparse_product.h"
#include "surface_load.h"

using namespace soil;

namespace {

MeshSpec spec(double radius, double size, Eigen::Vector2d centre = Eigen::Vector2d::Zero()) {
  MeshSpec s;
  s.radius = radius, s.element_size = size, s.centre = centre;
  return s;
}

double volume_of(const HemisphereMesh& m) {
  double volume = 0;
  for (const auto& e : m.elements) {
    ElementNodes x;
    for (int i = 0; i < 8; ++i) x.row(i) = m.nodes[e[i]];
    volume += hex8_lumped_mass(x, 1.0).sum();  // throws on an inverted cell
  }
  return volume;
}

// A nodal field's z component at a surface point, by the face's bilinear interpolation.
double surface_uz(const FiniteElementModel& model, const Eigen::VectorXd& u, double x, double y) {
  const SurfaceLoadIntegrator surface(model.mesh.surface);
  double xi = 0, eta = 0;
  const int f = surface.locate({x, y}, xi, eta);
  REQUIRE(f >= 0);
  const Eigen::Vector4d N = 0.25 * Eigen::Vector4d((1 - xi) * (1 - eta), (1 + xi) * (1 - eta),
                                                   (1 + xi) * (1 + eta), (1 - xi) * (1 + eta));
  double uz = 0;
  for (int k = 0; k < 4; ++k) uz += N[k] * u[3 * model.mesh.surface[f].nodes[k] + 2];
  return uz;
}

}  // namespace

TEST_CASE("hemisphere mesh: a half-ball with a flat top, a spherical border, proper cells") {
  const double pi = std::numbers::pi;
  for (double size : {2.5, 1.0, 0.5}) {
    const Eigen::Vector2d c(3, -1);
    const HemisphereMesh mesh = make_hemisphere_mesh(spec(10.0, size, c));
    const Eigen::Vector3d c3(3, -1, 0);
    INFO("element size " << size);
    for (const auto& p : mesh.nodes) {
      CHECK((p - c3).norm() <= 10.0 * (1 + 1e-12));
      CHECK(p.z() <= 0);
    }
    for (const auto& f : mesh.border)
      for (int n : f.nodes) CHECK((mesh.nodes[n] - c3).norm() == Approx(10.0));
    double surface = 0;
    for (const auto& f : mesh.surface) {
      for (int n : f.nodes) CHECK(mesh.nodes[n].z() == 0);
      const Eigen::Vector2d a = f.corner[2] - f.corner[0], b = f.corner[3] - f.corner[1];
      const double signed_area = 0.5 * (a.x() * b.y() - a.y() * b.x());
      CHECK(signed_area > 0);  // counter-clockwise from above
      surface += signed_area;
    }
    // Inscribed polyhedra: a little short of the disk and of the half-ball, converging.
    const double chord = 1 - std::cos(2.6 * size / 10.0);
    CHECK(surface < pi * 100);
    CHECK(surface > pi * 100 * (1 - chord));
    const double volume = volume_of(mesh);
    CHECK(volume < 2.0 / 3.0 * pi * 1000);
    CHECK(volume > 2.0 / 3.0 * pi * 1000 * (1 - 1.5 * chord));
  }
}

// Faces as sorted node quadruples, counted: a conforming mesh has each inner face twice.
std::map<std::array<int, 4>, int> face_counts(const HemisphereMesh& m) {
  static constexpr int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                      {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::array<int, 4>, int> count;
  for (const auto& e : m.elements)
    for (const auto& f : faces) {
      std::array<int, 4> key{e[f[0]], e[f[1]], e[f[2]], e[f[3]]};
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  return count;
}

TEST_CASE("hemisphere mesh: cells under a wheel track split across it, the mesh conforming") {
  MeshSpec plain = spec(16.0, 2.0);
  plain.half = true;
  MeshSpec split = plain;
  split.path_split = 2;
  split.path_bands = {{0.7, 1.3}};  // one track at y = 1 m, in the core's first column
  const HemisphereMesh a = make_hemisphere_mesh(plain), b = make_hemisphere_mesh(split);
  // The same half-ball, its inscribed border a little finer where the split columns reach it.
  CHECK(volume_of(b) > volume_of(a));
  CHECK(volume_of(b) < std::numbers::pi * 2.0 / 3.0 * 16 * 16 * 16 / 2);
  // Every face is shared by two cells or lies on the surface, the border or the plane.
  std::size_t loose = 0;
  for (const auto& [face, n] : face_counts(b)) {
    CHECK(n <= 2);
    if (n == 2) continue;
    bool surface = true, border = true, plane = true;
    for (int node : face) {
      const Eigen::Vector3d& p = b.nodes[node];
      surface = surface && p.z() == 0;
      border = border && std::abs(p.norm() - 16.0) < 1e-9;
      plane = plane && std::abs(p.y()) < 1e-12;
    }
    loose += !(surface || border || plane);
  }
  CHECK(loose == 0);
  // Surface cells over the band are half as wide across it; away from it, as before.
  auto width_across_at = [](const HemisphereMesh& m, double x, double y) {
    const SurfaceLoadIntegrator surface(m.surface);
    double xi = 0, eta = 0;
    const int f = surface.locate({x, y}, xi, eta);
    REQUIRE(f >= 0);
    double lo = 1e9, hi = -1e9;
    for (const auto& c : m.surface[f].corner) lo = std::min(lo, c.y()), hi = std::max(hi, c.y());
    return hi - lo;
  };
  CHECK(width_across_at(b, 0.3, 1.0) == Approx(width_across_at(a, 0.3, 1.0) / 2));
  CHECK(width_across_at(b, 0.3, 5.0) == Approx(width_across_at(a, 0.3, 5.0)));
  CHECK(b.elements.size() > a.elements.size());
}

TEST_CASE("hemisphere mesh: a larger domain of the same blend radius holds the smaller's cells") {
  // The border test compares two domains: inside the smaller, the larger must be the same mesh.
  MeshSpec small = spec(6.0, 0.5), large = spec(12.0, 0.5);
  small.core_fraction = 2.7 / 6.0, large.core_fraction = 2.7 / 12.0, large.blend_radius = 6.0;
  const HemisphereMesh a = make_hemisphere_mesh(small), b = make_hemisphere_mesh(large);
  std::vector<std::array<double, 3>> inside;
  for (const auto& p : b.nodes)
    if (p.norm() <= 6.0 * (1 + 1e-12)) inside.push_back({p.x(), p.y(), p.z()});
  std::vector<std::array<double, 3>> all;
  for (const auto& p : a.nodes) all.push_back({p.x(), p.y(), p.z()});
  std::sort(inside.begin(), inside.end()), std::sort(all.begin(), all.end());
  CHECK(inside == all);  // bit for bit
  // Beyond the blend radius, spherical layers of the element size (0.5 m) reach the border.
  for (const auto& f : b.border)
    for (int n : f.nodes) CHECK(b.nodes[n].norm() == Approx(12.0));
  CHECK(b.elements.size() > a.elements.size() + a.border.size() * 11);
  MeshSpec bad = large;
  bad.blend_radius = 13;
  CHECK_THROWS_AS(make_hemisphere_mesh(bad), std::invalid_argument);
}

TEST_CASE("hemisphere mesh: node planes on the layer interfaces, half meshes on the plane") {
  MeshSpec s = spec(12.0, 0.5);
  s.interfaces = {1.3, 2.05};
  const HemisphereMesh mesh = make_hemisphere_mesh(s);
  // No core element straddles an interface.
  for (const auto& e : mesh.elements) {
    double top = -1e9, bottom = 1e9;
    bool in_core = true;
    for (int n : e) {
      const Eigen::Vector3d& p = mesh.nodes[n];
      top = std::max(top, p.z()), bottom = std::min(bottom, p.z());
      in_core = in_core && std::abs(p.x()) <= mesh.core_half_width + 1e-9 &&
                std::abs(p.y()) <= mesh.core_half_width + 1e-9;
    }
    if (!in_core) continue;
    for (double d : s.interfaces) CHECK_FALSE((top > -d + 1e-9 && bottom < -d - 1e-9));
  }
  s.half = true;
  const HemisphereMesh half = make_hemisphere_mesh(s);
  CHECK(volume_of(half) == Approx(volume_of(mesh) / 2).epsilon(1e-9));
  CHECK(!half.symmetry_nodes.empty());
  for (int n : half.symmetry_nodes) CHECK(half.nodes[n].y() == 0);
  for (const auto& p : half.nodes) CHECK(p.y() >= 0);
}

TEST_CASE("assembly: mass is the ground's, and a rigid shift meets only the border springs") {
  const Material m{200, 400, 1800, 0.02};
  const FiniteElementModel model =
      assemble(make_hemisphere_mesh(spec(6.0, 1.5)), SoilProfile({}, m));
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
  // Exactly symmetric, bit for bit: the explicit kernel reads K's columns as its rows.
  CHECK((Eigen::MatrixXd(model.stiffness) - Eigen::MatrixXd(model.stiffness).transpose()).norm() ==
        0.0);
  // The kernel against Eigen's product, for a few cases at once and past the unrolled ones.
  for (int cases : {1, 3, 9}) {
    const CaseMatrix X = Eigen::MatrixXd::Random(model.dofs(), cases);
    CaseMatrix Y;
    multiply_symmetric(model.stiffness, X, Y);
    const Eigen::MatrixXd expected = model.stiffness * Eigen::MatrixXd(X);
    CHECK((Eigen::MatrixXd(Y) - expected).norm() <= 1e-12 * expected.norm());
  }
  // The border's areas add up to the hemisphere's 2 pi R^2 (inscribed faces), and its
  // normals point outwards.
  double area = 0;
  for (const BorderNode& b : model.border) {
    area += b.area;
    CHECK(b.normal.dot(model.mesh.nodes[b.node]) > 0);
  }
  CHECK(area > 2 * std::numbers::pi * 36 * 0.95);
  CHECK(area < 2 * std::numbers::pi * 36);
}

TEST_CASE("static settlement under a surface load follows Boussinesq within 2 % (bar: 5 %)") {
  // w(r) = P (1 - nu) / (2 pi G r) on the surface of an elastic half-space under a point load.
  // The infinite elements carry the ground beyond R = 8 m (measured: +1.2, -0.1, -0.3 % at 1,
  // 2, 3 m; with the springs of the time steppers instead, Deeks and Randolph's, +2.4, +1.6,
  // +0.6 %). The error left is the patch's and the mesh's.
  const double cs = 200, nu = 1.0 / 3.0, rho = 1800;
  const Material m{cs, Material::pressure_speed_from(cs, nu), rho, 0.02};
  const FiniteElementModel model =
      assemble(make_hemisphere_mesh(spec(8.0, 0.5)), SoilProfile({}, m));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  const double P = 10e3;
  SurfaceLoadIntegrator(model.mesh.surface).add({0, 0, 0.15, 0.15, P, 0, 0}, f);
  const Eigen::VectorXd u = solve_static(model, f);
  const double G = rho * cs * cs;
  for (double r : {1.0, 2.0, 3.0}) {
    const double w = -surface_uz(model, u, r, 0),
                 expected = P * (1 - nu) / (2 * std::numbers::pi * G * r);
    INFO("r = " << r << " m: settlement " << w << " m, Boussinesq " << expected << " m");
    CHECK(w == Approx(expected).epsilon(0.02));
  }
}

namespace {

using Stepper =
    std::function<void(const FiniteElementModel&, const RayleighDamping&, double, double,
                       const CaseForces&, const StateSampler&, const CaseMatrix&)>;

void check_lamb(Stepper run, bool implicit) {
  // A vertical Hann pulse P sin^2(pi t / T) on a small patch of a homogeneous half-space with
  // nu = 1/4, where c_R = 0.9194 c_s in closed form. The Rayleigh pulse's peak moves from 4 m to
  // 7 m at c_R; no receiver moves before the P wave can reach it.
  const Material m{100, Material::pressure_speed_from(100, 0.25), 2000, 0.0};
  const FiniteElementModel model =
      assemble(make_hemisphere_mesh(spec(10.0, 0.5)), SoilProfile({}, m));
  const RayleighDamping undamped{0, 0};
  const double dt = implicit ? 1e-3 : stable_time_step(model, undamped), T = 0.1;
  const SurfaceLoadIntegrator surface(model.mesh.surface);
  Eigen::VectorXd pulse = Eigen::VectorXd::Zero(model.dofs());
  surface.add({0, 0, 0.25, 0.25, 1000, 0, 0}, pulse);
  // Two load cases stepped together, the second 2.5 times the first: linear, so 2.5 times
  // the response, to rounding.
  Receivers receivers(surface, {{4.0, 0.0}, {7.0, 0.0}}), scaled = receivers;
  run(
      model, undamped, dt, 0.17,
      [&](double t, CaseMatrix& f) {
        if (t >= T) return;
        f.col(0) = pulse * std::pow(std::sin(std::numbers::pi * t / T), 2);
        f.col(1) = 2.5 * f.col(0);
      },
      [&](const SteppingState& s) {
        receivers.record(s.t, s.u, s.v, 0), scaled.record(s.t, s.u, s.v, 1);
      },
      CaseMatrix::Zero(model.dofs(), 2));
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < receivers.times().size(); ++i)
      CHECK((scaled.motion(k)[i] - 2.5 * receivers.motion(k)[i]).norm() <=
            1e-12 * (1 + scaled.motion(k)[i].norm()));
  std::vector<double> peak(2, 0), peak_time(2, 0);
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < receivers.times().size(); ++i)
      if (const double uz = receivers.motion(k)[i][2]; uz < peak[k])
        peak[k] = uz, peak_time[k] = receivers.times()[i];
  const double c_rayleigh = 0.919402 * 100;  // root of the Rayleigh equation for nu = 1/4
  const double speed = 3.0 / (peak_time[1] - peak_time[0]);
  INFO("Rayleigh peak at " << peak_time[0] << " s (4 m) and " << peak_time[1]
                           << " s (7 m): " << speed << " m/s");
  CHECK(speed == Approx(c_rayleigh).epsilon(0.02));
  for (int k = 0; k < 2; ++k) {
    const double r = k == 0 ? 4.0 : 7.0, p_arrival = (r - 0.25) / m.pressure_wave_speed;
    for (std::size_t i = 0; i < receivers.times().size(); ++i)
      if (receivers.times()[i] < 0.9 * p_arrival)
        CHECK(std::abs(receivers.motion(k)[i][2]) < 1e-3 * std::abs(peak[k]));
  }
}

}  // namespace

TEST_CASE("explicit scheme: Lamb's problem gives the Rayleigh wave speed, no motion before P") {
  check_lamb(run_explicit, false);
}

TEST_CASE("Newmark scheme: Lamb's problem gives the Rayleigh wave speed, no motion before P") {
  check_lamb([](auto&&... a) { run_newmark(a...); }, true);
}

namespace {

// A folder of its own with a small pulse run file in it (receivers at 2, 4, 8 m).
std::filesystem::path pulse_run(const std::string& tag, const std::string& outputs = "") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("bumpwave-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.json") << R"({
    "site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
    "domain": {"radius": 12},
    "resolution": {"fmax": 20},
    "time": {"duration": 0.12, "scheme": "explicit"},
    "load": {"pulse": {"kind": "hann", "amplitude": 10000, "duration": 0.04}},
    "receivers": {"line": {"distances": [2, 4, 8]}})" +
                                         outputs + "}";
  return dir;
}

}  // namespace

TEST_CASE("soilfe refuses an unusable --out before any work") {
  const std::filesystem::path dir = pulse_run("out");
  std::ofstream(dir / "a-file") << "not a folder";
  const std::string command = std::string(SOILFE) + " " + (dir / "run.json").string() + " --out " +
                              (dir / "a-file").string() + " > " + (dir / "log").string() + " 2>&1";
  CHECK(WEXITSTATUS(std::system(command.c_str())) == 1);
  std::ifstream log(dir / "log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("--out") != std::string::npos);
  CHECK(text.find("not a usable folder") != std::string::npos);
  CHECK(text.find("steps of") == std::string::npos);  // nothing was stepped
  std::filesystem::remove_all(dir);
}

TEST_CASE("soilfe estimates a run too large for the machine and refuses it without building it") {
  const std::filesystem::path dir = pulse_run("large");
  std::string text;
  {
    std::ifstream in(dir / "run.json");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  text.replace(text.find("\"radius\": 12"), 12, "\"radius\": 60");
  text.replace(text.find("\"fmax\": 20"), 10, "\"fmax\": 1000");
  std::ofstream(dir / "run.json", std::ios::trunc) << text;
  auto run = [&](const std::string& args) {
    const std::string command = std::string(SOILFE) + " " + (dir / "run.json").string() + " " +
                                args + " > " + (dir / "log").string() + " 2>&1";
    const int status = WEXITSTATUS(std::system(command.c_str()));
    std::ifstream log(dir / "log");
    return std::pair(status, std::string((std::istreambuf_iterator<char>(log)),
                                         std::istreambuf_iterator<char>()));
  };
  const auto [checked, report] = run("--check");  // billions of DOFs: estimated in a moment
  CHECK(checked == 0);
  CHECK_THAT(report, Catch::Contains("estimated, not built") && Catch::Contains("TOO LARGE"));
  const auto [refused, message] = run("--out " + (dir / "out").string());
  CHECK(refused == 1);
  CHECK_THAT(message, Catch::Contains("of memory, more than 80 % of this machine's") &&
                          Catch::Contains("--allow-large"));
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("soilfe runs a pulse end to end: PPV falls with distance, files complete") {
  const std::filesystem::path dir = pulse_run("soilfe", R"(,
    "outputs": {"snapshots": 0.02})");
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
  // Surface snapshots every 0.02 s of 0.12 s, listed in the ParaView collection.
  std::ifstream pvd(dir / "out" / "snapshots" / "surface.pvd");
  int listed = 0;
  for (std::string l; std::getline(pvd, l);) listed += l.find("<DataSet") != std::string::npos;
  CHECK(listed == 6);
  std::ifstream vtu(dir / "out" / "snapshots" / "surface_00003.vtu");
  std::string vtu_text((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  CHECK(vtu_text.find("Name=\"velocity\" NumberOfComponents=\"3\"") != std::string::npos);
  CHECK(vtu_text.find("</VTKFile>") != std::string::npos);
  std::filesystem::remove_all(dir);
}

namespace {

// One node with three DOFs on springs k, mass m, nothing else: u'' + w^2 u = 0.
FiniteElementModel oscillator(double w) {
  FiniteElementModel model;
  model.lumped_mass = Eigen::Vector3d::Ones();
  model.damping_mass = Eigen::Vector3d::Zero();
  Eigen::SparseMatrix<double> k(3, 3), zero(3, 3);
  for (int i = 0; i < 3; ++i) k.insert(i, i) = w * w;
  model.stiffness = k, model.border_damping = zero, model.far_field_static = zero;
  return model;
}

// The displacement history of the free oscillator from u = 1, at rest.
std::vector<double> free_vibration(double w, double dt, double duration, double alpha) {
  std::vector<double> u;
  run_newmark(
      oscillator(w), {0, 0}, dt, duration, [](double, CaseMatrix&) {},
      [&](const SteppingState& s) { u.push_back(s.u(0, 0)); }, CaseMatrix::Ones(3, 1), alpha);
  return u;
}

}  // namespace

TEST_CASE("HHT-alpha: second order, and the highest frequencies damped by (1+a)/(1-a) a step") {
  const double w = 2 * std::numbers::pi;  // one period per second
  for (double alpha : {0.0, -0.1, -0.2, -1.0 / 3.0}) {
    // Second order: halving the step quarters the phase error, read a quarter period past
    // the first (where u crosses zero at its steepest).
    const auto coarse = free_vibration(w, 1.0 / 40, 1.25, alpha);
    const auto fine = free_vibration(w, 1.0 / 80, 1.25, alpha);
    const double e_coarse = std::abs(coarse.back()), e_fine = std::abs(fine.back());
    INFO("alpha " << alpha << ": error at 1.25 periods " << e_coarse << " -> " << e_fine);
    CHECK(e_coarse / e_fine == Approx(4).epsilon(0.1));
    // w dt = 1e5: the principal pair's modulus rho, from D_n = u_n^2 - u_(n-1) u_(n+1), which
    // falls as rho^(2n) once the third root, alpha / (1 + alpha) there, has died out, should be
    // (1 + a) / (1 - a). (At alpha = -1/3 all three have modulus 1/2: no pair to single out.)
    if (alpha < -0.3) continue;
    const auto u = free_vibration(w, 1e5 / w, 80 * 1e5 / w, alpha);
    auto D = [&](std::size_t n) { return u[n] * u[n] - u[n - 1] * u[n + 1]; };
    const std::size_t n = u.size() - 2;
    const double rho = std::pow(std::abs(D(n) / D(n - 20)), 1.0 / 40);
    INFO("alpha " << alpha << ": spectral radius " << rho);
    CHECK(rho == Approx((1 + alpha) / (1 - alpha)).epsilon(1e-3));
  }
  CHECK_THROWS_AS(free_vibration(w, 0.01, 0.1, -0.5), std::invalid_argument);
}
