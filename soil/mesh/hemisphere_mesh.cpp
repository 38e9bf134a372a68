#include "mesh/hemisphere_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "mesh/hex8_element.h"
#include "mesh/lattice_lines.h"

namespace soil {
namespace {

class OGrid {
 public:
  // With at most `levels` coarser levels (fewer when the core has no plane for one).
  OGrid(const MeshSpec& spec, int levels) : spec_(spec) {
    if (!(spec.radius > 0) || !(spec.element_size > 0))
      throw std::invalid_argument("hemisphere mesh: radius and element size must be positive");
    half_width_ = spec.core_fraction * spec.radius;
    n_ = std::max(2, static_cast<int>(std::ceil(half_width_ / spec.element_size)));
    // As many levels as the core holds planes for, each of whole cells across the half core
    // (none found: the lattice as it would be without).
    for (levels_ = std::min(levels, static_cast<int>(spec.coarsening_depths.size())); levels_ > 0;
         --levels_) {
      const int n = round_up(n_, 1 << levels_);
      std::vector<bool> on_interface;
      if (!level_planes(core_depths(n, half_width_, spec.interfaces, on_interface), on_interface)
               .empty()) {
        n_ = n;
        break;
      }
    }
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
    plan_levels(base_y, on_interface);
    mesh_.centre = Eigen::Vector3d(spec.centre.x(), spec.centre.y(), 0);
    mesh_.radius = spec.radius;
    mesh_.core_half_width = half_width_;
    for (int level = 1; level <= levels_; ++level)
      mesh_.coarsened_below.push_back(zs_[from_[level]]);
  }

  int levels() const { return levels_; }

  // The number of hexahedra build() makes, without making them.
  long element_count() {
    counting_ = true;
    build_cells();
    return counted_;
  }

  HexMesh build() {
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

  static int round_up(int n, int multiple) { return (n + multiple - 1) / multiple * multiple; }

  // Level L's node planes (indices) from plane `from` down: every other of level L-1's,
  // and each interface's, and the bottom.
  static std::vector<int> thinned(const std::vector<int>& planes, int from,
                                  const std::vector<bool>& on_interface) {
    std::vector<int> out;
    bool skipped = true;
    for (std::size_t i = 0; i < planes.size(); ++i) {
      const int k = planes[i];
      if (k < from) continue;
      if (k == from || skipped || on_interface[k] || i + 1 == planes.size())
        out.push_back(k), skipped = false;
      else
        skipped = true;
    }
    return out;
  }

  // The first plane of each level 1..levels_ (the plane at or below its depth, each deeper
  // than the last and above the core's bottom), empty when one has none; fills planes_.
  std::vector<int> level_planes(const std::vector<double>& z,
                                const std::vector<bool>& on_interface) {
    const int bottom = static_cast<int>(z.size()) - 1;
    planes_.assign(1, counting(0, bottom));
    std::vector<int> from{0};
    for (int level = 1; level <= levels_; ++level) {
      const double depth = spec_.coarsening_depths[level - 1];
      int k = -1;
      for (int candidate : planes_.back())
        if (candidate > from.back() && candidate < bottom && z[candidate] >= depth * (1 - 1e-9)) {
          k = candidate;
          break;
        }
      if (k < 0) return {};
      from.push_back(k);
      planes_.push_back(thinned(planes_.back(), k, on_interface));
    }
    return from;
  }

  // Each level's lattice: every other line across and shell layer of the level above, from
  // its first plane down to the next level's.
  void plan_levels(const std::vector<int>& base_y, const std::vector<bool>& on_interface) {
    from_ = level_planes(zs_, on_interface);
    if (from_.empty()) levels_ = 0, from_ = level_planes(zs_, on_interface);
    from_.push_back(nz_);
    x_.assign(1, counting(0, nx_)), y_.assign(1, counting(0, ny_));
    l_.assign(1, counting(0, layers_));
    for (int level = 1; level <= levels_; ++level) {
      x_.push_back(every_other(x_.back()));
      y_.push_back(every_other(level == 1 ? base_y : y_.back()));
      l_.push_back(every_other(l_.back()));
    }
  }

  // Level L's planes from its first to the next level's.
  std::vector<int> region(int level) const {
    std::vector<int> out;
    for (int k : planes_[level])
      if (k >= from_[level] && k <= from_[level + 1]) out.push_back(k);
    return out;
  }

  // Every cell (or, counting, their number).
  void build_cells() {
    // The core, level by level.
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
    for (level_ = 0; level_ <= levels_; ++level_) core(x_[level_], y_[level_], region(level_));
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
    for (level_ = 0; level_ <= levels_; ++level_)
      sides(x_[level_], y_[level_], region(level_), l_[level_]);
    level_ = levels_;
    const auto &bx = x_.back(), &by = y_.back();
    for (std::size_t b = 0; b + 1 < by.size(); ++b)
      for (std::size_t a = 0; a + 1 < bx.size(); ++a)
        extrude({bx[a], by[b], nz_}, {bx[a + 1], by[b], nz_}, {bx[a + 1], by[b + 1], nz_},
                {bx[a], by[b + 1], nz_}, l_.back());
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

  // A shell point; on a sheet where a level's cells meet the next coarser level's (from that
  // level's first plane out), one that is no coarse corner lies on the coarse face's bilinear
  // map instead of its ray (the rays bend it off that face), so the faces coincide.
  Eigen::Vector3d shell_point(const P& p, int layer) const {
    const auto sheet = std::find(from_.begin() + 1, from_.end() - 1, p[2]);
    if (layer == 0 || sheet == from_.end() - 1) return exact_point(p, layer);
    const auto level = sheet - from_.begin();
    const bool across_y = p[0] == 0 || p[0] == nx_;  // on a face x = +-a: j runs along it
    const int t = across_y ? p[1] : p[0];
    const std::vector<int>& lines = across_y ? y_[level] : x_[level];
    const std::vector<double>& coordinate = across_y ? ys_ : xs_;
    const auto [t0, t1] = bracket(lines, t);
    const auto [l0, l1] = bracket(l_[level], layer);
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
    mesh_.levels.push_back(level_);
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
  // Per level (0: the finest), its lattice lines, node planes and shell layers (indices), and
  // its first plane (from_[levels_ + 1] = nz_).
  int levels_ = 0;
  std::vector<std::vector<int>> x_, y_, planes_, l_;
  std::vector<int> from_;
  int level_ = 0;  // of the cells being added
  bool counting_ = false;
  long counted_ = 0;
  std::map<Key, int> ids_;
  HexMesh mesh_;
};

// The number of coarser levels that gives the fewest cells: each level needs the core's cell
// count a multiple of twice the last's, and rounding it up makes the finest cells smaller.
int cheapest_levels(const MeshSpec& spec) {
  int best = 0;
  long fewest = OGrid(spec, 0).element_count();
  for (int levels = 1; levels <= static_cast<int>(spec.coarsening_depths.size()); ++levels) {
    OGrid grid(spec, levels);
    if (grid.levels() < levels) break;
    if (const long cells = grid.element_count(); cells < fewest) best = levels, fewest = cells;
  }
  return best;
}

}  // namespace

HexMesh make_hemisphere_mesh(const MeshSpec& spec) {
  return OGrid(spec, cheapest_levels(spec)).build();
}

long hemisphere_element_count(const MeshSpec& spec) {
  return OGrid(spec, cheapest_levels(spec)).element_count();
}

void move_outer_cells_last(HexMesh& mesh, double radius) {
  // The distance from the centre is convex: its largest over a cell is at a vertex.
  move_cells_last(mesh,
                  [&](const Eigen::Vector3d& v) { return (v - mesh.centre).norm() > radius; });
}

}  // namespace soil
