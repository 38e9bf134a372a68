#include "mesh/hanging_nodes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <unordered_map>

#include "mesh/nodal_mesh.h"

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
bool natural_coordinates(const NodalMesh& m, int e, const Eigen::Vector3d& x, Eigen::Vector3d& r) {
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
  explicit PointGrid(double cell) : cell_(cell) {}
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

namespace {

// The search, step by step: the faces no other cell shares (the boundary's and the
// non-conforming ones), their corners and GLL nodes in grids, then on each such face that
// finer cells' corners lie on (a coarse face), those of the finer cells' corners and GLL nodes
// that are none of its own: they hang on it.
class HangingNodeSearch {
 public:
  explicit HangingNodeSearch(const NodalMesh& m)
      : m_(m), n_(m.order() + 1), q_(m.nodes_per_element()) {
    if (m.hex.levels.empty()) return;  // one size throughout: conforming
    find_finest_levels();
    find_open_faces();
    if (!open_.empty()) index_open_faces();
  }

  void run() {
    for (const auto& [e, f] : open_)
      if (hang_corners(e, faces[f])) hang_nodes(e, faces[f]);
  }

  std::vector<HangingNode> nodes() const { return listed(nodes_); }
  std::vector<HangingNode> vertices() const { return listed(vertices_); }

 private:
  std::array<int, 4> sorted_corners(int e, const LocalFace& f) const {
    std::array<int, 4> c;
    for (int a = 0; a < 4; ++a) c[a] = m_.hex.elements[e][f.corners[a]];
    std::sort(c.begin(), c.end());
    return c;
  }

  // The finest level among the cells that hold each vertex and GLL node: only a finer
  // cell's point hangs on a face (a face may be coarse to the cells on one side of it and fine
  // to those on another, where levels meet at its edges).
  void find_finest_levels() {
    vertex_level_.assign(m_.hex.nodes.size(), 1 << 20),
        node_level_.assign(m_.nodes.size(), 1 << 20);
    for (int e = 0; e < m_.elements(); ++e) {
      const int level = m_.hex.levels[e];
      for (int v : m_.hex.elements[e]) vertex_level_[v] = std::min(vertex_level_[v], level);
      for (int p = 0; p < q_; ++p) {
        int& l = node_level_[m_.element_nodes[std::size_t(e) * q_ + p]];
        l = std::min(l, level);
      }
    }
  }

  void find_open_faces() {
    std::map<std::array<int, 4>, int> count;
    for (int e = 0; e < m_.elements(); ++e)
      for (const LocalFace& f : faces) ++count[sorted_corners(e, f)];
    for (int e = 0; e < m_.elements(); ++e)
      for (int f = 0; f < 6; ++f)
        if (count[sorted_corners(e, faces[f])] == 1) open_.push_back({e, f});
  }

  // The face's bounding box, a little enlarged.
  void box(int e, const LocalFace& f, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
    lo = hi = m_.hex.nodes[m_.hex.elements[e][f.corners[0]]];
    for (int a : f.corners) {
      lo = lo.cwiseMin(m_.hex.nodes[m_.hex.elements[e][a]]);
      hi = hi.cwiseMax(m_.hex.nodes[m_.hex.elements[e][a]]);
    }
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(1e-6 * (hi - lo).norm());
    lo -= margin, hi += margin;
  }

  // The open faces' corners and GLL nodes, in grids of about the faces' size.
  void index_open_faces() {
    double size = 0;
    for (const auto& [e, f] : open_) {
      Eigen::Vector3d lo, hi;
      box(e, faces[f], lo, hi);
      size += (hi - lo).maxCoeff() / open_.size();
    }
    corners_.emplace(size), gll_.emplace(size);
    std::vector<char> corner_seen(m_.hex.nodes.size(), 0), node_seen(m_.nodes.size(), 0);
    for (const auto& [e, f] : open_) {
      for (int a : faces[f].corners)
        if (const int v = m_.hex.elements[e][a]; !corner_seen[v])
          corners_->insert(m_.hex.nodes[v], v), corner_seen[v] = 1;
      for (int p = 0; p < q_; ++p) {
        const int i[3] = {p % n_, p / n_ % n_, p / (n_ * n_)};
        const int node = m_.element_nodes[std::size_t(e) * q_ + p];
        if (i[faces[f].direction] == (faces[f].side < 0 ? 0 : n_ - 1) && !node_seen[node])
          gll_->insert(m_.nodes[node], node), node_seen[node] = 1;
      }
    }
  }

  // Points of `grid` on face f of element e that `own` does not hold, ascending, with their
  // natural coordinates there.
  template <class Own>
  std::vector<std::pair<int, Eigen::Vector3d>> on_face_not_own(
      int e, const LocalFace& f, const PointGrid& grid,
      const std::vector<Eigen::Vector3d>& positions, const Own& own,
      const std::vector<int>& finest_level) const {
    Eigen::Vector3d lo, hi;
    box(e, f, lo, hi);
    std::vector<int> near;
    grid.near(lo, hi, [&](int id) { near.push_back(id); });
    std::sort(near.begin(), near.end());
    std::vector<std::pair<int, Eigen::Vector3d>> found;
    for (int id : near) {
      Eigen::Vector3d r;
      if (finest_level[id] < m_.hex.levels[e] &&
          std::find(own.begin(), own.end(), id) == own.end() &&
          natural_coordinates(m_, e, positions[id], r) && on_face(r, f))
        found.emplace_back(id, r);
    }
    return found;
  }

  // The corners hanging on the face (each the cell's trilinear interpolation); whether any.
  bool hang_corners(int e, const LocalFace& f) {
    static constexpr int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const auto& own = m_.hex.elements[e];
    const auto hanging = on_face_not_own(e, f, *corners_, m_.hex.nodes, own, vertex_level_);
    for (const auto& [v, r] : hanging) {
      if (vertices_.count(v)) continue;
      HangingNode h{v, {}, {}};
      for (int a = 0; a < 8; ++a) {
        const double w =
            0.125 * (1 + sign[a][0] * r[0]) * (1 + sign[a][1] * r[1]) * (1 + sign[a][2] * r[2]);
        if (std::abs(w) > 1e-13) h.masters.push_back(own[a]), h.weights.push_back(w);
      }
      vertices_.emplace(v, std::move(h));
    }
    return !hanging.empty();
  }

  // The GLL nodes hanging on the coarse face: the element's Lagrange basis at each.
  void hang_nodes(int e, const LocalFace& f) {
    const std::span<const int> own(m_.element_nodes.data() + std::size_t(e) * q_, q_);
    for (const auto& [g, r] : on_face_not_own(e, f, *gll_, m_.nodes, own, node_level_)) {
      if (nodes_.count(g)) continue;
      const Eigen::VectorXd l[3] = {m_.basis.values_at(r[0]), m_.basis.values_at(r[1]),
                                    m_.basis.values_at(r[2])};
      HangingNode h{g, {}, {}};
      for (int p = 0; p < q_; ++p) {
        const double w = l[0][p % n_] * l[1][p / n_ % n_] * l[2][p / (n_ * n_)];
        if (std::abs(w) > 1e-13) h.masters.push_back(own[p]), h.weights.push_back(w);
      }
      nodes_.emplace(g, std::move(h));
    }
  }

  static std::vector<HangingNode> listed(const std::map<int, HangingNode>& found) {
    std::vector<HangingNode> out;
    for (const auto& [id, h] : found) {
      for (int master : h.masters)
        if (found.count(master))
          throw std::logic_error("hanging nodes: a master node hangs itself (two levels at once)");
      out.push_back(h);
    }
    return out;
  }

  const NodalMesh& m_;
  const int n_, q_;
  std::vector<std::pair<int, int>> open_;  // (element, face)
  std::optional<PointGrid> corners_, gll_;
  std::map<int, HangingNode> nodes_, vertices_;
  std::vector<int> vertex_level_, node_level_;  // the finest level holding each
};

}  // namespace

std::vector<HangingNode> find_hanging_nodes(const NodalMesh& m,
                                            std::vector<HangingNode>* vertices) {
  HangingNodeSearch search(m);
  search.run();
  if (vertices) *vertices = search.vertices();
  return search.nodes();
}

void fill_hanging(const std::vector<HangingNode>& hanging, CaseMatrix& v) {
  fill_hanging(hanging, {&v});
}

void fill_hanging(const std::vector<HangingNode>& hanging,
                  std::initializer_list<CaseMatrix*> fields) {
  // A node's 3 rows are 3 k numbers in a row. Each writes its own rows and reads only
  // masters' (never hanging): any order, any thread. The fields in one pass, so that each
  // master's reads (scattered over the mesh) are in flight together.
  std::vector<double*> data;
  for (CaseMatrix* f : fields) data.push_back(f->data());
  const long width = 3 * (*fields.begin())->cols();
#pragma omp parallel for schedule(static)
  for (const HangingNode& h : hanging) {
    const long to = h.node * width;
    for (double* field : data)
      for (long e = 0; e < width; ++e) field[to + e] = 0;
    for (std::size_t i = 0; i < h.masters.size(); ++i) {
      const double w = h.weights[i];
      const long from = h.masters[i] * width;
      for (double* field : data)
        for (long e = 0; e < width; ++e) field[to + e] += w * field[from + e];
    }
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
