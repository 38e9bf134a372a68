#include "simulation/simulation.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "parallel/parallel.h"
#include "setup/run_estimate.h"
#include "simulation/case_outputs.h"
#include "simulation/run_model.h"
#include "stepping/explicit_stepper.h"
#include "stepping/ground_model.h"
#include "stepping/local_time_stepper.h"
#include "stepping/stable_time_step.h"
#include "stepping/static_solve.h"
#include "stepping/time_levels.h"

namespace soil {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The damping as fitted: xi(f) and the phase speed c(f) over the given one, across the band
// (the viscoelastic ground is dispersive: constant Q holds the given speeds at the reference
// frequency, the hysteretic fit near them over its band).
void print_damping(const ViscoelasticDamping& d, double max_frequency) {
  std::vector<double> at = {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0};
  if (d.model == DampingModel::hysteretic)
    at = {d.band_low, std::sqrt(d.band_low * d.band_high), d.band_high};
  std::string ratios, speeds;
  for (double f : at)
    if (f <= max_frequency + 1e-9) {
      ratios += fmt::format(" {:.3g}% at {:.3g} Hz,", 100 * d.ratio_at(f), f);
      speeds += fmt::format(" {:.4f} at {:.3g} Hz,", d.speed_ratio(f), f);
    }
  const std::string model =
      d.model == DampingModel::hysteretic
          ? fmt::format("fitted to the hysteretic modulus over {:.3g}-{:.3g} Hz, M_U {:.4f} M",
                        d.band_low, d.band_high, d.unrelaxed_factor())
          : fmt::format("speeds as given at {:.3g} Hz", d.reference_frequency);
  fmt::print("viscoelastic damping ({} mechanisms, {}):{}\n  phase speed over the given one:{}\n",
             d.weights.size(), model, ratios.substr(0, ratios.size() - 1),
             speeds.substr(0, speeds.size() - 1));
}

// The initial loads' static state, when they are large enough to matter: a load of less than
// 1e-6 of the case's peak (a pulse's start) starts from rest.
CaseMatrix initial_state(const GroundModel& model, const CaseMatrix& f0,
                         const std::vector<double>& peaks, int* iterations) {
  CaseMatrix u0 = CaseMatrix::Zero(f0.rows(), f0.cols());
  std::vector<Eigen::Index> loaded;
  for (Eigen::Index j = 0; j < f0.cols(); ++j)
    if (f0.col(j).cwiseAbs().sum() > 1e-6 * peaks[j]) loaded.push_back(j);
  *iterations = 0;
  if (loaded.empty()) return u0;
  CaseMatrix f(f0.rows(), static_cast<Eigen::Index>(loaded.size()));
  for (std::size_t i = 0; i < loaded.size(); ++i) f.col(i) = f0.col(loaded[i]);
  // To 1e-6 of the load: the start then shakes with a millionth of the static response.
  const CaseMatrix u = solve_static(model, f, 1e-6, iterations);
  for (std::size_t i = 0; i < loaded.size(); ++i) u0.col(loaded[i]) = u.col(i);
  return u0;
}

// The largest total vertical load each case applies (for the static state's threshold).
std::vector<double> peak_loads(const PreparedRun& p) {
  std::vector<double> peaks;
  if (p.run.pulse) peaks.push_back(std::abs(p.run.pulse->amplitude));
  for (const LoadHistory& h : p.loads) {
    double peak = 0;
    for (std::size_t i = 0; i < h.times.size(); ++i) {
      double sum = 0;
      for (const TyreHistory& t : h.tyres) sum += std::abs(t.samples[i].fz);
      peak = std::max(peak, sum);
    }
    peaks.push_back(peak);
  }
  return peaks;
}

// Each receiver's history from the lowest process that holds every node it reads, on the
// root (the others' records of it are of nodes they do not step).
void gather_receivers(std::vector<Receivers>& receivers, const std::vector<int>& local_nodes,
                      std::size_t node_count) {
  if (world().size == 1) return;
  std::vector<char> local(node_count, 0);
  for (int node : local_nodes) local[node] = 1;
  for (Receivers& set : receivers)
    for (std::size_t r = 0; r < set.size(); ++r) {
      bool mine = true;
      for (int node : set.nodes(r)) mine = mine && local[node];
      const int owner = lowest_rank_where(mine);
      std::vector<double> values = set.history(r);
      send_to_root(values, owner);
      if (world().root()) set.set_history(r, values);
    }
}

std::vector<Receivers> simulate_cases(const PreparedRun& p, const SimulationOptions& options,
                                      SimulationSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  const RunDescription& run = p.run;
  const Processes processes = world();
  // The whole model on every process for the static state and the step (the same on all, so
  // they agree bit for bit); with several processes, each then steps its own part.
  PerfectlyMatchedLayer layer = absorbing_layer(p);
  std::unique_ptr<GroundModel> whole = whole_model(p, layer);
  SurfaceLoadIntegrator surface(p.mesh.surface, 8, symmetry_plane(p));
  surface.use_gll_faces(whole->mesh().surface_nodes, whole->mesh().basis);
  CaseOutputs outputs(p, surface, p.mesh, options);
  const double limit = stable_time_step(*whole);
  TimeLevels levels = time_levels(*whole, run, limit);
  const ImplicitChoice stiff = implicit_elements(*whole, run, limit);
  fit_layer_to_stretched_elements(p, stiff, levels, layer, whole);
  const double dt = bounded_by_layer(run_time_step(run, levels, stiff, limit), layer, levels);
  const long steps = std::lround(std::ceil(run.duration / dt));
  // The estimate's bound, on the step the mesh allows (a finer mesh than estimated, or a
  // smaller step given, must not step for days).
  if (steps > max_run_steps && !options.allow_large)
    throw std::invalid_argument(fmt::format(
        "{}: the run would take {} time steps of {:.3g} s (more than {:.0e}): lower "
        "resolution.fmax or time.duration, give a larger time.step, or run it all the same with "
        "--allow-large",
        run.file, steps, dt, max_run_steps));
  if (processes.root()) {
    fmt::print(
        "spectral elements of order {}: {} DOFs ({:.1f} s); time step {:.3g} s (stable limit "
        "{:.3g} s{}), {} steps{}\n",
        run.order, whole->dofs(), seconds_since(start), dt, limit,
        dt == layer.largest_step() ? ", the absorbing layer's" : "", steps,
        processes.size > 1 ? fmt::format(", on {} processes", processes.size) : "");
    if (levels.active())
      fmt::print(
          "local time stepping: {} of {} elements step {:.3g} s ({} substeps per step of {:.3g} "
          "s), {} evaluated at each substep; estimated {:.1f}x fewer element evaluations{}\n",
          levels.fine_elements, whole->mesh().elements(), dt / levels.ratio, levels.ratio, dt,
          levels.inner_elements, levels.estimated_speedup,
          whole->damping().active() ? "; the substepped elements elastic (their damping left out)"
                                    : "");
    else if (run.stiff_elements == RunDescription::StiffElements::substeps)
      fmt::print("local time stepping: nothing to gain, one step for all elements\n");
    if (layer.active() && layer.axis_aligned())
      fmt::print(
          "absorbing layer: {:.2f} m on the sides and bottom (from |x| {:.2f}, |y| {:.2f} m and "
          "depth {:.2f} m), d0 = {:.4g} 1/s; {} of {} element batches step its memory\n",
          layer.thickness, layer.inner_extent.x(), layer.inner_extent.y(), layer.inner_extent.z(),
          layer.peak_damping, whole->stiffness().layer_batches(), whole->stiffness().batches());
    else if (layer.active())
      fmt::print(
          "absorbing layer: {:.2f} m to the border ({:.2f} m to {:.2f} m), d0 = {:.4g} 1/s; {} of "
          "{} element batches step its memory\n",
          layer.thickness, layer.inner_radius, p.mesh.radius, layer.peak_damping,
          whole->stiffness().layer_batches(), whole->stiffness().batches());
    if (whole->damping().active()) print_damping(whole->damping(), run.max_frequency);
    std::fflush(stdout);
  }
  CaseMatrix f0 = CaseMatrix::Zero(whole->dofs(), outputs.cases());
  outputs.add_forces(0.0, f0);
  int iterations = 0;
  const CaseMatrix u0 = initial_state(*whole, f0, peak_loads(p), &iterations);
  // What stepping adds to the loads, row by row. With the layer it steps from rest on the
  // loads' change (stepping/ground_model.h): less the initial loads, on their few rows. Without,
  // from the static state: the border's held reaction, on the border's DOFs only.
  std::vector<long> offset_rows;
  CaseMatrix offset;
  if (layer.active()) {
    offset = -f0;
    for (long d = 0; d < f0.rows(); ++d)
      if (!f0.row(d).isZero()) offset_rows.push_back(d);
  } else {
    offset = held_border_forces(*whole, u0);
  }
  const std::optional<ImplicitSystem> implicit = implicit_system(*whole, stiff, dt, limit);
  const std::unique_ptr<GroundModel> part =
      process_part(p, layer, whole.get(), implicit ? &*implicit : nullptr);
  const GroundModel& model = part ? *part : *whole;
  if (part) whole.reset();
  outputs.use_processes(model.stiffness().nodes(), model.mesh().nodes.size());
  if (!layer.active())
    for (const BorderNode& b : model.border())
      for (int c = 0; c < 3; ++c) offset_rows.push_back(3L * b.node + c);
  const double setup = seconds_since(start);
  if (processes.root()) {
    fmt::print("static equilibrium under the initial loads: {} ({:.1f} s set-up)\n",
               iterations ? fmt::format("{} CG iterations", iterations)
                          : std::string("not needed (at rest)"),
               setup);
    std::fflush(stdout);
  }
  outputs.start_stepping(dt);
  if (layer.active()) outputs.add_static_state(u0);
  const CaseForces forces = [&](double t, CaseMatrix& f) {
    outputs.add_forces(t, f);
    for (long d : offset_rows) f.row(d) += offset.row(d);
  };
  const StateSampler sample = [&](const SteppingState& s) { outputs.sample(s); };
  const CaseMatrix initial = layer.active() ? CaseMatrix::Zero(model.dofs(), outputs.cases()) : u0;
  if (levels.active())
    step_local_time_steps(model, levels, run.duration, forces, sample, initial);
  else
    step_central_differences(model, dt, run.duration, forces, sample, initial, {},
                             implicit ? &*implicit : nullptr);
  if (summary) {
    summary->steps = steps, summary->time_step = dt, summary->dofs = model.dofs();
    summary->stable_time_step = limit, summary->static_iterations = iterations;
    summary->substeps = levels.ratio, summary->fine_elements = levels.fine_elements;
    summary->substepped_elements = levels.inner_elements;
    summary->implicit_elements = stiff.elements;
    summary->implicit_unknowns = implicit ? implicit->size() : 0;
    summary->elements = static_cast<int>(p.mesh.elements.size());
    summary->processes = processes.size, summary->damping = model.damping();
    summary->absorbing_layer = layer.active() ? layer.thickness : 0.0;
    summary->seconds_setup = setup, summary->seconds_stepping = outputs.seconds_stepping();
  }
  std::vector<Receivers> receivers = outputs.finish();
  gather_receivers(receivers, model.stiffness().nodes(), model.mesh().nodes.size());
  return receivers;
}

}  // namespace

std::vector<Receivers> simulate(const PreparedRun& p, const SimulationOptions& options,
                                SimulationSummary* summary) {
  SimulationSummary stepped;
  std::vector<Receivers> receivers = simulate_cases(p, options, &stepped);
  if (summary) *summary = stepped;
  // Each case's receivers to its own window, as a run of its own would have them; band-limited
  // at the rate they were recorded at (CaseOutputs::start_stepping), then thinned to the output's.
  const long dt_steps = std::max(1L, std::lround(options.output_interval / stepped.time_step));
  for (std::size_t j = 0; j < receivers.size(); ++j) {
    Receivers& r = receivers[j];
    const auto& t = r.times();
    const long recorded = t.size() > 1 ? std::lround((t[1] - t[0]) / stepped.time_step) : dt_steps;
    r.keep_first(static_cast<std::size_t>(
        window_samples(p.run.case_duration(j), stepped.time_step, static_cast<int>(recorded))));
    if (!options.limit_band) continue;
    r.limit_band(p.run.max_frequency);
    r.keep_every(static_cast<std::size_t>(std::max(1L, dt_steps / recorded)));
  }
  return receivers;
}

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace soil
