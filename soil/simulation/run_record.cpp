#include "simulation/run_record.h"

#include <numbers>

#include "io/file_checksum.h"
#include "mesh/nodal_mesh.h"
#include "setup/resolution.h"

namespace soil {
namespace {

using nlohmann::json;

json material(const Material& m) {
  return {{"cs_m_s", m.shear_wave_speed},
          {"cp_m_s", m.pressure_wave_speed},
          {"rho_kg_m3", m.density},
          {"nu", m.poisson_ratio()},
          {"damping", m.damping_ratio}};
}

json site(const SoilProfile& profile, const std::optional<RunDescription::Pavement>& pavement) {
  json layers = json::array();
  for (const auto& l : profile.layers()) {
    json layer = material(l.material);
    layer["thickness_m"] = l.thickness;
    if (l.dips()) {
      layer["bottom_gradient"] = l.bottom_gradient;  // d(depth)/dx, d(depth)/dy
      layer["dip_deg"] = l.dip_deg();
      layer["dip_direction_deg"] = l.dip_direction_deg();
    }
    layers.push_back(layer);
  }
  json j = {{"layers", layers}, {"halfspace", material(profile.half_space())}};
  // The road's layers: the site's top ones (full width) or the strip's blocks (mesh.features).
  if (pavement)
    j["pavement"] = {{"layers", pavement->layers},
                     {"width_m", pavement->width ? json(*pavement->width) : json(nullptr)}};
  return j;
}

json load_cases(const PreparedRun& p) {
  json cases = json::array();
  for (std::size_t i = 0; i < p.loads.size(); ++i)
    cases.push_back({{"name", p.run.load_cases[i].name},
                     {"file", p.run.load_cases[i].file},
                     {"checksum", bumpwave::file_checksum(p.run.load_cases[i].file)},
                     {"tyres", p.loads[i].tyres.size()},
                     {"samples", p.loads[i].times.size()},
                     {"from_s", p.loads[i].times.front()},
                     {"to_s", p.loads[i].times.back()}});
  return cases;
}

json damping(const PreparedRun& p, const ViscoelasticDamping& d) {
  if (!d.active()) return {{"model", "none"}};
  json ratios = json::array();
  for (double f : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
    if (f <= p.run.max_frequency + 1e-9)
      ratios.push_back({{"f_hz", f}, {"xi", d.ratio_at(f)}, {"speed_ratio", d.speed_ratio(f)}});
  if (d.model == DampingModel::hysteretic) {
    json relaxation = json::array();
    for (double w : d.relaxation_frequencies) relaxation.push_back(w / (2 * std::numbers::pi));
    return {{"model", "hysteretic fit"},
            {"mechanisms", d.weights.size()},
            {"band_hz", {d.band_low, d.band_high}},
            {"band_from", p.reference_frequency_source},
            {"relaxation_frequencies_hz", relaxation},
            {"unrelaxed_factor", d.unrelaxed_factor()},
            {"fitted_xi", d.damping_ratio},
            {"each_layer_scaled", !p.run.site.uniform_damping()},
            {"achieved", ratios}};
  }
  return {{"model", "constant Q"},
          {"mechanisms", d.weights.size()},
          {"band_hz", {1.0, std::max(p.run.max_frequency, 2.0)}},
          {"fitted_xi", d.damping_ratio},
          {"reference_frequency_hz", d.reference_frequency},
          {"reference_frequency_from", p.reference_frequency_source},
          {"each_layer_scaled", !p.run.site.uniform_damping()},
          {"achieved", ratios}};
}

json resolution(const PreparedRun& p) {
  const Resolution& r = p.resolution;
  json levels = json::array();
  for (std::size_t i = 0; i < p.mesh.coarsened_below.size(); ++i)
    levels.push_back({{"below_m", p.mesh.coarsened_below[i]},
                      {"cell_size_m", (2 << i) * r.element_size},
                      {"under_resolved", coarse_level_under_resolved(p.run, r, int(i) + 1,
                                                                     p.mesh.coarsened_below[i])}});
  return {{"fmax_hz", p.run.max_frequency},
          {"order", p.run.order},
          {"element_size_m", r.element_size},
          {"shortest_wavelength_m", r.shortest_wavelength},
          {"gll_intervals_per_wavelength", p.run.order * r.shortest_wavelength / r.element_size},
          {"under_resolved", r.under_resolved},
          {"coarser_levels", levels}};
}

// An embankment or cutting across the road (null: flat ground).
json topography(const SoilProfile& site) {
  const Topography& t = site.topography();
  if (t.flat()) return nullptr;
  const bool embankment = t.kind == Topography::Kind::embankment;
  json j = {{"kind", embankment ? "embankment" : "cutting"},
            {embankment ? "height_m" : "depth_m", t.height},
            {embankment ? "crest_width_m" : "bottom_width_m", t.top_width},
            {"slope", t.slope},
            {"centre_y_m", t.centre_y},
            {"foot_half_width_m", t.foot_half_width()}};
  if (embankment)
    j["material"] = {{"cs_m_s", site.fill().shear_wave_speed},
                     {"cp_m_s", site.fill().pressure_wave_speed},
                     {"rho_kg_m3", site.fill().density},
                     {"damping", site.fill().damping_ratio}};
  return j;
}

json mesh(const PreparedRun& p, const SimulationSummary& s) {
  const HexMesh& m = p.mesh;
  if (m.shape == DomainShape::box) {
    json refined = json::array();
    for (const RefinedRegion& r : p.layout.box.refined)
      refined.push_back(
          {{"x_m", {r.x_min, r.x_max}}, {"y_m", {r.y_min, r.y_max}}, {"depth_m", r.depth}});
    json features = json::array();
    for (const SiteFeature& f : p.run.site.features()) {
      json j = {{"name", f.name},
                {"kind", f.kind == SiteFeature::Kind::trench ? "trench"
                         : f.along_road                      ? "pavement"
                                                             : "block"},
                {"x_m", f.along_road ? json(nullptr) : json(f.x)},
                {"y_m", f.y},
                {"depth_m", f.depth}};
      if (f.kind == SiteFeature::Kind::block)
        j["material"] = {{"cs_m_s", f.material.shear_wave_speed},
                         {"cp_m_s", f.material.pressure_wave_speed},
                         {"rho_kg_m3", f.material.density},
                         {"damping", f.material.damping_ratio}};
      features.push_back(j);
    }
    return {{"kind", p.layout.mesh.half ? "half box" : "box"},
            {"features", features},
            {"topography", topography(p.run.site)},
            {"extent_m", {m.extent.x(), m.extent.y(), m.extent.z()}},
            {"centre_m", {m.centre.x(), m.centre.y()}},
            {"hexahedra", m.elements.size()},
            {"vertices", m.nodes.size()},
            {"gll_nodes", gll_node_count(m, p.run.order)},
            {"dofs", s.dofs},
            {"refined_near_loads", refined}};
  }
  return {{"kind", p.layout.mesh.half ? "half hemisphere" : "hemisphere"},
          {"radius_m", m.radius},
          {"centre_m", {m.centre.x(), m.centre.y()}},
          {"core_half_width_m", m.core_half_width},
          {"hexahedra", m.elements.size()},
          {"vertices", m.nodes.size()},
          {"gll_nodes", gll_node_count(m, p.run.order)},
          {"dofs", s.dofs},
          {"path_split", p.layout.mesh.path_split}};
}

json border(const PreparedRun& p, const SimulationSummary& s) {
  json b = {{"static", "infinite elements (1/r decay)"}, {"faces", p.mesh.border.size()}};
  if (s.absorbing_layer > 0) {
    b["stepping"] = "perfectly matched layer ending on dashpots";
    b["absorbing_layer_m"] = s.absorbing_layer;
  } else {
    b["stepping"] = "dashpots and springs, the infinite elements' reaction held";
  }
  return b;
}

}  // namespace

json run_record(const PreparedRun& p, const SimulationSummary& s) {
  json record = {{"program", "soilfe"},
                 {"version", BUMPWAVE_VERSION},
                 {"run_file", p.run.file},
                 {"load_cases", load_cases(p)},
                 {"site", site(p.run.site, p.run.pavement)},
                 {"damping", damping(p, s.damping)},
                 {"resolution", resolution(p)},
                 {"mesh", mesh(p, s)},
                 {"border", border(p, s)},
                 {"time",
                  {{"duration_s", p.run.duration},
                   {"time_step_s", s.time_step},
                   {"stable_time_step_s", s.stable_time_step},
                   {"steps", s.steps}}},
                 {"static_state", {{"cg_iterations", s.static_iterations}}},
                 {"processes", s.processes},
                 {"timings",
                  {{"setup_s", s.seconds_setup},
                   {"stepping_s", s.seconds_stepping},
                   {"peak_memory_mb", peak_memory_mb()}}}};
  if (p.run.pulse) record["pulse"] = {{"amplitude_n", p.run.pulse->amplitude}};
  if (s.substeps > 1)  // local time stepping: each level's step
    record["time"]["levels"] =
        json::array({{{"step_s", s.time_step}, {"elements", s.elements - s.fine_elements}},
                     {{"step_s", s.time_step / s.substeps},
                      {"elements", s.fine_elements},
                      {"substeps", s.substeps},
                      {"evaluated_each_substep", s.substepped_elements}}});
  if (s.implicit_elements > 0)  // the stiff elements by the trapezoidal rule
    record["time"]["implicit"] = {{"elements", s.implicit_elements},
                                  {"of_elements", s.elements},
                                  {"unknowns", s.implicit_unknowns}};
  return record;
}

}  // namespace soil
