// soilfe: the soil step. Reads a run file (docs/soil-run-format.md) and the load file,
// reports the resolution the physics asks for, builds the hemisphere of finite elements and
// steps it in time (Newmark average acceleration with CHOLMOD, or explicit central
// differences), writing receivers.csv and ppv.csv.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>

#include "explicit_stepper.h"
#include "finite_element_model.h"
#include "load_history.h"
#include "moving_loads.h"
#include "newmark_stepper.h"
#include "rayleigh_damping.h"
#include "receivers.h"
#include "resolution.h"
#include "run_description.h"

namespace {

void report(const soil::RunDescription& run, const soil::Resolution& r) {
  fmt::print("site ({} layer{} over a half-space)\n", run.site.layers().size(),
             run.site.layers().size() == 1 ? "" : "s");
  fmt::print("  {:>10} {:>8} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "thickness", "c_s", "c_p", "c_R",
             "rho", "nu", "xi");
  auto row = [](const std::string& thickness, const soil::Material& m) {
    fmt::print("  {:>10} {:>8.1f} {:>8.1f} {:>8.1f} {:>8.0f} {:>6.3f} {:>6.3f}\n", thickness,
               m.shear_wave_speed, m.pressure_wave_speed, m.rayleigh_wave_speed(), m.density,
               m.poisson_ratio(), m.damping_ratio);
  };
  for (const auto& l : run.site.layers()) row(fmt::format("{:.2f} m", l.thickness), l.material);
  row("half-space", run.site.half_space());
  const auto rayleigh =
      soil::fit_rayleigh_damping(run.site.half_space().damping_ratio, 1.0, run.max_frequency);
  fmt::print("Rayleigh damping over 1-{:.0f} Hz: alpha = {:.4g} 1/s, beta = {:.4g} s\n",
             run.max_frequency, rayleigh.alpha, rayleigh.beta);
  fmt::print("element size {:.3f} m ({:.1f} per shortest wavelength {:.2f} m){}\n", r.element_size,
             r.shortest_wavelength / r.element_size, r.shortest_wavelength,
             r.under_resolved ? "  WARNING: under-resolved" : "");
  fmt::print("time step {:.3g} s ({} scheme; explicit stable step {:.3g} s), {} steps\n",
             r.time_step, run.scheme == soil::Scheme::newmark ? "Newmark" : "explicit",
             r.explicit_stable_step, static_cast<long>(std::ceil(run.duration / r.time_step)));
  fmt::print("hemisphere of radius {:.1f} m: {:.0f} elements, {:.0f} DOFs{}\n", run.domain_radius,
             r.estimated_elements, r.estimated_dofs,
             run.use_symmetry ? " (the symmetry plane is not used yet)" : "");
}

void simulate(const soil::RunDescription& run, const soil::Resolution& r,
              const std::string& out_dir) {
  const auto start = std::chrono::steady_clock::now();
  const int cells = soil::cells_for(run.domain_radius, r.element_size);
  const soil::FiniteElementModel model =
      soil::assemble(soil::make_hemisphere_mesh(run.domain_radius, cells), run.site);
  const soil::SurfaceLoadIntegrator surface(model.mesh.surface);
  const soil::MovingLoads loads(surface, run);
  soil::Receivers receivers(surface, model.mesh.surface, run.receivers);
  const auto damping =
      soil::fit_rayleigh_damping(run.site.half_space().damping_ratio, 1.0, run.max_frequency);
  const bool implicit = run.scheme == soil::Scheme::newmark;
  const double stable = implicit ? r.implicit_step : soil::stable_time_step(model, damping);
  const double dt = implicit ? run.time_step.value_or(r.implicit_step)
                             : std::min(run.time_step.value_or(stable), stable);
  fmt::print(
      "mesh: {} elements, {} nodes, {} DOFs, {} nonzeros in K; step limit {:.3g} s, using {:.3g} "
      "s\n",
      model.mesh.elements.size(), model.mesh.nodes.size(), model.dofs(), model.stiffness.nonZeros(),
      stable, dt);
  // Start from the static equilibrium under the initial loads: no start-up shock.
  Eigen::VectorXd f0(model.dofs());
  loads.at(0.0, f0);
  const Eigen::VectorXd u0 = soil::solve_static(model, f0);
  const double output_interval = std::max(dt, 1e-3);
  double next_output = 0, last_progress = 0;
  (implicit ? soil::run_newmark : soil::run_explicit)(
      model, damping, dt, run.duration, [&](double t, Eigen::VectorXd& f) { loads.at(t, f); },
      [&](const soil::ExplicitState& s) {
        if (s.t + 1e-12 >= next_output)
          receivers.record(s.t, s.u, s.v), next_output += output_interval;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (wall > last_progress + 1.0) {
          last_progress = wall;
          std::fprintf(stderr, "\r  stepping: t = %.3f s of %.3f s (%3.0f%%)", s.t, run.duration,
                       100 * s.t / run.duration);
        }
      },
      u0);
  if (last_progress > 0) std::fprintf(stderr, "\n");
  receivers.write(out_dir, run.max_frequency);
  fmt::print("wrote receivers.csv, ppv.csv, spectra.csv, third_octaves.csv to {} in {:.1f} s\n",
             out_dir,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

int main(int argc, char** argv) {
  std::string run_file, out_dir;
  bool check = false;
  CLI::App app{"soilfe: time-domain finite element model of the ground under moving tyre loads"};
  app.add_option("run", run_file, "run file (JSON, docs/soil-run-format.md)")->required();
  app.add_option("--out", out_dir, "output directory");
  app.add_flag("--check", check,
               "check the run and load files and report the resolution; compute nothing");
  CLI11_PARSE(app, argc, argv);
  try {
    const soil::RunDescription run = soil::read_run_description(run_file);
    if (!run.load_file.empty()) {
      const soil::LoadHistory loads = soil::read_load_history(run.load_file);
      if (loads.reach() >= run.domain_radius)
        throw std::invalid_argument(fmt::format(
            "{}: the loads reach {:.2f} m from the origin, outside the domain of radius {:.2f} m",
            run.load_file, loads.reach(), run.domain_radius));
      fmt::print("loads: {} tyres, {} samples from {:.3f} s to {:.3f} s\n", loads.tyres.size(),
                 loads.times.size(), loads.times.front(), loads.times.back());
    }
    const soil::Resolution r = soil::resolve(run);
    report(run, r);
    if (r.under_resolved)
      std::cerr
          << "soilfe: warning: the element size resolves the shortest wavelength with fewer than "
          << run.elements_per_wavelength << " elements\n";
    if (check) return 0;
    if (out_dir.empty()) throw std::invalid_argument("--out DIR is required for a run");
    simulate(run, r, out_dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "soilfe: error: " << e.what() << "\n";
    return 1;
  }
}
