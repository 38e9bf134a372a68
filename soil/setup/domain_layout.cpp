#include "setup/domain_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace soil {
namespace {

Eigen::Vector2d default_centre(const RunDescription& run, const std::vector<LoadHistory>& loads) {
  if (run.domain_centre) return {(*run.domain_centre)[0], (*run.domain_centre)[1]};
  if (run.pulse) return {run.pulse->x, run.pulse->y};
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const auto [x0, x1] = loads[i].x_range(run.case_duration(i));
    lo = std::min(lo, x0), hi = std::max(hi, x1);
  }
  return {0.5 * (lo + hi), 0.0};
}

// Loads must stay clear of the border, receivers inside it.
void check_inside(const RunDescription& run, const Eigen::Vector2d& c, double clearance,
                  double layer, const std::vector<LoadHistory>& loads) {
  const double R = run.domain_radius - layer;
  const std::string where =
      layer > 0 ? fmt::format(
                      "domain of radius {} m around ({}, {}) inside its absorbing layer "
                      "of {} m",
                      run.domain_radius, c.x(), c.y(), layer)
                : fmt::format("domain of radius {} m around ({}, {})", R, c.x(), c.y());
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const double reach = loads[i].reach_from(c.x(), c.y(), run.case_duration(i));
    if (reach > R - clearance)
      throw std::invalid_argument(fmt::format(
          "{}: load: the tyres of {} reach {:.2f} m from the centre, outside the {} (set "
          "domain.radius to at least {:.1f} m or move domain.centre)",
          run.file, run.load_cases[i].file, reach, where,
          // The default layer is at most R/4 of the radius asked for.
          reach + clearance + (run.absorbing_layer ? layer : (reach + clearance) / 3)));
  }
  if (run.pulse &&
      std::hypot(run.pulse->x - c.x(), run.pulse->y - c.y()) + run.pulse->half_size > R - clearance)
    throw std::invalid_argument(
        fmt::format("{}: load.pulse: the load lies outside the {}", run.file, where));
  for (const auto& [x, y] : run.receivers)
    if (std::hypot(x - c.x(), y - c.y()) >= R)
      throw std::invalid_argument(fmt::format(
          "{}: receivers: receiver ({}, {}) lies outside the {}", run.file, x, y, where));
}

// A box's: loads clear of its absorbing layer, receivers inside it.
void check_inside_box(const RunDescription& run, const Eigen::Vector2d& c, double clearance,
                      double layer, const std::vector<LoadHistory>& loads) {
  const double ax = run.box_extent[0] - layer, ay = run.box_extent[1] - layer;
  const std::string where = fmt::format(
      "box of half-length {} m and half-width {} m around ({}, {}) inside its absorbing layer of "
      "{} m",
      run.box_extent[0], run.box_extent[1], c.x(), c.y(), layer);
  auto outside = [&](double x, double y, double margin) {
    return std::abs(x - c.x()) > ax - margin || std::abs(y - c.y()) > ay - margin;
  };
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const auto [x0, x1] = loads[i].x_range(run.case_duration(i));
    for (const auto& [y0, y1] : loads[i].lateral_bands(run.case_duration(i)))
      if (outside(x0, y0, clearance) || outside(x1, y1, clearance))
        throw std::invalid_argument(fmt::format(
            "{}: load: the tyres of {} reach outside the {} (set domain.half_length and "
            "domain.half_width, or move domain.centre)",
            run.file, run.load_cases[i].file, where));
  }
  if (run.pulse && outside(run.pulse->x, run.pulse->y, run.pulse->half_size + clearance))
    throw std::invalid_argument(
        fmt::format("{}: load.pulse: the load lies outside the {}", run.file, where));
  for (const auto& [x, y] : run.receivers)
    if (outside(x, y, 0))
      throw std::invalid_argument(fmt::format(
          "{}: receivers: receiver ({}, {}) lies outside the {}", run.file, x, y, where));
}

// The box's surface cells near the loads' footprint, halved (the near field of the tyres).
std::vector<RefinedRegion> near_load_regions(const RunDescription& run, double margin,
                                             const std::vector<LoadHistory>& loads) {
  std::vector<RefinedRegion> regions;
  if (margin <= 0) return regions;
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const auto [x0, x1] = loads[i].x_range(run.case_duration(i));
    for (const auto& [y0, y1] : loads[i].lateral_bands(run.case_duration(i)))
      regions.push_back({x0 - margin, x1 + margin, y0 - margin, y1 + margin, margin});
  }
  if (run.pulse) {
    const double reach = run.pulse->half_size + margin;
    regions.push_back({run.pulse->x - reach, run.pulse->x + reach, run.pulse->y - reach,
                       run.pulse->y + reach, margin});
  }
  return regions;
}

BoxSpec box_spec(const RunDescription& run, const DomainLayout& layout,
                 const std::vector<LoadHistory>& loads) {
  BoxSpec b;
  b.centre = layout.mesh.centre;
  b.half_length = run.box_extent[0], b.half_width = run.box_extent[1], b.depth = run.box_extent[2];
  b.element_size = layout.mesh.element_size;
  b.interfaces = layout.mesh.interfaces;
  b.half = layout.mesh.half;
  b.coarsening_depths = layout.mesh.coarsening_depths;
  b.refined = near_load_regions(run, run.near_load_refinement.value_or(b.element_size), loads);
  double deepest = 0;
  for (const SiteFeature& f : run.site.features()) {
    // A half box holds the features at y >= centre (their mirror images are the others').
    if (b.half && f.y[1] <= b.centre.y() + 1e-9) continue;
    if (!f.along_road) b.x_planes.insert(b.x_planes.end(), f.x.begin(), f.x.end());
    for (double y : f.y)
      if (!b.half || y > b.centre.y() + 1e-9) b.y_planes.push_back(y);
    for (double d : f.depth)
      if (d > 0 && f.along_road)
        b.interfaces.push_back(d);
      else if (d > 0)
        b.feature_depths.push_back({d, f.x[0], f.x[1], f.y[0], f.y[1]});
    if (f.kind == SiteFeature::Kind::trench)
      b.voids.push_back({f.x[0], f.x[1], f.y[0], f.y[1], f.depth[1]});
    // The cells within an element of a feature halved, like the loads' (its corners and the
    // waves it sends back: measured, 25 % at a receiver 1.5 m in front of a trench without).
    const double m = b.element_size;
    if (!f.along_road)
      b.refined.push_back({f.x[0] - m, f.x[1] + m, f.y[0] - m, f.y[1] + m, f.depth[1] + m});
    deepest = std::max(deepest, f.depth[1]);
  }
  b.topography = run.site.topography();
  b.absorbing_layer = layout.absorbing_layer;
  for (std::size_t i = 0; i < run.site.layers().size(); ++i)
    if (run.site.layers()[i].dips()) {
      const auto& g = run.site.layers()[i].bottom_gradient;
      b.dipping.push_back({run.site.interface_depth(i, 0, 0), {g[0], g[1]}});
    }
  if (b.topography.kind == Topography::Kind::cutting)
    deepest = std::max(deepest, b.topography.height);
  // (Features that touch share a depth: one plane.)
  std::sort(b.interfaces.begin(), b.interfaces.end());
  b.interfaces.erase(std::unique(b.interfaces.begin(), b.interfaces.end(),
                                 [](double a, double c) { return std::abs(a - c) < 1e-9; }),
                     b.interfaces.end());
  // The features' planes are the surface level's: coarser cells only a cell below them.
  std::erase_if(b.coarsening_depths, [&](double d) { return d < deepest + 3 * b.element_size; });
  return b;
}

// Features inside the box and clear of its absorbing layer; no receiver or tyre over a trench.
void check_features(const RunDescription& run, const Eigen::Vector2d& c, double layer,
                    const std::vector<LoadHistory>& loads) {
  const double ax = run.box_extent[0] - layer, ay = run.box_extent[1] - layer,
               az = run.box_extent[2] - layer;
  for (const SiteFeature& f : run.site.features()) {
    if ((!f.along_road && (f.x[0] < c.x() - ax || f.x[1] > c.x() + ax)) || f.y[0] < c.y() - ay ||
        f.y[1] > c.y() + ay || f.depth[1] > az)
      throw std::invalid_argument(fmt::format(
          "{}: {}: lies outside the box inside its absorbing layer (|x - {}| <= {} m, |y - {}| "
          "<= {} m, depth <= {} m): enlarge the domain or move the feature",
          run.file, f.name, c.x(), ax, c.y(), ay, az));
    if (f.kind != SiteFeature::Kind::trench) continue;
    for (const auto& [x, y] : run.receivers)
      if (x >= f.x[0] && x <= f.x[1] && y >= f.y[0] && y <= f.y[1])
        throw std::invalid_argument(fmt::format(
            "{}: receivers: receiver ({}, {}) lies over the open trench {} (no ground there)",
            run.file, x, y, f.name));
    for (std::size_t i = 0; i < loads.size(); ++i) {
      const auto [x0, x1] = loads[i].x_range(run.case_duration(i));
      for (const auto& [y0, y1] : loads[i].lateral_bands(run.case_duration(i)))
        if (x0 < f.x[1] && f.x[0] < x1 && y0 < f.y[1] && f.y[0] < y1)
          throw std::invalid_argument(
              fmt::format("{}: load: the tyres of {} cross the open trench {}", run.file,
                          run.load_cases[i].file, f.name));
    }
    if (run.pulse &&
        std::abs(run.pulse->x - 0.5 * (f.x[0] + f.x[1])) <
            0.5 * (f.x[1] - f.x[0]) + run.pulse->half_size &&
        std::abs(run.pulse->y - 0.5 * (f.y[0] + f.y[1])) <
            0.5 * (f.y[1] - f.y[0]) + run.pulse->half_size)
      throw std::invalid_argument(
          fmt::format("{}: load.pulse: the load lies over the open trench {}", run.file, f.name));
  }
}

// The embankment or cutting inside the box clear of its absorbing layer, no feature where it
// moves the ground, every tyre on the crest's or the floor's flat road (a test pulse may lie
// anywhere: on a slope it pushes vertically).
void check_topography(const RunDescription& run, const Eigen::Vector2d& c, double layer,
                      double element_size, const std::vector<LoadHistory>& loads) {
  const Topography& t = run.site.topography();
  if (t.flat()) return;
  const double moved = t.moved_half_width(element_size);
  const double ay = run.box_extent[1] - layer;
  if (std::abs(t.centre_y - c.y()) + moved > ay - element_size)
    throw std::invalid_argument(fmt::format(
        "{}: site.topography: the ground it shapes (|y - {}| <= {:.2f} m) reaches the box's "
        "absorbing layer (|y - {}| <= {} m, less a cell): widen the box (domain.half_width)",
        run.file, t.centre_y, moved, c.y(), ay));
  for (const SiteFeature& f : run.site.features())
    if (f.y[0] < t.centre_y + moved && f.y[1] > t.centre_y - moved)
      throw std::invalid_argument(fmt::format(
          "{}: {}: lies where site.topography shapes the ground (|y - {}| < {:.2f} m): features "
          "beside an embankment or cutting are not modelled yet",
          run.file, f.name, t.centre_y, moved));
  const double road = t.road_half_width();
  for (std::size_t i = 0; i < loads.size(); ++i)
    for (const auto& [y0, y1] : loads[i].lateral_bands(run.case_duration(i)))
      if (y0 < t.centre_y - road || y1 > t.centre_y + road)
        throw std::invalid_argument(fmt::format(
            "{}: load: the tyres of {} (y {:.2f} to {:.2f} m) leave the {} ({:.2f} m wide about "
            "y = {})",
            run.file, run.load_cases[i].file, y0, y1,
            t.kind == Topography::Kind::embankment ? "embankment's crest" : "cutting's floor",
            t.top_width, t.centre_y));
}

// Empty when half a hemisphere will do; else the reason it will not.
std::string symmetry_obstacle(const RunDescription& run, const Eigen::Vector2d& c,
                              const std::vector<LoadHistory>& loads) {
  for (std::size_t i = 0; i < loads.size(); ++i)
    if (!loads[i].symmetric_about(c.y()))
      return "the tyre loads of " + run.load_cases[i].file +
             " are not mirror images about the centre line";
  if (run.pulse && std::abs(run.pulse->y - c.y()) > 1e-12) return "the test load is off the plane";
  for (const Layer& l : run.site.layers())
    if (l.bottom_gradient[1] != 0) return "a layer's interface dips across the road";
  if (!run.site.topography().flat() && std::abs(run.site.topography().centre_y - c.y()) > 1e-9)
    return "the embankment or cutting is not centred on the centre line";
  // Each feature its own mirror image, or another's (a trench on each side of the road).
  const auto& features = run.site.features();
  auto mirrors = [&](const SiteFeature& a, const SiteFeature& b) {
    return a.kind == b.kind && a.x == b.x && a.depth == b.depth &&
           std::abs(a.y[0] + b.y[1] - 2 * c.y()) < 1e-9 &&
           std::abs(a.y[1] + b.y[0] - 2 * c.y()) < 1e-9 &&
           (a.kind == SiteFeature::Kind::trench ||
            (a.material.shear_wave_speed == b.material.shear_wave_speed &&
             a.material.pressure_wave_speed == b.material.pressure_wave_speed &&
             a.material.density == b.material.density &&
             a.material.damping_ratio == b.material.damping_ratio));
  };
  for (const SiteFeature& f : features)
    if (std::none_of(features.begin(), features.end(),
                     [&](const SiteFeature& g) { return mirrors(f, g); }))
      return f.name + " has no mirror image about the centre line";
  for (const auto& r : run.receivers)
    if (r[1] < c.y() - 1e-12) return "receivers lie on both sides of the plane";
  return "";
}

}  // namespace

DomainLayout plan_domain(const RunDescription& run, const Resolution& resolution,
                         const std::vector<LoadHistory>& loads) {
  DomainLayout layout;
  const Eigen::Vector2d c = default_centre(run, loads);
  layout.shape = run.domain_shape;
  const bool box = run.domain_shape == DomainShape::box;
  const double smallest =
      box ? *std::min_element(run.box_extent.begin(), run.box_extent.end()) : run.domain_radius;
  layout.absorbing_layer =
      run.absorbing_layer.value_or(default_absorbing_layer(smallest, resolution.element_size));
  if (box && layout.absorbing_layer >= 0.5 * smallest)
    throw std::invalid_argument(fmt::format(
        "{}: domain.absorbing_layer: {} m must be less than half the box's smallest extent "
        "({} m)",
        run.file, layout.absorbing_layer, smallest));
  // Loads a node spacing (p per element) clear of the border or the absorbing layer,
  // receivers inside them.
  if (box) {
    check_inside_box(run, c, resolution.element_size / run.order, layout.absorbing_layer, loads);
    check_features(run, c, layout.absorbing_layer, loads);
    check_topography(run, c, layout.absorbing_layer, resolution.element_size, loads);
  } else
    check_inside(run, c, resolution.element_size / run.order, layout.absorbing_layer, loads);
  layout.mesh.centre = c;
  layout.mesh.radius = run.domain_radius;
  layout.mesh.element_size = resolution.element_size;
  layout.mesh.interfaces = run.site.interface_depths();
  // A core of 0.4 R (0.45 R before) leaves the shell's corner cells thicker (a 1.35x longer
  // step) at no loss measured at 2-16 m (docs/validation.md).
  layout.mesh.core_fraction = run.core_fraction.value_or(0.4);
  layout.mesh.path_split = run.path_split;
  layout.mesh.coarsening_depths = resolution.coarsening_depths;
  for (std::size_t i = 0; i < loads.size(); ++i)
    for (const auto& band : loads[i].lateral_bands(run.case_duration(i)))
      layout.mesh.path_bands.push_back(band);
  if (run.use_symmetry) {
    layout.symmetry_note = symmetry_obstacle(run, c, loads);
    layout.mesh.half = layout.symmetry_note.empty();
  }
  if (box) {
    layout.box = box_spec(run, layout, loads);
    // The lattice's own checks (features' planes, an embankment's or cutting's shape, dipping
    // interfaces), named by the run file.
    try {
      box_element_count(layout.box);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: site: {}", run.file, e.what()));
    }
  }
  if (layout.absorbing_layer > 0 && layout.absorbing_layer < 2 * resolution.element_size * 0.999)
    layout.warnings.push_back(fmt::format(
        "the absorbing layer ({:.2f} m) is thinner than two elements ({:.2f} m): its echo grows "
        "(measured 0.3 % at two elements, 1.4 % at one; docs/soil-run-format.md)",
        layout.absorbing_layer, 2 * resolution.element_size));
  // (A receiver a few per cent of R off the line through the centre counts as within.)
  const double half_radius = 0.5 * run.domain_radius;
  if (box) return layout;  // the box's layer lines every side: no radius to keep within
  for (const auto& [x, y] : run.receivers)
    if (const double d = std::hypot(x - c.x(), y - c.y()); d > 1.02 * half_radius)
      layout.warnings.push_back(fmt::format(
          "receiver ({}, {}) lies {:.1f} m from the centre, beyond R/2 = {:.1f} m: {} "
          "(docs/soil-run-format.md)",
          x, y, d, half_radius,
          layout.absorbing_layer > 0
              ? "the border's echo was measured within R/2 only (0.3 % of the direct wave)"
              : "the border's echo there can exceed 5 % of the direct wave"));
  return layout;
}

}  // namespace soil
