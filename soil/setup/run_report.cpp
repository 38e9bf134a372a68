#include "setup/run_report.h"

#include <fmt/format.h>

#include <cmath>

#include "io/file_checksum.h"
#include "mesh/box_mesh.h"
#include "mesh/nodal_mesh.h"

namespace soil {
namespace {

void print_site(const RunDescription& run) {
  fmt::print("site ({} layer{} over a half-space)\n", run.site.layers().size(),
             run.site.layers().size() == 1 ? "" : "s");
  fmt::print("  {:>10} {:>8} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "thickness", "c_s", "c_p", "c_R",
             "rho", "nu", "xi");
  auto row = [](const std::string& thickness, const Material& m) {
    fmt::print("  {:>10} {:>8.1f} {:>8.1f} {:>8.1f} {:>8.0f} {:>6.3f} {:>6.3f}\n", thickness,
               m.shear_wave_speed, m.pressure_wave_speed, m.rayleigh_wave_speed(), m.density,
               m.poisson_ratio(), m.damping_ratio);
  };
  for (const auto& l : run.site.layers()) row(fmt::format("{:.2f} m", l.thickness), l.material);
  row("half-space", run.site.half_space());
  const auto& layers = run.site.layers();
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (!layers[i].dips()) continue;
    const auto& g = layers[i].bottom_gradient;
    fmt::print(
        "  site.layers[{}]'s bottom dips {:.2f} degrees towards {:.1f} degrees (0: +x along the "
        "road, 90: +y across it): {:.2f} m deep under x = y = 0, {:+.4f} m per m along x, {:+.4f} "
        "along y\n",
        i, layers[i].dip_deg(), layers[i].dip_direction_deg(), run.site.interface_depth(i, 0, 0),
        g[0], g[1]);
  }
}

// Size (counted on the mesh), memory and time (estimated: run_estimate.h) of a spectral run.
void print_spectral_estimate(const PreparedRun& p) {
  const long nodes = gll_node_count(p.mesh, p.run.order);
  const RunEstimate& e = p.estimate;
  fmt::print(
      "  spectral elements of order {}: {} GLL nodes, {} DOFs; estimated: {:.0f} steps, memory "
      "{:.0f} MB, stepping {:.0f} s on two cores\n",
      p.run.order, nodes, 3 * nodes, e.steps, e.memory_mb, e.stepping_seconds);
  // The estimate takes one step for all; thin stiff cells are substepped once the run has
  // measured them (stepping/time_levels.h), at a fraction of that cost.
  if (p.mesh.shape == DomainShape::box &&
      p.run.stiff_elements != RunDescription::StiffElements::explicit_step &&
      box_thinnest_cell(p.layout.box) < 0.5 * p.resolution.element_size)
    fmt::print(
        "  (one step for all, set by the thinnest cells: their elements stepped implicitly or "
        "substepped, chosen when the run starts, may take a fraction of it)\n");
}

// An embankment's or cutting's shape across the road, as soilfe meshes it.
void print_topography(const SoilProfile& site) {
  const Topography& t = site.topography();
  if (t.flat()) return;
  if (t.kind == Topography::Kind::embankment) {
    const Material& m = site.fill();
    fmt::print(
        "  site.topography: embankment {:.2f} m high, crest {:.2f} m wide about y = {:.2f} m, "
        "slopes 1 : {:.2f} (toes at {:.2f} m from it), fill c_s {:.0f}, c_p {:.0f} m/s, rho "
        "{:.0f}, xi {:.3f}\n",
        t.height, t.top_width, t.centre_y, t.slope, t.foot_half_width(), m.shear_wave_speed,
        m.pressure_wave_speed, m.density, m.damping_ratio);
  } else {
    fmt::print(
        "  site.topography: cutting {:.2f} m deep, floor {:.2f} m wide about y = {:.2f} m, "
        "slopes 1 : {:.2f} (top edges at {:.2f} m from it)\n",
        t.height, t.top_width, t.centre_y, t.slope, t.foot_half_width());
  }
}

}  // namespace

void print_report(const PreparedRun& p) {
  const RunDescription& run = p.run;
  const Resolution& r = p.resolution;
  fmt::print("soilfe (Bumpwave " BUMPWAVE_VERSION "), run file {}\n", run.file);
  for (std::size_t i = 0; i < p.loads.size(); ++i)
    fmt::print("loads{}: {} tyres, {} samples from {:.3f} s to {:.3f} s (file checksum {})\n",
               run.load_cases[i].name.empty() ? "" : " " + run.load_cases[i].name,
               p.loads[i].tyres.size(), p.loads[i].times.size(), p.loads[i].times.front(),
               p.loads[i].times.back(), bumpwave::file_checksum(run.load_cases[i].file));
  print_site(run);
  if (run.site.largest_damping_ratio() > 0 && run.site.damping_model() == DampingModel::hysteretic)
    fmt::print(
        "damping: the hysteretic modulus fitted over {:.3g}-{:.3g} Hz ({}; viscoelastic "
        "mechanisms from {:.3g} to {:.3g} Hz){}\n",
        run.site.damping_band().low, run.site.damping_band().high, p.reference_frequency_source,
        run.site.damping_band().low / 4, run.site.damping_band().high * 4,
        run.site.uniform_damping() ? "" : ", each layer's weights scaled by its xi");
  else if (run.site.largest_damping_ratio() > 0)
    fmt::print(
        "damping: constant Q over 1-{:.0f} Hz (3 viscoelastic mechanisms){}; the given speeds "
        "at {:.3g} Hz ({})\n",
        run.max_frequency,
        run.site.uniform_damping() ? "" : ", each layer's weights scaled by its xi",
        run.site.reference_frequency().value_or(0), p.reference_frequency_source);
  else
    fmt::print("damping: none (an undamped ground)\n");
  fmt::print("element size {:.3f} m ({:.1f} GLL intervals per shortest wavelength {:.2f} m){}\n",
             r.element_size, run.order * r.shortest_wavelength / r.element_size,
             r.shortest_wavelength, r.under_resolved ? "  WARNING: under-resolved" : "");
  if (p.mesh.elements.empty()) {
    fmt::print(
        "estimated, not built: {} hexahedra, {} DOFs, {:.3g} steps, about {:.0f} MB, {:.0f} s of "
        "stepping on two cores\n  TOO LARGE: {} (soilfe refuses it without --allow-large)\n",
        p.estimate.hexahedra, p.estimate.dofs, p.estimate.steps, p.estimate.memory_mb,
        p.estimate.stepping_seconds, p.estimate.excess);
    return;
  }
  const HexMesh& m = p.mesh;
  if (m.shape == DomainShape::box) {
    const auto fine = std::count(m.levels.begin(), m.levels.end(), m.refined_level);
    fmt::print(
        "{} of half-length {:.1f} m, half-width {:.1f} m, depth {:.1f} m around ({:.2f}, "
        "{:.2f}), every interface a node plane: {} hexahedra, {} vertices\n",
        p.layout.box.half ? "half box (symmetry plane y = centre)" : "box", m.extent.x(),
        m.extent.y(), m.extent.z(), m.centre.x(), m.centre.y(), m.elements.size(), m.nodes.size());
    for (const SiteFeature& f : run.site.features())
      fmt::print(
          "  {}: {} over {}, y {:.2f} to {:.2f} m, depth {:.2f} to {:.2f} m{}\n", f.name,
          f.kind == SiteFeature::Kind::trench ? "open trench"
          : f.along_road                      ? "pavement"
                                              : "block",
          f.along_road ? "the box's length" : fmt::format("x {:.2f} to {:.2f} m", f.x[0], f.x[1]),
          f.y[0], f.y[1], f.depth[0], f.depth[1],
          f.kind == SiteFeature::Kind::trench
              ? " (free walls and floor)"
              : fmt::format(" (c_s {:.0f}, c_p {:.0f} m/s, rho {:.0f}, xi {:.3f})",
                            f.material.shear_wave_speed, f.material.pressure_wave_speed,
                            f.material.density, f.material.damping_ratio));
    print_topography(run.site);
    if (!p.layout.box.refined.empty() && fine > 0)
      fmt::print(
          "  near the loads{}: {} cells of {:.3f} m (halved where thicker than 0.32 of an "
          "element: thin layers' and features' cells keep their thickness)\n",
          run.site.features().empty() ? "" : " and the features", fine, 0.5 * r.element_size);
  } else {
    fmt::print(
        "{} of radius {:.1f} m around ({:.2f}, {:.2f}), core half-width {:.2f} m: {} hexahedra, "
        "{} vertices\n",
        p.layout.mesh.half ? "half hemisphere (symmetry plane y = centre)" : "hemisphere", m.radius,
        m.centre.x(), m.centre.y(), m.core_half_width, m.elements.size(), m.nodes.size());
  }
  if (run.use_symmetry && !p.layout.mesh.half)
    fmt::print("  symmetry not used: {}\n", p.layout.symmetry_note);
  if (m.shape == DomainShape::hemisphere && p.layout.mesh.path_split > 1 &&
      !p.layout.mesh.path_bands.empty())
    fmt::print("  load path: the core's cells under the tyres' lateral bands split {}x across\n",
               p.layout.mesh.path_split);
  if (m.coarsened_below.size() < r.coarsening_depths.size())
    fmt::print(
        "  coarser levels: {} of the {} the ground allows (the next, below {:.2f} m, lies below "
        "the core of {:.2f} m or would cost cells: its lattice needs a finer core)\n",
        m.coarsened_below.size(), r.coarsening_depths.size(),
        r.coarsening_depths[m.coarsened_below.size()], m.core_half_width);
  for (std::size_t i = 0; i < m.coarsened_below.size(); ++i)
    fmt::print("  coarser cells ({:.3f} m) below {:.2f} m, where c_s >= {:.0f} m/s{}\n",
               (2 << i) * r.element_size, m.coarsened_below[i],
               slowest_shear_speed_below(run.site, m.coarsened_below[i]),
               coarse_level_under_resolved(run, r, static_cast<int>(i) + 1, m.coarsened_below[i])
                   ? "  WARNING: under-resolved there"
                   : "");
  for (const std::string& w : p.layout.warnings) fmt::print("  WARNING: {}\n", w);
  if (p.layout.absorbing_layer > 0)
    fmt::print(
        "  border: {} infinite elements (1/r decay) for the static state; while stepping, from "
        "rest on the loads' change, a perfectly matched layer of {:.2f} m ending on dashpots\n",
        m.border.size(), p.layout.absorbing_layer);
  else
    fmt::print(
        "  border: {} infinite elements (1/r decay) for the static state; while stepping, their "
        "reaction held, dashpots rho c_p, rho c_s and springs 4G/R, 3G/R\n",
        m.border.size());
  print_spectral_estimate(p);
}

}  // namespace soil
