#include "hemisphere_mesh.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "hex8_element.h"

namespace soil {
namespace {

// The core's node planes below the surface: uniform, each interface within the core moved
// onto its nearest plane (so elements there are cut by no interface).
std::vector<double> core_depths(int cells, double depth, const std::vector<double>& interfaces) {
  std::vector<double> z(cells + 1);
  std::vector<bool> snapped(cells + 1);
  for (int k = 0; k <= cells; ++k) z[k] = depth * k / cells;
  snapped[0] = snapped[cells] = true;
  for (double d : interfaces) {
    const int k = static_cast<int>(std::lround(d / (depth / cells)));
    if (d > 0 && d < depth && !snapped[k]) z[k] = d, snapped[k] = true;
  }
  return z;
}

// Node lines with every cell for which `split_here(lo, hi)` holds cut into `pieces`.
template <class Predicate>
std::vector<double> split_cells(const std::vector<double>& lines, int pieces,
                                Predicate split_here) {
  std::vector<double> out{lines.front()};
  for (std::size_t c = 0; c + 1 < lines.size(); ++c) {
    const double lo = lines[c], hi = lines[c + 1];
    const int n = pieces > 1 && split_here(lo, hi) ? pieces : 1;
    for (int m = 1; m <= n; ++m) out.push_back(m == n ? hi : lo + (hi - lo) * m / n);
  }
  return out;
}

// Orders a hexahedron's nodes so that det J > 0 (bottom and top faces swapped if not).
std::array<int, 8> positively(std::array<int, 8> e, const std::vector<Eigen::Vector3d>& nodes) {
  ElementNodes x;
  for (int i = 0; i < 8; ++i) x.row(i) = nodes[e[i]];
  const Eigen::Vector3d a = x.row(1) - x.row(0), b = x.row(3) - x.row(0), c = x.row(4) - x.row(0);
  if (a.cross(b).dot(c) < 0) std::swap(e[1], e[3]), std::swap(e[5], e[7]);
  return e;
}

class OGrid {
 public:
  explicit OGrid(const MeshSpec& spec) : spec_(spec) {
    if (!(spec.radius > 0) || !(spec.element_size > 0))
      throw std::invalid_argument("hemisphere mesh: radius and element size must be positive");
    half_width_ = spec.core_fraction * spec.radius;
    n_ = std::max(2, static_cast<int>(std::ceil(half_width_ / spec.element_size)));
    blend_radius_ = spec.blend_radius > 0 ? spec.blend_radius : spec.radius;
    if (!(blend_radius_ > half_width_ && blend_radius_ <= spec.radius))
      throw std::invalid_argument(
          "hemisphere mesh: the blend radius must lie between core and border");
    blend_layers_ =
        std::max(2, static_cast<int>(std::ceil((blend_radius_ - half_width_) / spec.element_size)));
    layers_ = blend_layers_ +
              static_cast<int>(std::ceil((spec.radius - blend_radius_) / spec.element_size - 1e-9));
    const double a = half_width_, step = a / n_;
    for (int i = -n_; i <= n_; ++i) xs_.push_back(i * step);
    std::vector<double> ys;
    for (int j = spec.half ? 0 : -n_; j <= n_; ++j) ys.push_back(j * step);
    const double y0 = spec.centre.y();
    ys_ = split_cells(ys, spec.path_split, [&](double lo, double hi) {
      for (const auto& [b0, b1] : spec.path_bands)
        if (lo + y0 < b1 && hi + y0 > b0) return true;
      return false;
    });
    zs_ = core_depths(n_, a, spec.interfaces);
    nx_ = static_cast<int>(xs_.size()) - 1, ny_ = static_cast<int>(ys_.size()) - 1;
    nz_ = static_cast<int>(zs_.size()) - 1;
    mesh_.centre = Eigen::Vector3d(spec.centre.x(), spec.centre.y(), 0);
    mesh_.radius = spec.radius;
    mesh_.core_half_width = half_width_;
  }

  // The number of hexahedra build() makes, without making them.
  long element_count() const {
    const long core = static_cast<long>(nx_) * ny_ * nz_;
    const long faces = 2L * ny_ * nz_ + (spec_.half ? 1L : 2L) * nx_ * nz_ + 1L * nx_ * ny_;
    return core + faces * layers_;
  }

  HemisphereMesh build() {
    for (int k = 0; k < nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i)
          add_element({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                       node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                       node(i, j + 1, k + 1)});
    // The shell over the core's buried faces: quads of lattice points, (i, j, k) each.
    using P = std::array<int, 3>;
    auto extrude = [&](P a, P b, P c, P d) {
      for (int l = 0; l < layers_; ++l)
        add_element({node(a, l), node(b, l), node(c, l), node(d, l), node(a, l + 1), node(b, l + 1),
                     node(c, l + 1), node(d, l + 1)});
      mesh_.border.push_back(
          {{node(a, layers_), node(b, layers_), node(c, layers_), node(d, layers_)}});
    };
    for (int k = 0; k < nz_; ++k) {
      for (int j = 0; j < ny_; ++j) {
        extrude({nx_, j, k}, {nx_, j + 1, k}, {nx_, j + 1, k + 1}, {nx_, j, k + 1});
        extrude({0, j, k}, {0, j + 1, k}, {0, j + 1, k + 1}, {0, j, k + 1});
      }
      for (int i = 0; i < nx_; ++i) {
        extrude({i, ny_, k}, {i + 1, ny_, k}, {i + 1, ny_, k + 1}, {i, ny_, k + 1});
        if (!spec_.half) extrude({i, 0, k}, {i + 1, 0, k}, {i + 1, 0, k + 1}, {i, 0, k + 1});
      }
    }
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        extrude({i, j, nz_}, {i + 1, j, nz_}, {i + 1, j + 1, nz_}, {i, j + 1, nz_});
    // The free surface: the core's top and the top of the shell's side blocks.
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        add_surface({node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0)});
    for (int j = 0; j < ny_; ++j) {
      extrude_surface({nx_, j, 0}, {nx_, j + 1, 0});
      extrude_surface({0, j, 0}, {0, j + 1, 0});
    }
    for (int i = 0; i < nx_; ++i) {
      extrude_surface({i, ny_, 0}, {i + 1, ny_, 0});
      if (!spec_.half) extrude_surface({i, 0, 0}, {i + 1, 0, 0});
    }
    if (spec_.half)
      for (const auto& [key, id] : ids_)
        if (key[1] == 0) mesh_.symmetry_nodes.push_back(id);
    return std::move(mesh_);
  }

 private:
  using Key = std::array<int, 4>;  // lattice point (i, j, k) and shell layer l

  // The core's lattice point (i, j, k): k counts node planes downwards.
  Eigen::Vector3d core_point(int i, int j, int k) const {
    return mesh_.centre + Eigen::Vector3d(xs_[i], ys_[j], -zs_[k]);
  }

  int node(int i, int j, int k) { return node({i, j, k}, 0); }
  int node(const std::array<int, 3>& p, int layer) {
    const Key key{p[0], p[1], p[2], layer};
    if (auto it = ids_.find(key); it != ids_.end()) return it->second;
    mesh_.nodes.push_back(mesh_.centre +
                          ray_point(core_point(p[0], p[1], p[2]) - mesh_.centre, layer));
    return ids_[key] = static_cast<int>(mesh_.nodes.size()) - 1;
  }

  // Along the ray through the core's point q (from the centre): q itself at layer 0, the
  // blend sphere at blend_layers_, then even steps to the border.
  Eigen::Vector3d ray_point(const Eigen::Vector3d& q, int layer) const {
    if (layer == 0) return q;
    if (layer <= blend_layers_) {
      const double g = static_cast<double>(layer) / blend_layers_;
      return q + g * (blend_radius_ / q.norm() - 1) * q;
    }
    const double g = static_cast<double>(layer - blend_layers_) / (layers_ - blend_layers_);
    return (blend_radius_ + g * (spec_.radius - blend_radius_)) / q.norm() * q;
  }

  void add_element(const std::array<int, 8>& e) {
    mesh_.elements.push_back(positively(e, mesh_.nodes));
  }

  void add_surface(std::array<int, 4> n) {
    SurfaceFace f{n, {}};
    for (int c = 0; c < 4; ++c) f.corner[c] = mesh_.nodes[n[c]].head<2>();
    const Eigen::Vector2d a = f.corner[2] - f.corner[0], b = f.corner[3] - f.corner[1];
    if (a.x() * b.y() - a.y() * b.x() < 0)
      std::swap(f.nodes[1], f.nodes[3]), std::swap(f.corner[1], f.corner[3]);
    mesh_.surface.push_back(f);
  }

  void extrude_surface(const std::array<int, 3>& a, const std::array<int, 3>& b) {
    for (int l = 0; l < layers_; ++l)
      add_surface({node(a, l), node(b, l), node(b, l + 1), node(a, l + 1)});
  }

  MeshSpec spec_;
  double half_width_ = 0, blend_radius_ = 0;
  int n_ = 0, blend_layers_ = 0, layers_ = 0;
  std::vector<double> xs_, ys_, zs_;  // the core's node lines, relative to the centre (z: depth)
  int nx_ = 0, ny_ = 0, nz_ = 0;      // its cells along each
  std::map<Key, int> ids_;
  HemisphereMesh mesh_;
};

}  // namespace

HemisphereMesh make_hemisphere_mesh(const MeshSpec& spec) {
  return OGrid(spec).build();
}

long hemisphere_element_count(const MeshSpec& spec) {
  return OGrid(spec).element_count();
}

void move_outer_cells_last(HemisphereMesh& mesh, double radius) {
  auto outer = [&](const std::array<int, 8>& cell) {
    // The distance from the centre is convex: its largest over the cell is at a vertex.
    for (int v : cell)
      if ((mesh.nodes[v] - mesh.centre).norm() > radius) return true;
    return false;
  };
  std::stable_partition(mesh.elements.begin(), mesh.elements.end(),
                        [&](const std::array<int, 8>& cell) { return !outer(cell); });
}

}  // namespace soil
