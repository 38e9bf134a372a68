#include "hanging_nodes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "spectral_mesh.h"

namespace soil {
namespace {

// The hexahedron's faces: the natural coordinate held fixed, its value, the corners.
struct LocalFace {
  int direction, side;
  std::array<int, 4> corners;
};
constexpr LocalFace faces[6] = {{0, -1, {0, 3, 7, 4}}, {0, 1, {1, 2, 6, 5}},  {1, -1, {0, 1, 5, 4}},
                                {1, 1, {3, 2, 6, 7}},  {2, -1, {0, 1, 2, 3}}, {2, 1, {4, 5, 6, 7}}};

// Natural coordinates of point x in element e by Newton's method on the trilinear map; false
// if it does not converge (far outside the cell).
bool natural_coordinates(const SpectralMesh& m, int e, const Eigen::Vector3d& x,
                         Eigen::Vector3d& r) {
  r.setZero();
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d step = m.jacobian(e, r).lu().solve(x - m.position(e, r));
    r += step;
    if (!r.allFinite() || r.cwiseAbs().maxCoeff() > 3) return false;
    if (step.norm() < 1e-13) return true;
  }
  return false;
}

// Whether natural coordinates r lie on face f of the cell (its closure); coordinates within
// the tolerance of +-1 are set to it (so the basis there is exactly one node's).
bool on_face(Eigen::Vector3d& r, const LocalFace& f) {
  constexpr double tolerance = 1e-8;
  for (int d = 0; d < 3; ++d) {
    if (std::abs(std::abs(r[d]) - 1) < tolerance) r[d] = r[d] > 0 ? 1 : -1;
    if (std::abs(r[d]) > 1) return false;
  }
  return r[f.direction] == f.side;
}

// Points in buckets of a uniform grid, for the points near a face.
class PointGrid {
 public:
  PointGrid(double cell) : cell_(cell) {}
  void insert(const Eigen::Vector3d& p, int id) { buckets_[key(bucket(p))].push_back(id); }
  template <class Visit>
  void near(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit visit) const {
    const auto a = bucket(lo), b = bucket(hi);
    for (long i = a[0]; i <= b[0]; ++i)
      for (long j = a[1]; j <= b[1]; ++j)
        for (long k = a[2]; k <= b[2]; ++k)
          if (auto it = buckets_.find(key({i, j, k})); it != buckets_.end())
            for (int id : it->second) visit(id);
  }

 private:
  std::array<long, 3> bucket(const Eigen::Vector3d& p) const {
    return {static_cast<long>(std::floor(p.x() / cell_)),
            static_cast<long>(std::floor(p.y() / cell_)),
            static_cast<long>(std::floor(p.z() / cell_))};
  }
  static std::size_t key(const std::array<long, 3>& b) {
    return static_cast<std::size_t>(b[0]) * 73856093u ^ static_cast<std::size_t>(b[1]) * 19349663u ^
           static_cast<std::size_t>(b[2]) * 83492791u;
  }
  double cell_;
  std::unordered_map<std::size_t, std::vector<int>> buckets_;
};

}  // namespace

std::vector<HangingNode> find_hanging_nodes(const SpectralMesh& m,
                                            std::vector<HangingNode>* vertices) {
  const auto& hex = m.hex;
  const int n = m.order() + 1, q = m.nodes_per_element();
  // Faces no other cell shares (by their corners): the boundary's and the non-conforming ones.
  std::map<std::array<int, 4>, int> count;
  auto sorted_corners = [&](int e, const LocalFace& f) {
    std::array<int, 4> c;
    for (int a = 0; a < 4; ++a) c[a] = hex.elements[e][f.corners[a]];
    std::sort(c.begin(), c.end());
    return c;
  };
  for (int e = 0; e < m.elements(); ++e)
    for (const LocalFace& f : faces) ++count[sorted_corners(e, f)];
  std::vector<std::pair<int, int>> open;  // (element, face)
  for (int e = 0; e < m.elements(); ++e)
    for (int f = 0; f < 6; ++f)
      if (count[sorted_corners(e, faces[f])] == 1) open.push_back({e, f});
  if (open.empty()) return {};
  // Their corners and GLL nodes, in grids of about the faces' size.
  double size = 0;
  auto box = [&](int e, const LocalFace& f, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
    lo = hi = hex.nodes[hex.elements[e][f.corners[0]]];
    for (int a : f.corners) {
      lo = lo.cwiseMin(hex.nodes[hex.elements[e][a]]);
      hi = hi.cwiseMax(hex.nodes[hex.elements[e][a]]);
    }
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(1e-6 * (hi - lo).norm());
    lo -= margin, hi += margin;
  };
  for (const auto& [e, f] : open) {
    Eigen::Vector3d lo, hi;
    box(e, faces[f], lo, hi);
    size += (hi - lo).maxCoeff() / open.size();
  }
  PointGrid corners(size), nodes(size);
  std::vector<char> corner_seen(hex.nodes.size(), 0), node_seen(m.nodes.size(), 0);
  for (const auto& [e, f] : open) {
    for (int a : faces[f].corners)
      if (const int v = hex.elements[e][a]; !corner_seen[v])
        corners.insert(hex.nodes[v], v), corner_seen[v] = 1;
    for (int p = 0; p < q; ++p) {
      const int i[3] = {p % n, p / n % n, p / (n * n)};
      const int node = m.element_nodes[std::size_t(e) * q + p];
      if (i[faces[f].direction] == (faces[f].side < 0 ? 0 : n - 1) && !node_seen[node])
        nodes.insert(m.nodes[node], node), node_seen[node] = 1;
    }
  }
  std::map<int, HangingNode> found, found_vertices;
  for (const auto& [e, f] : open) {
    const LocalFace& face = faces[f];
    Eigen::Vector3d lo, hi;
    box(e, face, lo, hi);
    const auto own = hex.elements[e];
    // A coarse face: other cells' corners on it that are none of its own (they hang).
    bool coarse = false;
    std::vector<int> on_it;
    corners.near(lo, hi, [&](int v) { on_it.push_back(v); });
    std::sort(on_it.begin(), on_it.end());
    for (int v : on_it) {
      Eigen::Vector3d r;
      if (std::find(own.begin(), own.end(), v) != own.end() ||
          !natural_coordinates(m, e, hex.nodes[v], r) || !on_face(r, face))
        continue;
      coarse = true;
      if (vertices && !found_vertices.count(v)) {
        static constexpr int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
        HangingNode h{v, {}, {}};
        for (int a = 0; a < 8; ++a) {
          const double w =
              0.125 * (1 + sign[a][0] * r[0]) * (1 + sign[a][1] * r[1]) * (1 + sign[a][2] * r[2]);
          if (std::abs(w) > 1e-13) h.masters.push_back(own[a]), h.weights.push_back(w);
        }
        found_vertices.emplace(v, std::move(h));
      }
    }
    if (!coarse) continue;
    const auto first = m.element_nodes.begin() + std::size_t(e) * q;
    std::vector<int> candidates;
    nodes.near(lo, hi, [&](int g) { candidates.push_back(g); });
    std::sort(candidates.begin(), candidates.end());
    for (int g : candidates) {
      Eigen::Vector3d r;
      if (found.count(g) || std::find(first, first + q, g) != first + q) continue;
      if (!natural_coordinates(m, e, m.nodes[g], r) || !on_face(r, face)) continue;
      const Eigen::VectorXd l[3] = {m.basis.values_at(r[0]), m.basis.values_at(r[1]),
                                    m.basis.values_at(r[2])};
      HangingNode h{g, {}, {}};
      for (int p = 0; p < q; ++p) {
        const double w = l[0][p % n] * l[1][p / n % n] * l[2][p / (n * n)];
        if (std::abs(w) > 1e-13) h.masters.push_back(first[p]), h.weights.push_back(w);
      }
      found.emplace(g, std::move(h));
    }
  }
  if (vertices)
    for (auto& [v, h] : found_vertices) vertices->push_back(std::move(h));
  std::vector<HangingNode> hanging;
  for (auto& [node, h] : found) hanging.push_back(std::move(h));
  for (const HangingNode& h : hanging)
    for (int master : h.masters)
      if (found.count(master))
        throw std::logic_error("hanging nodes: a master node hangs itself (two levels at once)");
  return hanging;
}

void fill_hanging(const std::vector<HangingNode>& hanging, CaseMatrix& v) {
  for (const HangingNode& h : hanging) {
    v.middleRows<3>(3L * h.node).setZero();
    for (std::size_t i = 0; i < h.masters.size(); ++i)
      v.middleRows<3>(3L * h.node) += h.weights[i] * v.middleRows<3>(3L * h.masters[i]);
  }
}

Eigen::SparseMatrix<double> constraint_matrix(const std::vector<HangingNode>& hanging, int nodes) {
  std::vector<char> is_hanging(nodes, 0);
  for (const HangingNode& h : hanging) is_hanging[h.node] = 1;
  std::vector<Eigen::Triplet<double>> c;
  for (int i = 0; i < nodes; ++i)
    if (!is_hanging[i])
      for (int d = 0; d < 3; ++d) c.emplace_back(3 * i + d, 3 * i + d, 1.0);
  for (const HangingNode& h : hanging)
    for (std::size_t i = 0; i < h.masters.size(); ++i)
      for (int d = 0; d < 3; ++d)
        c.emplace_back(3 * h.node + d, 3 * h.masters[i] + d, h.weights[i]);
  Eigen::SparseMatrix<double> C(3 * nodes, 3 * nodes);
  C.setFromTriplets(c.begin(), c.end());
  return C;
}

}  // namespace soil
