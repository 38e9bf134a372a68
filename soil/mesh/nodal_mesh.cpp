#include "mesh/nodal_mesh.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace soil {
namespace {

// Finds points that coincide (to round-off of the trilinear maps) among those seen so far.
class PointIndex {
 public:
  explicit PointIndex(double scale) : cell_(1e-6 * scale), tolerance_(1e-9 * scale) {}

  // The index of a point within the tolerance of p, or -1.
  int find(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) const {
    long lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = static_cast<long>(std::floor((p[d] - tolerance_) / cell_));
      hi[d] = static_cast<long>(std::floor((p[d] + tolerance_) / cell_));
    }
    for (long a = lo[0]; a <= hi[0]; ++a)
      for (long b = lo[1]; b <= hi[1]; ++b)
        for (long c = lo[2]; c <= hi[2]; ++c)
          if (auto it = cells_.find(key(a, b, c)); it != cells_.end())
            for (int i : it->second)
              if ((points[i] - p).squaredNorm() <= tolerance_ * tolerance_) return i;
    return -1;
  }
  void insert(const Eigen::Vector3d& p, int index) {
    cells_[key(static_cast<long>(std::floor(p.x() / cell_)),
               static_cast<long>(std::floor(p.y() / cell_)),
               static_cast<long>(std::floor(p.z() / cell_)))]
        .push_back(index);
  }

 private:
  static std::size_t key(long a, long b, long c) {
    return static_cast<std::size_t>(a) * 73856093u ^ static_cast<std::size_t>(b) * 19349663u ^
           static_cast<std::size_t>(c) * 83492791u;
  }
  double cell_, tolerance_;
  std::unordered_map<std::size_t, std::vector<int>> cells_;
};

}  // namespace

Eigen::Vector3d bilinear_point(const std::array<Eigen::Vector3d, 4>& x, double s, double t,
                               Eigen::Vector3d* ds, Eigen::Vector3d* dt) {
  if (ds) *ds = 0.25 * (-(1 - t) * x[0] + (1 - t) * x[1] + (1 + t) * x[2] - (1 + t) * x[3]);
  if (dt) *dt = 0.25 * (-(1 - s) * x[0] - (1 + s) * x[1] + (1 + s) * x[2] + (1 - s) * x[3]);
  return 0.25 * ((1 - s) * (1 - t) * x[0] + (1 + s) * (1 - t) * x[1] + (1 + s) * (1 + t) * x[2] +
                 (1 - s) * (1 + t) * x[3]);
}

Eigen::Vector3d NodalMesh::position(int e, const Eigen::Vector3d& r) const {
  static constexpr int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                     {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int a = 0; a < 8; ++a)
    x += 0.125 * (1 + sign[a][0] * r[0]) * (1 + sign[a][1] * r[1]) * (1 + sign[a][2] * r[2]) *
         hex.nodes[hex.elements[e][a]];
  return x;
}

Eigen::Matrix3d NodalMesh::jacobian(int e, const Eigen::Vector3d& r) const {
  static constexpr int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                     {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 8; ++a) {
    const double f[3] = {1 + sign[a][0] * r[0], 1 + sign[a][1] * r[1], 1 + sign[a][2] * r[2]};
    const Eigen::Vector3d dN(0.125 * sign[a][0] * f[1] * f[2], 0.125 * sign[a][1] * f[0] * f[2],
                             0.125 * sign[a][2] * f[0] * f[1]);
    J += hex.nodes[hex.elements[e][a]] * dN.transpose();
  }
  return J;
}

NodalMesh make_nodal_mesh(HexMesh hex, int order) {
  NodalMesh m;
  m.basis = make_gll_basis(order);
  m.hex = std::move(hex);
  const int n = order + 1;
  const auto& x = m.basis.points;
  PointIndex index(std::max(m.hex.radius, 1.0));
  m.nodes = m.hex.nodes;
  for (int i = 0; i < static_cast<int>(m.nodes.size()); ++i) index.insert(m.nodes[i], i);
  auto node_at = [&](const Eigen::Vector3d& p) {
    int id = index.find(p, m.nodes);
    if (id < 0) {
      id = static_cast<int>(m.nodes.size());
      m.nodes.push_back(p);
      index.insert(p, id);
    }
    return id;
  };
  m.element_nodes.reserve(m.hex.elements.size() * n * n * n);
  for (int e = 0; e < m.elements(); ++e)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          m.element_nodes.push_back(node_at(m.position(e, {x[i], x[j], x[k]})));
  // Faces' nodes are all there already: looked up, never added.
  auto face_nodes = [&](const std::array<int, 4>& corners) {
    std::array<Eigen::Vector3d, 4> c;
    for (int a = 0; a < 4; ++a) c[a] = m.hex.nodes[corners[a]];
    std::vector<int> ids;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int id = index.find(bilinear_point(c, x[i], x[j]), m.nodes);
        if (id < 0) throw std::logic_error("spectral mesh: a face node belongs to no element");
        ids.push_back(id);
      }
    return ids;
  };
  for (const SurfaceFace& f : m.hex.surface) m.surface_nodes.push_back(face_nodes(f.nodes));
  for (const BorderFace& f : m.hex.border) m.border_nodes.push_back(face_nodes(f.nodes));
  if (!m.hex.symmetry_nodes.empty())
    for (int i = 0; i < static_cast<int>(m.nodes.size()); ++i)
      if (std::abs(m.nodes[i].y() - m.hex.centre.y()) <= 1e-9 * m.hex.radius)
        m.symmetry_nodes.push_back(i);
  m.hanging = find_hanging_nodes(m, &m.hanging_vertices);
  return m;
}

long gll_node_count(const HexMesh& m, int p) {
  std::set<std::array<int, 2>> edges;
  std::set<std::array<int, 4>> faces;
  static constexpr int edge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                      {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  static constexpr int face[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                     {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& e : m.elements) {
    for (const auto& [a, b] : edge) edges.insert({std::min(e[a], e[b]), std::max(e[a], e[b])});
    for (const auto& f : face) {
      std::array<int, 4> key{e[f[0]], e[f[1]], e[f[2]], e[f[3]]};
      std::sort(key.begin(), key.end());
      faces.insert(key);
    }
  }
  const long k = p - 1;
  return static_cast<long>(m.nodes.size()) + static_cast<long>(edges.size()) * k +
         static_cast<long>(faces.size()) * k * k + static_cast<long>(m.elements.size()) * k * k * k;
}

}  // namespace soil
