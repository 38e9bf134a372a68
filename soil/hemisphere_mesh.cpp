#include "hemisphere_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "hex8_element.h"

namespace soil {
namespace {

// The core's node planes below the surface: uniform, each interface within the core moved
// onto its nearest plane (so elements there are cut by no interface); `on_interface` marks
// those planes.
std::vector<double> core_depths(int cells, double depth, const std::vector<double>& interfaces,
                                std::vector<bool>& on_interface) {
  std::vector<double> z(cells + 1);
  std::vector<bool> snapped(cells + 1);
  on_interface.assign(cells + 1, false);
  for (int k = 0; k <= cells; ++k) z[k] = depth * k / cells;
  snapped[0] = snapped[cells] = true;
  for (double d : interfaces) {
    const int k = static_cast<int>(std::lround(d / (depth / cells)));
    if (d > 0 && d < depth && !snapped[k]) z[k] = d, snapped[k] = on_interface[k] = true;
  }
  return z;
}

// Node lines with every cell for which `split_here(lo, hi)` holds cut into `pieces`; `base`
// lists the indices of the original lines among them.
template <class Predicate>
std::vector<double> split_cells(const std::vector<double>& lines, int pieces, Predicate split_here,
                                std::vector<int>& base) {
  std::vector<double> out{lines.front()};
  base.assign(1, 0);
  for (std::size_t c = 0; c + 1 < lines.size(); ++c) {
    const double lo = lines[c], hi = lines[c + 1];
    const int n = pieces > 1 && split_here(lo, hi) ? pieces : 1;
    for (int m = 1; m <= n; ++m) out.push_back(m == n ? hi : lo + (hi - lo) * m / n);
    base.push_back(static_cast<int>(out.size()) - 1);
  }
  return out;
}

// Every other entry of `lines` from the first, and the last (a single step there if odd).
std::vector<int> every_other(const std::vector<int>& lines) {
  std::vector<int> out;
  for (std::size_t i = 0; i < lines.size(); i += 2) out.push_back(lines[i]);
  if (out.back() != lines.back()) out.push_back(lines.back());
  return out;
}

std::vector<int> counting(int first, int last) {
  std::vector<int> out;
  for (int i = first; i <= last; ++i) out.push_back(i);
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
    coarsen_ = spec.coarsening_depth > 0 && coarse_plane_exists(n_ + n_ % 2);
    if (coarsen_) n_ += n_ % 2;  // whole coarse cells across the half core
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
    std::vector<int> base_y;
    ys_ = split_cells(
        ys, spec.path_split,
        [&](double lo, double hi) {
          for (const auto& [b0, b1] : spec.path_bands)
            if (lo + y0 < b1 && hi + y0 > b0) return true;
          return false;
        },
        base_y);
    std::vector<bool> on_interface;
    zs_ = core_depths(n_, a, spec.interfaces, on_interface);
    nx_ = static_cast<int>(xs_.size()) - 1, ny_ = static_cast<int>(ys_.size()) - 1;
    nz_ = static_cast<int>(zs_.size()) - 1;
    plan_coarsening(base_y, on_interface);
    mesh_.centre = Eigen::Vector3d(spec.centre.x(), spec.centre.y(), 0);
    mesh_.radius = spec.radius;
    mesh_.core_half_width = half_width_;
    mesh_.coarsened_below = coarse_from_ < nz_ ? zs_[coarse_from_] : 0.0;
  }

  // The number of hexahedra build() makes, without making them.
  long element_count() {
    counting_ = true;
    build_cells();
    return counted_;
  }

  HemisphereMesh build() {
    build_cells();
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
  using P = std::array<int, 3>;

  // The coarse lattice below plane coarse_from_: every other line across, every other plane
  // down (and each interface's), every other shell layer.
  void plan_coarsening(const std::vector<int>& base_y, const std::vector<bool>& on_interface) {
    fine_x_ = counting(0, nx_), fine_y_ = counting(0, ny_), fine_l_ = counting(0, layers_);
    // The first plane at or below the depth asked for.
    coarse_from_ = 1;
    if (coarsen_)
      while (coarse_from_ < nz_ && zs_[coarse_from_] < spec_.coarsening_depth * (1 - 1e-9))
        ++coarse_from_;
    else
      coarse_from_ = nz_;
    if (coarse_from_ == nz_) {  // none: the whole lattice fine
      coarse_x_ = fine_x_, coarse_y_ = fine_y_, coarse_l_ = fine_l_;
      for (int k = 0; k <= nz_; ++k) coarse_z_.push_back(k);
      return;
    }
    coarse_x_ = every_other(fine_x_), coarse_y_ = every_other(base_y);
    coarse_l_ = every_other(fine_l_);
    for (int k = coarse_from_; k < nz_;) {
      coarse_z_.push_back(k);
      k += k + 2 <= nz_ && !on_interface[k + 1] ? 2 : 1;
    }
    coarse_z_.push_back(nz_);
  }

  // Whether a core of `cells` planes has one at or below the coarsening depth above its bottom
  // (else nothing is coarsened, and the lattice is left as it would be without).
  bool coarse_plane_exists(int cells) const {
    std::vector<bool> on_interface;
    const std::vector<double> z = core_depths(cells, half_width_, spec_.interfaces, on_interface);
    for (int k = 1; k < cells; ++k)
      if (z[k] >= spec_.coarsening_depth * (1 - 1e-9)) return true;
    return false;
  }

  // Every cell (or, counting, their number).
  void build_cells() {
    const std::vector<int> fine_z = counting(0, std::min(coarse_from_, nz_));
    const std::vector<int>& cz = coarse_z_;
    // The core: fine above coarse_from_, coarse below.
    auto core = [&](const std::vector<int>& is, const std::vector<int>& js,
                    const std::vector<int>& ks) {
      for (std::size_t c = 0; c + 1 < ks.size(); ++c)
        for (std::size_t b = 0; b + 1 < js.size(); ++b)
          for (std::size_t a = 0; a + 1 < is.size(); ++a) {
            const int i = is[a], I = is[a + 1], j = js[b], J = js[b + 1], k = ks[c], K = ks[c + 1];
            add_element({node(i, j, k), node(I, j, k), node(I, J, k), node(i, J, k), node(i, j, K),
                         node(I, j, K), node(I, J, K), node(i, J, K)});
          }
    };
    core(fine_x_, fine_y_, fine_z);
    if (coarse_from_ < nz_) core(coarse_x_, coarse_y_, cz);
    // The shell over the core's buried faces.
    auto sides = [&](const std::vector<int>& is, const std::vector<int>& js,
                     const std::vector<int>& ks, const std::vector<int>& ls) {
      for (std::size_t c = 0; c + 1 < ks.size(); ++c) {
        const int k = ks[c], K = ks[c + 1];
        for (std::size_t b = 0; b + 1 < js.size(); ++b) {
          const int j = js[b], J = js[b + 1];
          extrude({nx_, j, k}, {nx_, J, k}, {nx_, J, K}, {nx_, j, K}, ls);
          extrude({0, j, k}, {0, J, k}, {0, J, K}, {0, j, K}, ls);
        }
        for (std::size_t a = 0; a + 1 < is.size(); ++a) {
          const int i = is[a], I = is[a + 1];
          extrude({i, ny_, k}, {I, ny_, k}, {I, ny_, K}, {i, ny_, K}, ls);
          if (!spec_.half) extrude({i, 0, k}, {I, 0, k}, {I, 0, K}, {i, 0, K}, ls);
        }
      }
    };
    sides(fine_x_, fine_y_, fine_z, fine_l_);
    if (coarse_from_ < nz_) sides(coarse_x_, coarse_y_, cz, coarse_l_);
    const auto& bx = coarse_from_ < nz_ ? coarse_x_ : fine_x_;
    const auto& by = coarse_from_ < nz_ ? coarse_y_ : fine_y_;
    for (std::size_t b = 0; b + 1 < by.size(); ++b)
      for (std::size_t a = 0; a + 1 < bx.size(); ++a)
        extrude({bx[a], by[b], nz_}, {bx[a + 1], by[b], nz_}, {bx[a + 1], by[b + 1], nz_},
                {bx[a], by[b + 1], nz_}, coarse_l_);
  }

  // A column of shell cells over a quad of lattice points, through `ls` layers.
  void extrude(P a, P b, P c, P d, const std::vector<int>& ls) {
    for (std::size_t m = 0; m + 1 < ls.size(); ++m) {
      const int l = ls[m], L = ls[m + 1];
      add_element({node(a, l), node(b, l), node(c, l), node(d, l), node(a, L), node(b, L),
                   node(c, L), node(d, L)});
    }
    if (!counting_)
      mesh_.border.push_back(
          {{node(a, layers_), node(b, layers_), node(c, layers_), node(d, layers_)}});
  }

  // The core's lattice point (i, j, k): k counts node planes downwards.
  Eigen::Vector3d core_point(int i, int j, int k) const {
    return mesh_.centre + Eigen::Vector3d(xs_[i], ys_[j], -zs_[k]);
  }

  int node(int i, int j, int k) { return node({i, j, k}, 0); }
  int node(const P& p, int layer) {
    if (counting_) return 0;
    const Key key{p[0], p[1], p[2], layer};
    if (auto it = ids_.find(key); it != ids_.end()) return it->second;
    mesh_.nodes.push_back(shell_point(p, layer));
    return ids_[key] = static_cast<int>(mesh_.nodes.size()) - 1;
  }

  Eigen::Vector3d exact_point(const P& p, int layer) const {
    return mesh_.centre + ray_point(core_point(p[0], p[1], p[2]) - mesh_.centre, layer);
  }

  // A shell point; on the sheet where fine cells meet coarse ones (from plane coarse_from_
  // out), one that is no coarse corner lies on the coarse face's bilinear map instead of its
  // ray (the rays bend it off that face), so fine and coarse faces coincide.
  Eigen::Vector3d shell_point(const P& p, int layer) const {
    if (p[2] != coarse_from_ || layer == 0 || coarse_from_ == nz_) return exact_point(p, layer);
    const bool across_y = p[0] == 0 || p[0] == nx_;  // on a face x = +-a: j runs along it
    const int t = across_y ? p[1] : p[0];
    const std::vector<int>& lines = across_y ? coarse_y_ : coarse_x_;
    const std::vector<double>& coordinate = across_y ? ys_ : xs_;
    const auto [t0, t1] = bracket(lines, t);
    const auto [l0, l1] = bracket(coarse_l_, layer);
    if (t0 == t1 && l0 == l1) return exact_point(p, layer);
    const double s =
        t0 == t1 ? 0 : (coordinate[t] - coordinate[t0]) / (coordinate[t1] - coordinate[t0]);
    const double r = l0 == l1 ? 0 : double(layer - l0) / (l1 - l0);
    auto at = [&](int tangential, int l) {
      P q = p;
      (across_y ? q[1] : q[0]) = tangential;
      return exact_point(q, l);
    };
    return (1 - s) * (1 - r) * at(t0, l0) + s * (1 - r) * at(t1, l0) + s * r * at(t1, l1) +
           (1 - s) * r * at(t0, l1);
  }

  // The entries of the ascending `lines` around v (both v when it is one).
  static std::pair<int, int> bracket(const std::vector<int>& lines, int v) {
    const auto it = std::lower_bound(lines.begin(), lines.end(), v);
    if (*it == v) return {v, v};
    return {*(it - 1), *it};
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
    if (counting_) return void(++counted_);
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
  // The lattice lines and layers of the fine and the coarse cells (indices).
  std::vector<int> fine_x_, fine_y_, fine_l_, coarse_x_, coarse_y_, coarse_z_, coarse_l_;
  int coarse_from_ = 0;  // the plane where the coarse cells begin (nz_: none)
  bool coarsen_ = false;
  bool counting_ = false;
  long counted_ = 0;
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
