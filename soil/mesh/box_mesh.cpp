#include "mesh/box_mesh.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace soil {
namespace {

// Refined cells are halved along the directions in which they are thicker than this many
// element sizes: a thinner cell (a thin layer's, a feature's) is already thinner than the
// halved cells (0.35-0.65 of it) and keeps its thickness, which would halve the step. (At 0.6
// the open trench's receiver 1.5 m in front of it came out 12 % above "order 5", then on cells
// 5/4 as large, its 1 m cells under the trench's floor left whole. At 0.32 rather than 0.3 the
// column of ground under and beyond a 1 m trench, 1/3.2 of an element wide, stays whole instead
// of being halved to 0.5 m: the trench's step 141 -> 200 us, its PPV within 0.08 %, and order 5
// on the same cells within 0.1 %.)
constexpr double halved_above = 0.32;

// The coarsening depths inside the box, each a level's top (level 0 from the surface).
std::vector<double> level_tops(const BoxSpec& s) {
  std::vector<double> tops{0.0};
  for (double d : s.coarsening_depths)
    if (d > tops.back() && d < s.depth) tops.push_back(d);
  return tops;
}

// Cells along one direction of the surface level: a multiple of 2^levels, none longer than h.
int cells_along(double length, double h, int levels) {
  const int unit = 1 << levels;
  return unit * static_cast<int>(std::ceil(length / (h * unit) - 1e-9));
}

// The node planes' depths from `top` to `bottom`, each interface among them, no cell thicker
// than `h` where dipping interfaces have moved them (`thickening` at a lattice depth: the most
// its cells thicken).
std::vector<double> depth_planes(double top, double bottom, double h,
                                 const std::vector<double>& interfaces,
                                 const std::function<double(double)>& thickening) {
  std::vector<double> stops{top};
  for (double d : interfaces)  // (ascending; one stop for planes closer than 1e-9 h)
    if (d > stops.back() + 1e-9 * h && d < bottom - 1e-9 * h) stops.push_back(d);
  stops.push_back(bottom);
  std::vector<double> planes{top};
  for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
    const double gap = (stops[i + 1] - stops[i]) * thickening(0.5 * (stops[i] + stops[i + 1]));
    const int n = std::max(1, static_cast<int>(std::ceil(gap / h - 1e-9)));
    for (int k = 1; k < n; ++k) planes.push_back(stops[i] + (stops[i + 1] - stops[i]) * k / n);
    planes.push_back(stops[i + 1]);
  }
  return planes;
}

// A node plane on each of `planes`: the nearest inner line of `base` moves onto it when within
// 0.35 h for a feature's face (its cells stay within 0.65-1.35 h, every level's the same; at 0.3
// a house's slab 1 m from a line added a plane, whose 1 m cells were halved to 0.5 m under it),
// 0.3 h for the shaped ground's planes from `shaped_from` on (as validated), else a plane is added
// to the surface level's lines only (`fine`), its cells' nodes hanging on the coarser level's faces
// below (the features lie above it). Refuses a face on the border or planes closer than h / 20.
void place_planes(std::vector<double>& base, std::vector<double>& fine,
                  const std::vector<double>& planes, std::size_t shaped_from, double h,
                  const char* axis) {
  std::vector<char> moved(base.size(), 0);
  std::vector<double> added;
  for (std::size_t p = 0; p < planes.size(); ++p) {
    const double v = planes[p], reach = (p < shaped_from ? 0.35 : 0.3) * h;
    if (!(v > base.front() + 0.05 * h && v < base.back() - 0.05 * h))
      throw std::invalid_argument(std::string("box mesh: a feature's face at ") + axis + " = " +
                                  std::to_string(v) + " m lies on or beyond the box's border");
    const auto it = std::lower_bound(base.begin(), base.end(), v);
    int i = static_cast<int>(it - base.begin());
    if (i > 0 && v - base[i - 1] < base[i] - v) --i;
    const bool inner = i > 0 && i < static_cast<int>(base.size()) - 1;
    if (inner && std::abs(base[i] - v) <= reach && (!moved[i] || base[i] == v)) {
      base[i] = v, moved[i] = 1;
    } else {
      added.push_back(v);
    }
  }
  fine = base;
  fine.insert(fine.end(), added.begin(), added.end());
  std::sort(fine.begin(), fine.end());
  fine.erase(std::unique(fine.begin(), fine.end()), fine.end());
  for (std::size_t i = 0; i + 1 < fine.size(); ++i)
    if (fine[i + 1] - fine[i] < 0.05 * h)
      throw std::invalid_argument(std::string("box mesh: two features' faces along ") + axis +
                                  " lie within " + std::to_string(fine[i + 1] - fine[i]) +
                                  " m of each other or of a node plane (at least " +
                                  std::to_string(0.05 * h) + " m)");
}

// The node planes a shaped surface needs across the road (topography.h): an embankment's toes,
// a cutting's walls and the ends of the ground it moves.
std::vector<double> topography_planes(const BoxSpec& s) {
  const Topography& t = s.topography;
  if (t.flat()) return {};
  std::vector<double> offsets{t.kind == Topography::Kind::embankment ? t.foot_half_width()
                                                                     : t.road_half_width()};
  if (t.kind == Topography::Kind::cutting)
    offsets.push_back(t.road_half_width() + t.cutting_reach(s.element_size));
  std::vector<double> planes;
  for (double o : offsets) {
    planes.push_back(t.centre_y + o);
    if (!s.half) planes.push_back(t.centre_y - o);
  }
  return planes;
}

// Depth planes that stay or tilt (the surface, the interfaces, the bottom) and where each
// lies under (x, y): the nodes between two move along z in proportion. A dipping plane levels
// off in the absorbing layer (`level_off`: x0, x1, y0, y1 of the box inside it, on the
// coarsest lattice's lines): the ground is extruded through the layer along its normal (the
// layer's stretch across cells tilted through it was measured unstable). The moves are linear
// inside, so that box's corners bound how much the cells between two planes thin or thicken.
class DepthAnchors {
 public:
  DepthAnchors(const BoxSpec& s, const std::array<double, 4>& level_off) : level_off_(level_off) {
    add(0, Eigen::Vector2d::Zero());
    for (double d : s.interfaces) add(d, Eigen::Vector2d::Zero());
    for (const DippingPlane& p : s.dipping) add(p.depth, p.gradient);
    if (!s.dipping.empty() && s.absorbing_layer > 0) add(s.depth - s.absorbing_layer, {0, 0});
    add(s.depth, Eigen::Vector2d::Zero());
    std::sort(anchors_.begin(), anchors_.end(),
              [](const Anchor& a, const Anchor& b) { return a.depth < b.depth; });
    const auto [x0, x1, y0, y1] = level_off;
    corners_ = {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x0, y1), Eigen::Vector2d(x1, y0),
                Eigen::Vector2d(x1, y1)};
  }
  bool any_dip() const {
    return std::any_of(anchors_.begin(), anchors_.end(),
                       [](const Anchor& a) { return !a.gradient.isZero(); });
  }
  // The depth a lattice depth d takes under (x, y).
  double depth(double d, double x, double y) const {
    if (d <= 0 || d >= anchors_.back().depth) return d;
    const std::size_t j = interval(d);
    const Anchor &a = anchors_[j - 1], &b = anchors_[j];
    const Eigen::Vector2d inside(std::clamp(x, level_off_[0], level_off_[1]),
                                 std::clamp(y, level_off_[2], level_off_[3]));
    const double ta = a.at(inside), tb = b.at(inside);
    return ta + (d - a.depth) * (tb - ta) / (b.depth - a.depth);
  }
  // The most the cells about lattice depth d thicken (1 where nothing dips).
  double largest_ratio(double d) const {
    if (d <= 0 || d >= anchors_.back().depth) return 1;
    double r = 0;
    for (const auto& c : corners_) r = std::max(r, ratio(interval(d), c));
    return r;
  }
  // The least ratio of the cells' thickness to the lattice's.
  double least_ratio() const {
    double least = 1;
    for (std::size_t j = 1; j < anchors_.size(); ++j)
      for (const auto& c : corners_) least = std::min(least, ratio(j, c));
    return least;
  }
  // Refuses planes that cross or come within a quarter of their distance at x = y = 0 (the
  // lattice gives the thickened cells more planes, the thinned ones thin the step).
  void check() const {
    for (std::size_t j = 1; j < anchors_.size(); ++j)
      for (const auto& c : corners_)
        if (!(ratio(j, c) >= 0.25))
          throw std::invalid_argument(
              "box mesh: a dipping interface comes within a quarter of its distance at x = y = "
              "0 of the plane above or below it (or crosses it) at the box's corner (" +
              std::to_string(c.x()) + ", " + std::to_string(c.y()) +
              "): dip it less or shrink the box");
  }

 private:
  struct Anchor {
    double depth;
    Eigen::Vector2d gradient;
    double at(const Eigen::Vector2d& p) const { return depth + gradient.dot(p); }
  };
  std::size_t interval(double d) const {
    std::size_t j = 1;
    while (j + 1 < anchors_.size() && anchors_[j].depth < d) ++j;
    return j;
  }
  double ratio(std::size_t j, const Eigen::Vector2d& c) const {
    return (anchors_[j].at(c) - anchors_[j - 1].at(c)) /
           (anchors_[j].depth - anchors_[j - 1].depth);
  }
  void add(double d, const Eigen::Vector2d& g) {
    for (Anchor& a : anchors_)
      if (std::abs(a.depth - d) < 1e-9) {
        if (!g.isZero()) a.gradient = g;
        return;
      }
    anchors_.push_back({d, g});
  }
  std::vector<Anchor> anchors_;
  std::array<double, 4> level_off_;
  std::array<Eigen::Vector2d, 4> corners_;
};

struct Lattice {
  std::vector<double> x, y;                 // the surface level's planes
  std::vector<double> x_base, y_base;       // the lattice the coarser levels take every 2^L-th of
  std::vector<std::vector<double>> depths;  // per level, its z planes (depths, top down)
  std::vector<double> fill_heights;         // an embankment's z planes from 0 up
  std::array<double, 4> level_off{};        // where dipping planes level off (DepthAnchors)
  std::vector<FeatureDepth> local;          // feature depths whose planes end beside them
};

// The thinner of the two cells a depth d makes in the cell of `planes` it lies in, that cell
// halved first where thicker than `split` (a refined cell's); 0 when d is one of the planes.
double cut_thickness(const std::vector<double>& planes, double d, double split, double q) {
  for (std::size_t i = 0; i + 1 < planes.size(); ++i) {
    double a = planes[i], b = planes[i + 1];
    if (d < a - q || d > b + q) continue;
    if (b - a > split) (d < 0.5 * (a + b) ? b : a) = 0.5 * (a + b);
    return std::max(0.0, std::min(d - a, b - d));
  }
  return 0;
}

// The spec with each feature depth's plane through the box (among the interfaces) or ending
// beside the feature (left in feature_depths: box_mesh.h says which).
BoxSpec resolved(const BoxSpec& s) {
  BoxSpec r = s;
  r.feature_depths.clear();
  const double h = s.element_size, split = halved_above * h, q = 1e-9 * h;
  const double level_bottom = s.coarsening_depths.empty() ? s.depth : s.coarsening_depths.front();
  auto flat = [](double) { return 1.0; };
  for (const FeatureDepth& f : s.feature_depths) {
    std::vector<double> with = s.interfaces;
    with.push_back(f.depth);
    std::sort(with.begin(), with.end());
    const std::vector<double> through = depth_planes(0, level_bottom, h, with, flat);
    const auto at = std::find_if(through.begin(), through.end(),
                                 [&](double p) { return std::abs(p - f.depth) <= q; });
    double beside = h;  // the thinner cell beside the plane through the box
    if (at != through.end()) {
      if (at != through.begin()) beside = std::min(beside, *at - *(at - 1));
      if (at + 1 != through.end()) beside = std::min(beside, *(at + 1) - *at);
    }
    const double cut =
        cut_thickness(depth_planes(0, level_bottom, h, s.interfaces, flat), f.depth, split, q);
    // (A dipping interface's planes move the nodes between them: the cut would not stay flat.)
    if (f.depth < level_bottom && beside < split && cut >= beside * (1 - 1e-9) && s.dipping.empty())
      r.feature_depths.push_back(f);
    else
      r.interfaces.push_back(f.depth);
  }
  std::sort(r.interfaces.begin(), r.interfaces.end());
  r.interfaces.erase(std::unique(r.interfaces.begin(), r.interfaces.end(),
                                 [&](double a, double b) { return std::abs(a - b) <= q; }),
                     r.interfaces.end());
  return r;
}

// The box inside the absorbing layer, on the coarsest level's lines nearest its faces (the
// whole box without a layer).
std::array<double, 4> level_off_box(const BoxSpec& s, const Lattice& l, int levels) {
  const std::size_t step = std::size_t(1) << levels;
  auto nearest = [&](const std::vector<double>& lines, double v) {
    double best = lines.front();
    for (std::size_t i = 0; i < lines.size(); i += step)
      if (std::abs(lines[i] - v) < std::abs(best - v)) best = lines[i];
    return best;
  };
  const double a = s.absorbing_layer;
  return {nearest(l.x_base, s.centre.x() - s.half_length + a),
          nearest(l.x_base, s.centre.x() + s.half_length - a),
          s.half ? l.y_base.front() : nearest(l.y_base, s.centre.y() - s.half_width + a),
          nearest(l.y_base, s.centre.y() + s.half_width - a)};
}

Lattice lattice(const BoxSpec& s) {
  const std::vector<double> tops = level_tops(s);
  const int levels = static_cast<int>(tops.size()) - 1;
  const double h = s.element_size;
  Lattice l;
  const int nx = cells_along(2 * s.half_length, h, levels);
  const double width = s.half ? s.half_width : 2 * s.half_width;
  const int ny = cells_along(width, h, levels);
  const double x0 = s.centre.x() - s.half_length,
               y0 = s.half ? s.centre.y() : s.centre.y() - s.half_width;
  for (int i = 0; i <= nx; ++i) l.x_base.push_back(x0 + 2 * s.half_length * i / nx);
  for (int j = 0; j <= ny; ++j) l.y_base.push_back(y0 + width * j / ny);
  place_planes(l.x_base, l.x, s.x_planes, s.x_planes.size(), h, "x");
  std::vector<double> y_planes = s.y_planes;
  for (double y : topography_planes(s)) y_planes.push_back(y);
  place_planes(l.y_base, l.y, y_planes, s.y_planes.size(), h, "y");
  std::vector<double> interfaces = s.interfaces;
  if (s.topography.kind == Topography::Kind::cutting) interfaces.push_back(s.topography.height);
  if (!s.dipping.empty() && s.absorbing_layer > 0)
    interfaces.push_back(s.depth - s.absorbing_layer);
  std::sort(interfaces.begin(), interfaces.end());
  l.level_off = level_off_box(s, l, levels);
  l.local = s.feature_depths;
  const DepthAnchors anchors(s, l.level_off);
  anchors.check();
  for (int level = 0; level <= levels; ++level) {
    const double bottom = level < levels ? tops[level + 1] : s.depth;
    l.depths.push_back(depth_planes(tops[level], bottom, h * (1 << level), interfaces,
                                    [&](double d) { return anchors.largest_ratio(d); }));
  }
  if (s.topography.kind == Topography::Kind::embankment) {
    const int n = std::max(1, static_cast<int>(std::ceil(s.topography.height / h - 1e-9)));
    for (int k = 0; k <= n; ++k) l.fill_heights.push_back(s.topography.height * k / n);
  }
  return l;
}

// The embankment's fill stands on the cells whose centre lies within its base.
bool under_fill(const BoxSpec& s, double y) {
  return s.topography.kind == Topography::Kind::embankment &&
         std::abs(y - s.topography.centre_y) < s.topography.foot_half_width();
}

// The cutting's ground taken away over the road's bottom.
bool in_cutting(const BoxSpec& s, const Eigen::Vector3d& centre) {
  const Topography& t = s.topography;
  return t.kind == Topography::Kind::cutting &&
         std::abs(centre.y() - t.centre_y) < t.road_half_width() && -centre.z() < t.height;
}

// A lattice point where the shaped ground puts it.
Eigen::Vector3d shaped(const BoxSpec& s, const Eigen::Vector3d& p) {
  return {p.x(), shaped_y(s.topography, s.topography.cutting_reach(s.element_size), p.y(), p.z()),
          p.z()};
}

bool in_void(const BoxSpec& s, const Eigen::Vector3d& centre) {
  return in_cutting(s, centre) ||
         std::any_of(s.voids.begin(), s.voids.end(), [&](const VoidRegion& v) {
           return centre.x() > v.x_min && centre.x() < v.x_max && centre.y() > v.y_min &&
                  centre.y() < v.y_max && -centre.z() < v.depth;
         });
}

// By where the cell's centre lies on the shaped ground, its depth below the surface there (a
// ground cell under an embankment's fill by its top's: the tyres' near field reaches through
// the fill into it, as into the surface cells of flat ground).
bool refined(const BoxSpec& s, const Eigen::Vector3d& lattice_centre, double top) {
  const Eigen::Vector3d centre = shaped(s, lattice_centre);
  const bool under = under_fill(s, lattice_centre.y()) && top <= 0;
  const double depth = s.topography.surface(centre.y()) - (under ? top : centre.z());
  return std::any_of(s.refined.begin(), s.refined.end(), [&](const RefinedRegion& r) {
    return centre.x() > r.x_min && centre.x() < r.x_max && centre.y() > r.y_min &&
           centre.y() < r.y_max && depth < r.depth;
  });
}

class BoxBuilder {
 public:
  explicit BoxBuilder(const BoxSpec& s) : s_(s), l_(lattice(s)), q_(1e-9 * s.element_size) {}

  HexMesh build() {
    mesh_.shape = DomainShape::box;
    mesh_.centre = Eigen::Vector3d(s_.centre.x(), s_.centre.y(), 0);
    mesh_.extent = Eigen::Vector3d(s_.half_length, s_.half_width, s_.depth);
    mesh_.core_half_width = s_.half_length;
    mesh_.radius = std::sqrt(s_.half_length * s_.half_length + s_.half_width * s_.half_width +
                             s_.depth * s_.depth);
    const int levels = static_cast<int>(l_.depths.size());
    const bool any_refined = !s_.refined.empty();
    // Cells cut by a feature's plane that ends beside it are one level finer than the halved
    // ones, so that their nodes hang on their neighbours' faces.
    const int cut = l_.local.empty() ? 0 : 1;
    mesh_.refined_level = cut;
    for (int level = 0; level < levels; ++level) {
      if (level > 0) mesh_.coarsened_below.push_back(l_.depths[level].front());
      const auto& z = l_.depths[level];
      // Refined cells keep off the last layer above a coarser level (2:1 between neighbours).
      const int refinable =
          levels > 1 ? static_cast<int>(z.size()) - 2 : static_cast<int>(z.size()) - 1;
      // The surface level on its lines, features' planes included; coarser levels on the
      // base lattice's every 2^level-th.
      const std::vector<double>& xs = level == 0 ? l_.x : l_.x_base;
      const std::vector<double>& ys = level == 0 ? l_.y : l_.y_base;
      const std::size_t step = level == 0 ? 1 : std::size_t(1) << level;
      for (std::size_t k = 0; k + 1 < z.size(); ++k)
        for (std::size_t j = 0; j + step < ys.size(); j += step)
          for (std::size_t i = 0; i + step < xs.size(); i += step) {
            const Eigen::Vector3d lo(xs[i], ys[j], -z[k + 1]),
                hi(xs[i + step], ys[j + step], -z[k]);
            if (level == 0 && static_cast<int>(k) < refinable &&
                refined(s_, 0.5 * (lo + hi), hi.z()))
              add_split_cell(lo, hi, cut);
            else
              add_cut_cell(lo, hi, level + (any_refined ? 1 : 0) + cut);
          }
    }
    add_fill((any_refined ? 1 : 0) + cut);
    if (!any_refined && levels == 1 && l_.local.empty()) mesh_.levels.clear();
    const DepthAnchors anchors(s_, l_.level_off);
    if (anchors.any_dip())
      for (Eigen::Vector3d& p : mesh_.nodes) p.z() = -anchors.depth(-p.z(), p.x(), p.y());
    for (Eigen::Vector3d& p : mesh_.nodes) p = shaped(s_, p);
    orient_surface();
    return std::move(mesh_);
  }

 private:
  int node(const Eigen::Vector3d& p) {
    const std::array<long, 3> key{std::lround(p.x() / q_), std::lround(p.y() / q_),
                                  std::lround(p.z() / q_)};
    const auto [it, added] = index_.try_emplace(key, static_cast<int>(mesh_.nodes.size()));
    if (added) {
      mesh_.nodes.push_back(p);
      if (s_.half && std::abs(p.y() - s_.centre.y()) <= q_)
        mesh_.symmetry_nodes.push_back(it->second);
    }
    return it->second;
  }

  // An embankment's cells on the surface level's columns under its base, refined like the
  // ground's surface cells near the loads.
  void add_fill(int unrefined_level) {
    const auto& z = l_.fill_heights;
    for (std::size_t k = 0; k + 1 < z.size(); ++k)
      for (std::size_t j = 0; j + 1 < l_.y.size(); ++j)
        for (std::size_t i = 0; i + 1 < l_.x.size(); ++i) {
          const Eigen::Vector3d lo(l_.x[i], l_.y[j], z[k]), hi(l_.x[i + 1], l_.y[j + 1], z[k + 1]);
          if (!under_fill(s_, 0.5 * (lo.y() + hi.y()))) continue;
          if (refined(s_, 0.5 * (lo + hi), hi.z()))
            add_split_cell(lo, hi, unrefined_level - 1);
          else
            add_cut_cell(lo, hi, unrefined_level);
        }
  }

  // The surface faces' corners where the shaped ground puts them, each face counter-clockwise
  // seen from above (a slope's, taken from a cell's side, may come the other way round).
  void orient_surface() {
    for (SurfaceFace& f : mesh_.surface) {
      for (int a = 0; a < 4; ++a) f.corner[a] = mesh_.nodes[f.nodes[a]].head<2>();
      double area = 0;
      for (int a = 0; a < 4; ++a) {
        const Eigen::Vector2d &p = f.corner[a], &q = f.corner[(a + 1) % 4];
        area += p.x() * q.y() - q.x() * p.y();
      }
      if (area < 0) {
        std::swap(f.nodes[1], f.nodes[3]);
        std::swap(f.corner[1], f.corner[3]);
      }
    }
  }

  // A surface face on these nodes (its corners' (x, y) set by orient_surface).
  static SurfaceFace face(const std::array<int, 4>& nodes) {
    SurfaceFace f{nodes, {}};
    f.corner.fill(Eigen::Vector2d::Zero());
    return f;
  }

  // The column's top at the cell's centre line: the crest, the cutting's floor or z = 0.
  double column_top(double y) const {
    const Topography& t = s_.topography;
    if (under_fill(s_, y)) return t.height;
    if (t.kind == Topography::Kind::cutting && std::abs(y - t.centre_y) < t.road_half_width())
      return -t.height;
    return 0;
  }

  // The cell's faces on the free surface: its top where it tops its column, and the sides that
  // become an embankment's or a cutting's slopes.
  void add_surface_faces(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                         const std::array<int, 8>& c) {
    auto at = [&](double v, double edge) { return std::abs(v - edge) <= q_; };
    if (at(hi.z(), column_top(0.5 * (lo.y() + hi.y()))))
      mesh_.surface.push_back(face({c[4], c[5], c[6], c[7]}));
    const Topography& t = s_.topography;
    if (t.flat()) return;
    const bool fill = t.kind == Topography::Kind::embankment && lo.z() >= -q_;
    const bool beside_cutting =
        t.kind == Topography::Kind::cutting && hi.z() <= q_ && lo.z() >= -t.height - q_;
    const double edge = fill ? t.foot_half_width() : t.road_half_width();
    if (!fill && !beside_cutting) return;
    // The fill's outer sides face away from the road, the cutting's walls towards it.
    const double low_side = fill ? t.centre_y - edge : t.centre_y + edge;
    const double high_side = fill ? t.centre_y + edge : t.centre_y - edge;
    if (at(lo.y(), low_side)) mesh_.surface.push_back(face({c[0], c[1], c[5], c[4]}));
    if (at(hi.y(), high_side)) mesh_.surface.push_back(face({c[3], c[2], c[6], c[7]}));
  }

  // Halved along each direction in which the cell is thicker than `halved_above` element
  // sizes: a thin layer's or a feature's cells keep their thickness (halving it would halve the
  // step for no gain in the near field, which they resolve already). The lattice's lines run
  // through the box, so neighbours across a face are halved alike along it (conforming), or
  // one of them not at all (its face then coarse, the other's nodes hanging on it).
  void add_split_cell(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int level) {
    std::array<int, 3> parts;
    for (int d = 0; d < 3; ++d) parts[d] = hi[d] - lo[d] > halved_above * s_.element_size ? 2 : 1;
    for (int k = 0; k < parts[2]; ++k)
      for (int j = 0; j < parts[1]; ++j)
        for (int i = 0; i < parts[0]; ++i) {
          const std::array<int, 3> at{i, j, k};
          Eigen::Vector3d a, b;
          for (int d = 0; d < 3; ++d) {
            a[d] = lo[d] + (hi[d] - lo[d]) * at[d] / parts[d];
            b[d] = at[d] + 1 == parts[d] ? hi[d] : lo[d] + (hi[d] - lo[d]) * (at[d] + 1) / parts[d];
          }
          add_cut_cell(a, b, level);
        }
  }

  // The cell lo..hi, cut at the planes of features that end beside them where its column lies
  // under one (the pieces at level 0), less the pieces in a void (an open trench).
  void add_cut_cell(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int level) {
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    std::vector<double> cuts;
    for (const FeatureDepth& f : l_.local)
      if (centre.x() > f.x_min && centre.x() < f.x_max && centre.y() > f.y_min &&
          centre.y() < f.y_max && -f.depth > lo.z() + q_ && -f.depth < hi.z() - q_)
        cuts.push_back(-f.depth);
    if (cuts.empty()) {
      if (!in_void(s_, centre)) add_cell(lo, hi, level);
      return;
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.insert(cuts.begin(), lo.z());
    cuts.push_back(hi.z());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const Eigen::Vector3d a(lo.x(), lo.y(), cuts[k]), b(hi.x(), hi.y(), cuts[k + 1]);
      if (!in_void(s_, 0.5 * (a + b))) add_cell(a, b, 0);
    }
  }

  // The cell lo..hi in hex8 order (bottom face counter-clockwise from (-1, -1), then the top),
  // its faces on the surface and on the border.
  void add_cell(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int level) {
    std::array<int, 8> c;
    for (int v = 0; v < 8; ++v) {
      const bool px = v == 1 || v == 2 || v == 5 || v == 6,
                 py = v == 2 || v == 3 || v == 6 || v == 7;
      c[v] = node({px ? hi.x() : lo.x(), py ? hi.y() : lo.y(), v >= 4 ? hi.z() : lo.z()});
    }
    mesh_.elements.push_back(c);
    mesh_.levels.push_back(level);
    add_surface_faces(lo, hi, c);
    auto at = [&](double v, double edge) { return std::abs(v - edge) <= q_; };
    if (at(lo.x(), l_.x.front())) mesh_.border.push_back({{c[0], c[3], c[7], c[4]}});
    if (at(hi.x(), l_.x.back())) mesh_.border.push_back({{c[1], c[2], c[6], c[5]}});
    if (!s_.half && at(lo.y(), l_.y.front())) mesh_.border.push_back({{c[0], c[1], c[5], c[4]}});
    if (at(hi.y(), l_.y.back())) mesh_.border.push_back({{c[3], c[2], c[6], c[7]}});
    if (at(-lo.z(), s_.depth)) mesh_.border.push_back({{c[0], c[1], c[2], c[3]}});
  }

  const BoxSpec& s_;
  Lattice l_;
  double q_;  // positions equal to within this are one node [m]
  HexMesh mesh_;
  std::map<std::array<long, 3>, int> index_;
};

void check(const BoxSpec& s) {
  if (!(s.half_length > 0 && s.half_width > 0 && s.depth > 0))
    throw std::invalid_argument("box mesh: the half-length, half-width and depth must be positive");
  if (!(s.element_size > 0))
    throw std::invalid_argument("box mesh: the element size must be positive");
  const Topography& t = s.topography;
  if (t.flat()) return;
  if (!s.dipping.empty())
    throw std::invalid_argument(
        "box mesh: dipping interfaces under an embankment or cutting are not modelled yet");
  if (!(t.height > 0 && t.top_width > 0 && t.slope >= 0))
    throw std::invalid_argument(
        "box mesh: an embankment's or cutting's height and width must be positive, its slope "
        "not negative");
  if (t.moved_half_width(s.element_size) + s.element_size > s.half_width ||
      (s.half && std::abs(t.centre_y - s.centre.y()) > 1e-9) ||
      (!s.half &&
       std::abs(t.centre_y - s.centre.y()) + t.moved_half_width(s.element_size) + s.element_size >
           s.half_width))
    throw std::invalid_argument("box mesh: the embankment or cutting reaches the box's sides");
  if (t.kind == Topography::Kind::cutting && !s.coarsening_depths.empty() &&
      s.coarsening_depths.front() < t.height + s.element_size)
    throw std::invalid_argument(
        "box mesh: a cutting must end a cell above the first coarsening depth");
}

}  // namespace

HexMesh make_box_mesh(const BoxSpec& given) {
  check(given);
  const BoxSpec spec = resolved(given);
  return BoxBuilder(spec).build();
}

std::array<double, 4> box_level_off(const BoxSpec& given) {
  check(given);
  return lattice(resolved(given)).level_off;
}

double box_thinnest_cell(const BoxSpec& given) {
  check(given);
  const BoxSpec spec = resolved(given);
  const Lattice l = lattice(spec);
  // Refined cells are halved where thicker than halved_above element sizes.
  const double split = spec.refined.empty() ? 1e300 : halved_above * spec.element_size;
  double thinnest = spec.element_size;
  auto scan = [&](const std::vector<double>& lines) {
    for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
      const double side = std::abs(lines[i + 1] - lines[i]);
      thinnest = std::min(thinnest, side > split ? 0.5 * side : side);
    }
  };
  scan(l.x), scan(l.y), scan(l.depths.front()), scan(l.fill_heights);
  for (const FeatureDepth& f : l.local)  // (under the feature: its own cells, or void)
    thinnest = std::min(thinnest, cut_thickness(l.depths.front(), f.depth, split, 0));
  // The shaped ground narrows cells across the road: an embankment's towards its crest, a
  // cutting's beside its walls (by at most a third: topography.h).
  const Topography& t = spec.topography;
  if (t.kind == Topography::Kind::embankment)
    thinnest *= t.road_half_width() / t.foot_half_width();
  else if (t.kind == Topography::Kind::cutting)
    thinnest *= 1 - t.slope * t.height / t.cutting_reach(spec.element_size);
  thinnest *= DepthAnchors(spec, l.level_off).least_ratio();
  return thinnest;
}

long box_element_count(const BoxSpec& given) {
  check(given);
  const BoxSpec spec = resolved(given);
  const Lattice l = lattice(spec);
  long cells = 0;
  for (std::size_t level = 0; level < l.depths.size(); ++level) {
    const long step = 1L << level;
    const auto& xs = level == 0 ? l.x : l.x_base;
    const auto& ys = level == 0 ? l.y : l.y_base;
    cells += static_cast<long>(l.depths[level].size() - 1) * ((xs.size() - 1) / step) *
             ((ys.size() - 1) / step);
  }
  if (!l.fill_heights.empty()) {
    long fill_columns = 0;
    for (std::size_t j = 0; j + 1 < l.y.size(); ++j)
      fill_columns += under_fill(spec, 0.5 * (l.y[j] + l.y[j + 1]));
    cells += static_cast<long>(l.fill_heights.size() - 1) * (l.x.size() - 1) * fill_columns;
  }
  // Each refined region adds seven cells per surface-level cell it holds, roughly; each cut
  // under a feature one per halved column.
  const double h = spec.element_size;
  for (const FeatureDepth& f : l.local)
    cells += static_cast<long>(std::ceil(2 * (f.x_max - f.x_min) / h) *
                               std::ceil(2 * (f.y_max - f.y_min) / h));
  for (const RefinedRegion& r : spec.refined)
    cells += 7L * static_cast<long>(std::ceil((r.x_max - r.x_min) / h) *
                                    std::ceil((r.y_max - r.y_min) / h) * std::ceil(r.depth / h));
  return cells;
}

}  // namespace soil
