// The hemisphere mesh against checks by hand, and soilfe's command line end to end.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>

#include "loads/surface_load.h"
#include "mesh/hemisphere_mesh.h"
#include "mesh/hex8_element.h"
#include "output/receivers.h"

using namespace soil;

namespace {

MeshSpec spec(double radius, double size, Eigen::Vector2d centre = Eigen::Vector2d::Zero()) {
  MeshSpec s;
  s.radius = radius, s.element_size = size, s.centre = centre;
  return s;
}

double volume_of(const HexMesh& m) {
  double volume = 0;
  for (const auto& e : m.elements) {
    ElementNodes x;
    for (int i = 0; i < 8; ++i) x.row(i) = m.nodes[e[i]];
    volume += hex8_lumped_mass(x, 1.0).sum();  // throws on an inverted cell
  }
  return volume;
}

}  // namespace

TEST_CASE("hemisphere mesh: a half-ball with a flat top, a spherical border, proper cells") {
  const double pi = std::numbers::pi;
  for (double size : {2.5, 1.0, 0.5}) {
    const Eigen::Vector2d c(3, -1);
    const HexMesh mesh = make_hemisphere_mesh(spec(10.0, size, c));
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
std::map<std::array<int, 4>, int> face_counts(const HexMesh& m) {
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
  const HexMesh a = make_hemisphere_mesh(plain), b = make_hemisphere_mesh(split);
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
  auto width_across_at = [](const HexMesh& m, double x, double y) {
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
  const HexMesh a = make_hemisphere_mesh(small), b = make_hemisphere_mesh(large);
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
  const HexMesh mesh = make_hemisphere_mesh(s);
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
  const HexMesh half = make_hemisphere_mesh(s);
  CHECK(volume_of(half) == Approx(volume_of(mesh) / 2).epsilon(1e-9));
  CHECK(!half.symmetry_nodes.empty());
  for (int n : half.symmetry_nodes) CHECK(half.nodes[n].y() == 0);
  for (const auto& p : half.nodes) CHECK(p.y() >= 0);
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
  CHECK(checked == 3);                            // the check says the run would be refused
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
  CHECK(line == "receiver,x_m,y_m,distance_m,ppv_x_m_s,ppv_y_m_s,ppv_z_m_s,ppv_m_s");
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
