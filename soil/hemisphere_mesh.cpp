#include "hemisphere_mesh.h"

#include <cmath>
#include <stdexcept>

namespace soil {
namespace {

// The spherified-cube map of [-1, 1]^3 onto the unit ball, blended with the identity by
// `sphericity`: fully spherified, the cells at the cube's eight corners are flattened to
// nothing, so the border is kept a little short of a sphere there.
Eigen::Vector3d to_ball(const Eigen::Vector3d& c, double sphericity) {
  const double x2 = c.x() * c.x(), y2 = c.y() * c.y(), z2 = c.z() * c.z();
  const Eigen::Vector3d ball(c.x() * std::sqrt(1 - y2 / 2 - z2 / 2 + y2 * z2 / 3),
                             c.y() * std::sqrt(1 - z2 / 2 - x2 / 2 + z2 * x2 / 3),
                             c.z() * std::sqrt(1 - x2 / 2 - y2 / 2 + x2 * y2 / 3));
  return (1 - sphericity) * c + sphericity * ball;
}

}  // namespace

int cells_for(double radius, double element_size) {
  const int n = static_cast<int>(std::ceil(2 * radius / element_size));
  return std::max(4, n + (n % 2));
}

HemisphereMesh make_hemisphere_mesh(double radius, int n) {
  if (n < 4 || n % 2)
    throw std::invalid_argument("hemisphere mesh: cells across must be even and at least 4");
  const int m = n / 2;  // layers from the bottom (k = 0, z = -1) to the surface (k = m)
  HemisphereMesh mesh;
  mesh.radius = radius;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= m; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Eigen::Vector3d cube(-1 + 2.0 * i / n, -1 + 2.0 * j / n,
                                   -1 + static_cast<double>(k) / m);
        mesh.nodes.push_back(radius * to_ball(cube, 0.9));
      }
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        mesh.elements.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                 id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                 id(i, j + 1, k + 1)});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      SurfaceFace f{{id(i, j, m), id(i + 1, j, m), id(i + 1, j + 1, m), id(i, j + 1, m)}, {}};
      for (int c = 0; c < 4; ++c) f.corner[c] = mesh.nodes[f.nodes[c]].head<2>();
      mesh.surface.push_back(f);
    }
  // The sphere: the cube's bottom and its four sides.
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      mesh.border.push_back({{id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)}});
  for (int k = 0; k < m; ++k)
    for (int t = 0; t < n; ++t) {
      mesh.border.push_back({{id(0, t, k), id(0, t, k + 1), id(0, t + 1, k + 1), id(0, t + 1, k)}});
      mesh.border.push_back({{id(n, t, k), id(n, t + 1, k), id(n, t + 1, k + 1), id(n, t, k + 1)}});
      mesh.border.push_back({{id(t, 0, k), id(t + 1, 0, k), id(t + 1, 0, k + 1), id(t, 0, k + 1)}});
      mesh.border.push_back({{id(t, n, k), id(t, n, k + 1), id(t + 1, n, k + 1), id(t + 1, n, k)}});
    }
  return mesh;
}

}  // namespace soil
