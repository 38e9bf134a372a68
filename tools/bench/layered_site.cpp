// soilfe on a layered site against the layered half-space reference (tests/soil/
// layered_halfspace.h: the direct stiffness method in the frequency-wavenumber domain), as a
// measurement: 3 m of c_s 150 m/s, nu 1/3, rho 1800 over a half-space of c_s 250, nu 1/3, rho
// 1900; a vertical Ricker pulse of 20 Hz (1 kN, soilfe's square patch of half-size 0.1 m) at the
// surface; vertical surface velocity at 2, 4, 8, 16 m; undamped, and damped (xi 0.03 over 0.02)
// with each of soilfe's damping models (site.damping_model: constant Q, the speeds at 7.07 Hz;
// the hysteretic fit over the loads' band) against the reference's hysteretic moduli, against
// a causal constant-Q reference, and the model alone (the reference with soilfe's fitted
// moduli). soilfe's default resolution at f_max 50 Hz on the box domain (order 4, R 24 m, which
// honours the interface and is refined near the load), 0.25 s, is stepped in this process by
// the library soilfe runs (or read from soilfe's own receivers.csv with --from); both traces
// low-passed at 50 Hz alike. Prints Markdown tables: RMS error over the window, peak error, and
// the arrival shift (the lag of the largest cross-correlation, soilfe later positive).
//
//   bench_layered_site [--write-runs DIR] [--from UNDAMPED DAMPED DAMPED_HYSTERETIC]
//   bench_layered_site --paved DIR     (soilfe's receivers of the paved site of issue 23)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/spectra.h"
#include "layered_halfspace.h"
#include "setup/response_frequency.h"
#include "simulation/simulation.h"
#include "stepping/ground_model.h"

namespace {

using soil::testing::LayeredSite;

constexpr double cutoff = 50, duration = 0.25, f0 = 20, P = 1000, half_size = 0.1;
const std::vector<double> distances = {2, 4, 8, 16};

struct Case {
  const char* name;
  double xi_layer, xi_halfspace;
  const char* damping_model = "constant_q";
};

std::string run_file(const Case& c) {
  return fmt::format(
      R"({{"site": {{"layers": [{{"thickness": 3, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": {}}}],
          "halfspace": {{"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": {}}}, "damping_model": "{}"}},
 "domain": {{"shape": "box", "radius": 24}},
 "resolution": {{"fmax": {}}},
 "time": {{"duration": {}}},
 "load": {{"pulse": {{"kind": "ricker", "frequency": {}, "amplitude": {}, "half_size": {}}}}},
 "receivers": {{"line": {{"x": 0, "distances": [2, 4, 8, 16]}}}}}}
)",
      c.xi_layer, c.xi_halfspace, c.damping_model, cutoff, duration, f0, P, half_size);
}

struct Traces {
  std::vector<double> t;
  std::vector<std::vector<double>> vz;  // per receiver, low-passed at f_max
  std::string model;
};

Traces simulated(const Case& c) {
  const soil::PreparedRun prepared =
      soil::prepare(soil::parse_run_description(run_file(c), std::string(c.name) + ".json"));
  soil::SimulationSummary summary;
  const soil::Receivers rec =
      soil::simulate(
          prepared,
          {.progress = false, .output_interval = 0, .output_directory = "", .limit_band = false},
          &summary)
          .at(0);
  Traces out{rec.times(),
             {},
             fmt::format("{} DOFs, step {:.3g} ms", summary.dofs, 1e3 * summary.time_step)};
  const double dt = out.t[1] - out.t[0];
  for (std::size_t k = 0; k < rec.size(); ++k) {
    std::vector<double> v;
    for (const auto& m : rec.motion(k)) v.push_back(m[5]);
    out.vz.push_back(bumpwave::low_pass(v, dt, cutoff));
  }
  return out;
}

// soilfe's receivers.csv (already low-passed at f_max by soilfe).
Traces read_receivers(const std::string& dir) {
  std::ifstream in(dir + "/receivers.csv");
  if (!in) throw std::runtime_error("cannot read " + dir + "/receivers.csv");
  std::string line;
  std::getline(in, line);
  std::map<int, std::vector<double>> vz;
  Traces out;
  out.model = "soilfe's receivers.csv in " + dir;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() < 10) continue;
    if (static_cast<int>(v[1]) == 0) out.t.push_back(v[0]);
    vz[static_cast<int>(v[1])].push_back(v[9]);
  }
  for (auto& [k, v] : vz) out.vz.push_back(std::move(v));
  return out;
}

struct Comparison {
  double rms, peak_fe, peak_ref, shift;
};

Comparison compare(const std::vector<double>& fe, const std::vector<double>& ref, double dt) {
  double misfit = 0, norm = 0, peak_fe = 0, peak_ref = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    misfit += std::pow(fe[i] - ref[i], 2), norm += ref[i] * ref[i];
    peak_fe = std::max(peak_fe, std::abs(fe[i])), peak_ref = std::max(peak_ref, std::abs(ref[i]));
  }
  // The lag of the largest cross-correlation, refined by a parabola through its neighbours.
  const int n = static_cast<int>(ref.size()), max_lag = static_cast<int>(0.01 / dt) + 1;
  auto correlation = [&](int lag) {
    double sum = 0;
    for (int i = 0; i < n; ++i)
      if (i - lag >= 0 && i - lag < n) sum += fe[i] * ref[i - lag];
    return sum;
  };
  int best = 0;
  for (int lag = -max_lag; lag <= max_lag; ++lag)
    if (correlation(lag) > correlation(best)) best = lag;
  const double cm = correlation(best - 1), c0 = correlation(best), cp = correlation(best + 1);
  const double offset = (cm - cp) / (2 * (cm - 2 * c0 + cp));
  return {std::sqrt(misfit / norm), peak_fe, peak_ref, (best + offset) * dt};
}

// The reference with a causal model's own moduli (as soilfe fits them to the run): the
// model's error alone, without the mesh's.
std::function<std::complex<double>(double, std::complex<double>)> moduli_of(
    const soil::ViscoelasticDamping& d) {
  return [d](double xi, std::complex<double> omega) -> std::complex<double> {
    if (xi == 0) return 1.0;
    const double s = d.layer_scale(xi / d.damping_ratio);
    return d.unrelaxed_factor(s) * d.ratio_at_angular(omega, s);
  };
}

soil::ViscoelasticDamping fitted(const Case& c) {
  soil::RunDescription run = soil::parse_run_description(run_file(c), "fit.json");
  if (run.site.damping_model() == soil::DampingModel::hysteretic)
    run.site.set_damping_band(soil::loads_band(run, {}));
  else
    run.site.set_reference_frequency(std::sqrt(cutoff));  // the band's centre, soilfe's default
  return soil::site_damping(run.site, cutoff);
}

}  // namespace

// The paved site of issue 23 (0.2 m of asphalt c_s 1000, nu 0.35, rho 2300 and 0.3 m of base
// c_s 300, nu 0.3, rho 2000 over c_s 200, nu 1/3, rho 1800; undamped; the same pulse and
// receivers) from soilfe's receivers.csv in `dir`, against the layered reference.
int paved(const std::string& dir) {
  const Traces fe = read_receivers(dir);
  const LayeredSite site{{{0.2, 1000, 0, 0.35, 2300, 0}, {0.3, 300, 0, 0.3, 2000, 0}},
                         {0, 200, 0, 1.0 / 3.0, 1800, 0}};
  const soil::testing::PulseSpec load{soil::testing::PulseShape::ricker, P, 0, f0, half_size, 0};
  const auto ref =
      soil::testing::layered_surface_motion_z(site, load, distances, fe.t, {.f_max = 80}).velocity;
  const double dt = fe.t[1] - fe.t[0];
  std::printf("### paved site (0.2 m asphalt, 0.3 m base over c_s 200), undamped; soilfe: %s\n\n",
              fe.model.c_str());
  std::printf(
      "| r [m] | peak soilfe [mm/s] | peak reference [mm/s] | peak error | RMS error | "
      "arrival shift [ms] |\n|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const auto r = compare(fe.vz.at(i), bumpwave::low_pass(ref[i], dt, cutoff), dt);
    std::printf("| %.0f | %.4f | %.4f | %+.2f %% | %.2f %% | %+.2f |\n", distances[i],
                1e3 * r.peak_fe, 1e3 * r.peak_ref, 100 * (r.peak_fe / r.peak_ref - 1), 100 * r.rms,
                1e3 * r.shift);
  }
  return 0;
}

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--paved") return paved(args[1]);
  std::vector<std::string> from;
  const Case cases[] = {
      {"undamped", 0, 0}, {"damped", 0.03, 0.02}, {"damped_hysteretic", 0.03, 0.02, "hysteretic"}};
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--write-runs" && i + 1 < args.size()) {
      for (const Case& c : cases)
        std::ofstream(args[i + 1] + "/" + c.name + ".json") << run_file(c);
      return 0;
    }
    if (args[i] == "--from" && i + 3 < args.size()) {
      from = {args[i + 1], args[i + 2], args[i + 3]};
      i += 3;
      continue;
    }
    std::fprintf(stderr,
                 "usage: bench_layered_site [--write-runs DIR] [--from UNDAMPED DAMPED "
                 "DAMPED_HYSTERETIC]\n");
    return 2;
  }
  std::printf(
      "## soilfe against the layered half-space reference (direct stiffness method)\n\n"
      "3 m of c_s 150 m/s (nu 1/3, rho 1800) over c_s 250 m/s (nu 1/3, rho 1900); Ricker "
      "%.0f Hz, %.0f N on a %.1f m square; v_z low-passed at %.0f Hz, over 0-%.2f s. RMS error "
      "relative to the reference's RMS; peak error (soilfe - reference) / reference; arrival "
      "shift: lag of the largest cross-correlation (soilfe later > 0).\n\n",
      f0, P, 2 * half_size, cutoff, duration);
  const soil::testing::PulseSpec load{soil::testing::PulseShape::ricker, P, 0, f0, half_size, 0};
  auto site_of = [](const Case& k) {
    return LayeredSite{{{3, 150, 0, 1.0 / 3.0, 1800, k.xi_layer}},
                       {0, 250, 0, 1.0 / 3.0, 1900, k.xi_halfspace}};
  };
  auto table = [&](const std::vector<std::vector<double>>& fe, const std::vector<double>& t,
                   const std::vector<std::vector<double>>& ref, bool low_pass_fe) {
    const double dt = t[1] - t[0];
    std::printf(
        "| r [m] | peak soilfe [mm/s] | peak reference [mm/s] | peak error | RMS error | "
        "arrival shift [ms] |\n|---|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < distances.size(); ++i) {
      const auto r = compare(low_pass_fe ? bumpwave::low_pass(fe.at(i), dt, cutoff) : fe.at(i),
                             bumpwave::low_pass(ref[i], dt, cutoff), dt);
      std::printf("| %.0f | %.4f | %.4f | %+.2f %% | %.2f %% | %+.2f |\n", distances[i],
                  1e3 * r.peak_fe, 1e3 * r.peak_ref, 100 * (r.peak_fe / r.peak_ref - 1),
                  100 * r.rms, 1e3 * r.shift);
    }
    std::printf("\n");
  };
  for (int c = 0; c < 3; ++c) {
    const Case& k = cases[c];
    const Traces fe = from.empty() ? simulated(k) : read_receivers(from[c]);
    const LayeredSite site = site_of(k);
    const auto hysteretic =
        soil::testing::layered_surface_motion_z(site, load, distances, fe.t, {.f_max = 80})
            .velocity;
    const char* model = c == 2 ? "hysteretic fit over the loads' band" : "constant Q";
    std::printf(
        "### %s (xi %.2f over %.2f%s%s); soilfe: %s\n\n", k.name, k.xi_layer, k.xi_halfspace,
        c ? ": soilfe's " : "",
        c ? (std::string(model) + " against the reference's hysteretic moduli").c_str() : "",
        fe.model.c_str());
    table(fe.vz, fe.t, hysteretic, false);
    if (c == 0) continue;
    // The engine alone: against the causal constant-Q reference with soilfe's constant-Q
    // convention (speeds at 7.07 Hz), or against the reference with the hysteretic fit's own
    // moduli.
    const soil::ViscoelasticDamping d = fitted(k);
    std::printf("### %s against %s\n\n", k.name,
                c == 1 ? "Kjartansson's causal constant Q, the speeds at 7.07 Hz (soilfe's "
                         "constant-Q convention)"
                       : "the reference with the fit's own moduli");
    soil::testing::ReferenceOptions causal{.f_max = 80, .causal_reference_hz = std::sqrt(50.0)};
    if (c == 2) causal = {.f_max = 80, .modulus_factor = moduli_of(d)};
    table(fe.vz, fe.t,
          soil::testing::layered_surface_motion_z(site, load, distances, fe.t, causal).velocity,
          false);
    std::printf(
        "### %s: the model alone (the reference with soilfe's fitted moduli, %zu mechanisms, "
        "M_U %.4f M, against the hysteretic reference)\n\n",
        k.name, d.weights.size(), d.unrelaxed_factor());
    table(soil::testing::layered_surface_motion_z(site, load, distances, fe.t,
                                                  {.f_max = 80, .modulus_factor = moduli_of(d)})
              .velocity,
          fe.t, hysteretic, true);
  }
}
