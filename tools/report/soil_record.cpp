#include "soil_record.h"

#include <fmt/format.h>

#include <fstream>
#include <ostream>
#include <stdexcept>

#include "io/file_checksum.h"

namespace report {
namespace {

std::string damping_text(const nlohmann::json& d, double fmax) {
  if (d.at("model") == "none") return "none (an undamped ground)";
  if (d.at("model") == "hysteretic fit")
    return fmt::format(
        "the hysteretic modulus fitted over {:.3g}-{:.3g} Hz ({} viscoelastic mechanisms){}",
        d.at("band_hz")[0].get<double>(), d.at("band_hz")[1].get<double>(),
        d.at("mechanisms").get<int>(),
        d.at("each_layer_scaled").get<bool>() ? ", each layer's weights scaled by its xi" : "");
  return fmt::format(
      "constant Q over {:g}-{:.0f} Hz ({} viscoelastic mechanisms), the speeds as "
      "given at {:.3g} Hz{}",
      d.at("band_hz")[0].get<double>(), fmax, d.at("mechanisms").get<int>(),
      d.at("reference_frequency_hz").get<double>(),
      d.at("each_layer_scaled").get<bool>() ? ", each layer's weights scaled by its xi" : "");
}

std::string border_text(const nlohmann::json& b) {
  if (b.contains("absorbing_layer_m"))
    return fmt::format(
        "{} for the static state; while stepping, a perfectly matched layer of "
        "{:.2f} m ending on dashpots",
        b.at("static").get<std::string>(), b.at("absorbing_layer_m").get<double>());
  return b.at("static").get<std::string>() + " for the static state; while stepping, " +
         b.at("stepping").get<std::string>();
}

}  // namespace

// soilfe's record of the soil run (run_record.json beside its results): every statement the
// report makes of the soil model comes from it.
nlohmann::json read_soil_record(const std::string& soil) {
  const std::string path = soil + "/run_record.json";
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": missing (the soil run's record)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not a soil run record: " + e.what());
  }
}

// The soil model in a few lines, from the run's record.
namespace {

// A hemisphere's record names its core and radius, a box's its extents and features.
bool is_box(const nlohmann::json& mesh) {
  return mesh.contains("extent_m");
}

std::string mesh_text(const nlohmann::json& r, const nlohmann::json& m) {
  const std::string shape =
      is_box(m) ? (m.at("refined_near_loads").empty() ? "interfaces on node planes"
                                                      : "interfaces on node planes, cells "
                                                        "halved near the loads")
                : fmt::format("{:.2f} m core half-width", m.at("core_half_width_m").get<double>());
  return fmt::format("| mesh | {:.3f} m cells, {}; {}th-order spectral elements, {} DOFs |\n",
                     r.at("element_size_m").get<double>(), shape, r.at("order").get<int>(),
                     3 * m.at("gll_nodes").get<long>());
}

std::string domain_text(const nlohmann::json& m, const nlohmann::json& site,
                        const nlohmann::json& border) {
  if (!is_box(m))
    return fmt::format("| domain | {} of radius {:.1f} m around the bump; {} |\n",
                       m.at("kind").get<std::string>(), m.at("radius_m").get<double>(),
                       border_text(border));
  const auto& e = m.at("extent_m");
  std::string features;
  for (const auto& f : m.value("features", nlohmann::json::array())) {
    const auto& x = f.at("x_m");  // null: along the whole road (a pavement strip)
    features += fmt::format(
        "; {} {} ({}y {} to {} m, depth {} to {} m)", f.at("kind").get<std::string>(),
        f.at("name").get<std::string>(),
        x.is_null() ? "" : fmt::format("x {} to {} m, ", x[0].get<double>(), x[1].get<double>()),
        f.at("y_m")[0].get<double>(), f.at("y_m")[1].get<double>(),
        f.at("depth_m")[0].get<double>(), f.at("depth_m")[1].get<double>());
  }
  const auto& layers = site.at("layers");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (!layers[i].contains("dip_deg")) continue;
    features += fmt::format(
        "; layer {}'s bottom dipping {:.1f} degrees towards {:.0f} degrees "
        "(0: along the road, 90: across it)",
        i + 1, layers[i].at("dip_deg").get<double>(),
        layers[i].at("dip_direction_deg").get<double>());
  }
  const auto t = m.value("topography", nlohmann::json());
  if (t.is_object())
    features += t.at("kind") == "embankment"
                    ? fmt::format(
                          "; the road on an embankment {} m high, its crest {} m wide, "
                          "slopes 1 : {}",
                          t.at("height_m").get<double>(), t.at("crest_width_m").get<double>(),
                          t.at("slope").get<double>())
                    : fmt::format(
                          "; the road in a cutting {} m deep, its floor {} m wide, "
                          "slopes 1 : {}",
                          t.at("depth_m").get<double>(), t.at("bottom_width_m").get<double>(),
                          t.at("slope").get<double>());
  return fmt::format(
      "| domain | {} of half-length {:.1f} m, half-width {:.1f} m, depth {:.1f} m around the "
      "bump{}; {} |\n",
      m.at("kind").get<std::string>(), e[0].get<double>(), e[1].get<double>(), e[2].get<double>(),
      features, border_text(border));
}

}  // namespace

namespace {

// Stiff elements implicit, or local time stepping's levels: their steps and elements (none:
// one step for all).
std::string levels_text(const nlohmann::json& time) {
  if (time.contains("implicit")) {
    const auto& i = time.at("implicit");
    return fmt::format(
        "Stiff elements stepped implicitly: {} of {} (the trapezoidal rule, at the step of the "
        "others, {:.3g} s; their own explicit limit {:.3g} s).\n\n",
        i.at("elements").get<int>(), i.at("of_elements").get<int>(),
        time.at("time_step_s").get<double>(), time.at("stable_time_step_s").get<double>());
  }
  if (!time.contains("levels")) return "";
  const auto& coarse = time.at("levels").at(0);
  const auto& fine = time.at("levels").at(1);
  return fmt::format(
      "Local time stepping: {} elements step {:.3g} s, {} stiff ones {:.3g} s ({} substeps; {} "
      "evaluated at each).\n\n",
      coarse.at("elements").get<int>(), coarse.at("step_s").get<double>(),
      fine.at("elements").get<int>(), fine.at("step_s").get<double>(),
      fine.at("substeps").get<int>(), fine.at("evaluated_each_substep").get<int>());
}

// The receivers by reciprocity (soilfe --transfer): from which file, made or reused.
std::string transfer_text(const nlohmann::json& record) {
  if (!record.contains("transfer")) return "";
  const auto& t = record.at("transfer");
  return fmt::format(
      "Receivers by reciprocity: the ground's transfer functions ({} receiver impulses, {:.3g} "
      "s at most, on {} surface nodes of the road; {}) summed against the loads, within "
      "0.02 % of stepping them on the reference site (docs/validation.md).\n\n",
      t.at("impulses").get<int>(), t.at("recorded_s").get<double>(), t.at("strip_nodes").get<int>(),
      t.at("reused").get<bool>() ? "read from an earlier run's file" : "computed by this run");
}

}  // namespace

void write_soil_model(std::ostream& out, const nlohmann::json& record, const std::string& site) {
  const auto& r = record.at("resolution");
  const auto& m = record.at("mesh");
  const auto& t = record.at("time");
  const auto& timing = record.at("timings");
  const double steps = t.at("steps").get<double>();
  out << "## Soil model\n\n| | |\n|---|---|\n"
      << "| site | " << site << " |\n"
      << "| damping | " << damping_text(record.at("damping"), r.at("fmax_hz").get<double>())
      << " |\n"
      << mesh_text(r, m) << domain_text(m, record.at("site"), record.at("border"))
      << fmt::format(
             "| time | {:.0f} steps of {:.3g} s: setup {:.1f} s, stepping {:.1f} s "
             "({:.3g} s per step), peak memory {:.0f} MB |\n\n",
             steps, t.at("time_step_s").get<double>(), timing.at("setup_s").get<double>(),
             timing.at("stepping_s").get<double>(), timing.at("stepping_s").get<double>() / steps,
             timing.at("peak_memory_mb").get<double>())
      << levels_text(t) << transfer_text(record)
      << "soilfe's record: `soil/run_record.json`; its full report: `soil/soilfe.log`.\n\n";
}

// The soil results must come from these loads: soilfe's record names each load file's checksum
// (a study's soil run holds several load cases: one of them must be this file).
void check_same_run(const std::string& loads, const std::string& soil,
                    const nlohmann::json& record) {
  const std::string actual = bumpwave::file_checksum(loads);
  std::string recorded;
  for (const auto& c : record.at("load_cases")) {
    const std::string sum = c.at("checksum").get<std::string>();
    if (sum == actual) return;
    recorded += (recorded.empty() ? "" : ", ") + sum;
  }
  throw std::invalid_argument(
      fmt::format("{}: the soil results were computed from another load file (checksum {}; {} "
                  "has {}): run the soil stage again before the report",
                  soil, recorded.empty() ? "none recorded" : recorded, loads, actual));
}

// The border's echo, as measured for the border the run used (docs/validation.md).
std::string border_assumption(const nlohmann::json& border) {
  if (border.contains("absorbing_layer_m"))
    return "- **The border**: a perfectly matched layer ending on dashpots; its echo was measured "
           "at 0.3 % of the direct peak at receivers within half the radius (docs/validation.md), "
           "not beyond; the farthest receiver should stay within R/2.\n";
  return "- **The border**: dashpots and springs alone; their echo can reach about 6 % of the "
         "direct peak at receivers within half the radius (docs/validation.md), more beyond; the "
         "farthest receiver should stay within R/2.\n";
}

// What the convergence checks showed, for the kind of site the run is on: a layered or shaped
// site's own convergence is not known from the shipped ones', only how to check it.
std::string resolution_assumption(const nlohmann::json& record) {
  const nlohmann::json& mesh = record.at("mesh");
  const bool shaped = !record.at("site").at("layers").empty() ||
                      !mesh.value("features", nlohmann::json::array()).empty() ||
                      mesh.value("topography", nlohmann::json()).is_object();
  if (!shaped)
    return "- **Resolution**: ground motion up to the run's f_max; on the homogeneous reference "
           "site the PPV at 2-16 m across the bump's middle is within 2 % of one order higher on "
           "the same cells (2.4 % at 2 m across its first ramp, 1 m from a wheel track: "
           "docs/validation.md).\n\n";
  return "- **Resolution**: ground motion up to the run's f_max; for this layered or shaped site "
         "the convergence of the PPV with the order has not been shown (at the homogeneous "
         "reference site's receivers and at every receiver of the six shipped geometric "
         "scenarios, a dipping layer among them, it is within 2 % of one order higher on the "
         "same cells, docs/benchmarks.md; to check this one, run its soil "
         "run again with `resolution.order` 5 and 5/4 of its GLL intervals per wavelength, "
         "`resolution.points_per_wavelength` 6.25 at the default 5: the same cells).\n\n";
}

std::string damping_assumption(const nlohmann::json& damping) {
  if (damping.at("model") == "none") return "- **Linear, undamped ground**, layered as given; ";
  if (damping.at("model") == "hysteretic fit") {
    const auto& band = damping.at("band_hz");
    return fmt::format(
        "- **Linear, damped ground** (the hysteretic damping ratio fitted over {:.1f}-{:.1f} "
        "Hz), layered as given; ",
        band[0].get<double>(), band[1].get<double>());
  }
  return "- **Linear, damped ground** (constant Q over 1 Hz-f_max), layered as given; ";
}

// The block at the surface (a foundation slab or footing, site.features) under (x, y), by its
// name in the run file; empty where there is none.
std::string foundation_under(const nlohmann::json& record, double x, double y) {
  for (const auto& f : record.at("mesh").value("features", nlohmann::json::array())) {
    if (f.at("kind") != "block" || f.at("x_m").is_null()) continue;
    const auto& fx = f.at("x_m");
    const auto& fy = f.at("y_m");
    if (f.at("depth_m")[0].get<double>() <= 1e-9 && x >= fx[0].get<double>() &&
        x <= fx[1].get<double>() && y >= fy[0].get<double>() && y <= fy[1].get<double>())
      return f.at("name").get<std::string>();
  }
  return "";
}

// The road: its pavement's layers where the run gave them, else the loads on the soil.
std::string pavement_assumption(const nlohmann::json& site) {
  if (!site.contains("pavement"))
    return "- **Loads straight on the soil**: the tyre pressures act on the ground's surface; "
           "the pavement's layers and stiffness are not modelled.\n";
  const auto& p = site.at("pavement");
  return fmt::format(
      "- **Pavement**: its {} layer{} modelled as ground of their own materials, {}; the tyre "
      "pressures act on its surface.\n",
      p.at("layers").get<int>(), p.at("layers").get<int>() > 1 ? "s" : "",
      p.at("width_m").is_null()
          ? "over the whole width"
          : fmt::format("a strip {:.1f} m wide along the road", p.at("width_m").get<double>()));
}

// The ground's geometry: free field, or the foundations (surface blocks) in it.
std::string buildings_assumption(const nlohmann::json& record) {
  int foundations = 0;
  for (const auto& f : record.at("mesh").value("features", nlohmann::json::array()))
    foundations += f.at("kind") == "block" && !f.at("x_m").is_null() &&
                   f.at("depth_m")[0].get<double>() <= 1e-9;
  if (foundations == 0) return "free field, no buildings.\n";
  return fmt::format(
      "{} block{} at the surface (foundations, site.features) in the ground, their own "
      "material; the buildings above them not modelled.\n",
      foundations, foundations > 1 ? "s" : "");
}

}  // namespace report
