// Moving patch loads onto a surface mesh: the resultant and its centre are exact, the nodal
// forces follow the patch smoothly across face boundaries, and a patch off the mesh is refused.
#include "loads/surface_load.h"

#include <catch2/catch.hpp>

using namespace soil;

namespace {

// A surface of n x n square faces of size h from the origin, slightly distorted inside.
std::vector<SurfaceFace> grid(int n, double h, std::vector<Eigen::Vector2d>& nodes) {
  nodes.clear();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Eigen::Vector2d p(i * h, j * h);
      if (i > 0 && i < n && j > 0 && j < n)
        p += Eigen::Vector2d(0.1 * h * ((i + j) % 2), -0.05 * h * (i % 3 == 0));
      nodes.push_back(p);
    }
  std::vector<SurfaceFace> faces;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      SurfaceFace f{{a, a + 1, a + n + 2, a + n + 1}, {}};
      for (int k = 0; k < 4; ++k) f.corner[k] = nodes[f.nodes[k]];
      faces.push_back(f);
    }
  return faces;
}

}  // namespace

TEST_CASE("a patch's nodal forces add up to its resultant, centred where it is") {
  std::vector<Eigen::Vector2d> nodes;
  const SurfaceLoadIntegrator surface(grid(10, 0.5, nodes));
  for (double x : {1.3, 2.51, 3.74}) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * nodes.size());
    surface.add({x, 2.2, 0.16, 0.15, 24000, -1500, 300}, f);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    double moment_x = 0, moment_y = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      total += f.segment<3>(3 * i);
      moment_x += f[3 * i + 2] * nodes[i].x(), moment_y += f[3 * i + 2] * nodes[i].y();
    }
    INFO("x = " << x);
    CHECK(total.z() == Approx(-24000).epsilon(1e-12));
    CHECK(total.x() == Approx(-1500).epsilon(1e-12));
    CHECK(total.y() == Approx(300).epsilon(1e-12));
    // Bilinear shape functions reproduce x and y, so the load's centre is kept exactly.
    CHECK(moment_x / total.z() == Approx(x).epsilon(1e-12));
    CHECK(moment_y / total.z() == Approx(2.2).epsilon(1e-12));
  }
}

TEST_CASE("nodal forces change continuously as the patch moves across faces") {
  std::vector<Eigen::Vector2d> nodes;
  const SurfaceLoadIntegrator surface(grid(8, 0.5, nodes));
  const int watched = 4 * 9 + 4;  // an interior node near (2, 2)
  double previous = 0, worst_jump = 0;
  const double step = 0.002;
  for (double x = 1.0; x <= 3.0; x += step) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * nodes.size());
    surface.add({x, 2.0, 0.16, 0.15, 24000, 0, 0}, f);
    if (x > 1.0) worst_jump = std::max(worst_jump, std::abs(f[3 * watched + 2] - previous));
    previous = f[3 * watched + 2];
  }
  // Moving 2 mm changes the node's share by a small fraction of the load: no jumps (a load
  // lumped to the nearest node would move all 24 kN at once).
  CHECK(worst_jump < 0.02 * 24000);
}

TEST_CASE("a patch that leaves the surface mesh is refused") {
  std::vector<Eigen::Vector2d> nodes;
  const SurfaceLoadIntegrator surface(grid(4, 0.5, nodes));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * nodes.size());
  CHECK_THROWS_WITH(surface.add({1.95, 1.0, 0.16, 0.15, 1000, 0, 0}, f),
                    Catch::Contains("leaves the surface mesh"));
}
