#include "soil_simulation.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "element_partition.h"
#include "file_checksum.h"
#include "moving_loads.h"
#include "output_staging.h"
#include "parallel.h"
#include "spectral_model.h"
#include "surface_snapshots.h"

namespace soil {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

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
}

}  // namespace

std::string case_directory(const RunDescription& run, const std::string& out, std::size_t i) {
  const std::string name = i < run.load_cases.size() ? run.load_cases[i].name : "";
  return name.empty() ? out : out + "/" + name;
}

PreparedRun prepare(const RunDescription& run, const PrepareOptions& options) {
  PreparedRun p{run, {}, resolve(run), {}, {}, {}};
  for (const LoadCase& c : run.load_cases) {
    p.loads.push_back(read_load_history(c.file));
    p.loads.back().check_covers(run.duration, c.file);
  }
  p.layout = plan_domain(run, p.resolution, p.loads);
  p.estimate = estimate_run(run, p.resolution, p.layout);
  if (!p.estimate.excess.empty() && !options.allow_large) {
    if (options.check_only) return p;
    throw std::invalid_argument(fmt::format(
        "{}: the run would need {} ({} hexahedra, {} DOFs, {:.3g} steps, about {:.0f} s of "
        "stepping): lower resolution.fmax, domain.radius or time.duration, or run it all the same "
        "with --allow-large",
        run.file, p.estimate.excess, p.estimate.hexahedra, p.estimate.dofs, p.estimate.steps,
        p.estimate.stepping_seconds));
  }
  p.mesh = make_hemisphere_mesh(p.layout.mesh);
  if (p.layout.absorbing_layer > 0)
    move_outer_cells_last(p.mesh, p.mesh.radius - p.layout.absorbing_layer);
  return p;
}

namespace {

// Size (counted on the mesh), memory and time (estimated: run_estimate.h) of a spectral run.
void print_spectral_estimate(const PreparedRun& p) {
  const long nodes = spectral_node_count(p.mesh, p.run.order);
  const RunEstimate& e = p.estimate;
  fmt::print(
      "  spectral elements of order {}: {} GLL nodes, {} DOFs; estimated: {:.0f} steps, memory "
      "{:.0f} MB, stepping {:.0f} s on two cores\n",
      p.run.order, nodes, 3 * nodes, e.steps, e.memory_mb, e.stepping_seconds);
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
               p.loads[i].times.back(), file_checksum(run.load_cases[i].file));
  print_site(run);
  fmt::print("damping: constant Q over 1-{:.0f} Hz (3 viscoelastic mechanisms){}\n",
             run.max_frequency,
             run.site.uniform_damping() ? "" : ", each layer's weights scaled by its xi");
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
  const HemisphereMesh& m = p.mesh;
  fmt::print(
      "{} of radius {:.1f} m around ({:.2f}, {:.2f}), core half-width {:.2f} m: {} hexahedra, "
      "{} vertices\n",
      p.layout.mesh.half ? "half hemisphere (symmetry plane y = centre)" : "hemisphere", m.radius,
      m.centre.x(), m.centre.y(), m.core_half_width, m.elements.size(), m.nodes.size());
  if (run.use_symmetry && !p.layout.mesh.half)
    fmt::print("  symmetry not used: {}\n", p.layout.symmetry_note);
  if (p.layout.mesh.path_split > 1 && !p.layout.mesh.path_bands.empty())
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

namespace {

// What stepping needs besides the model: the loads of every case, the receivers, the
// snapshots and the progress line.
class CaseOutputs {
 public:
  CaseOutputs(const PreparedRun& p, const SurfaceLoadIntegrator& surface,
              const HemisphereMesh& mesh, const SimulationOptions& options)
      : run_(p.run), options_(options) {
    if (run_.pulse) loads_.emplace_back(surface, run_.pulse, LoadHistory{});
    for (const LoadHistory& h : p.loads) loads_.emplace_back(surface, std::nullopt, h);
    receivers_.assign(loads_.size(), Receivers(surface, run_.receivers));
    if (run_.snapshot_interval && !options.output_directory.empty())
      for (std::size_t j = 0; j < loads_.size(); ++j)
        snapshots_.emplace_back(mesh,
                                case_directory(run_, options.output_directory, j) + "/snapshots",
                                *run_.snapshot_interval);
  }
  long cases() const { return static_cast<long>(loads_.size()); }
  // Every case's nodal forces at t, one column each, added to f.
  void add_forces(double t, CaseMatrix& f) const {
    for (long j = 0; j < cases(); ++j) loads_[j].add(t, f.col(j));
  }
  void start_stepping(double dt) {
    stepping_ = std::chrono::steady_clock::now();
    // Every so many steps, so that the samples are evenly spaced (the band limit's filter
    // takes them so; recording at the first step past each interval had jittered them).
    step_ = dt;
    stride_ = std::max(1L, std::lround(options_.output_interval / dt));
  }
  // Several processes: each snapshot node's values from the lowest process that steps it.
  void use_processes(const std::vector<int>& local_nodes, std::size_t node_count) {
    if (snapshots_.empty() || world().size == 1) return;
    std::vector<char> local(node_count, 0);
    for (int node : local_nodes) local[node] = 1;
    std::vector<char> mine;
    for (int node : snapshots_.front().nodes()) mine.push_back(local[node]);
    const std::vector<int> owner = lowest_ranks_where(mine);
    owned_.clear();
    for (int o : owner) owned_.push_back(o == world().rank);
  }
  // Stepping from rest on the loads' change: the static state to add to the displacements.
  void add_static_state(const CaseMatrix& u0) { static_state_ = &u0; }
  void sample(const SteppingState& stepped) {
    if (const int signal = interrupted())
      throw std::runtime_error(
          fmt::format("interrupted (signal {}) at t = {:.3f} s; the earlier outputs are kept",
                      signal, stepped.t));
    // (The static state is added to the receivers' displacements at the end.)
    if (std::lround(stepped.t / step_) % stride_ == 0)
      for (long j = 0; j < cases(); ++j) receivers_[j].record(stepped.t, stepped.u, stepped.v, j);
    const bool snap = std::any_of(snapshots_.begin(), snapshots_.end(),
                                  [&](const SurfaceSnapshots& s) { return s.due(stepped.t); });
    std::optional<SteppingState> total;
    if (static_state_ && snap)
      total = SteppingState{stepped.t, stepped.u + *static_state_, stepped.v};
    const SteppingState& s = total ? *total : stepped;
    for (std::size_t j = 0; j < snapshots_.size(); ++j) snapshot(j, s);
    const double wall = seconds_since(stepping_);
    if (options_.progress && world().root() && wall > last_progress_ + 1.0) {
      last_progress_ = wall;
      const double done = s.t / run_.duration;
      std::fprintf(stderr, "\r  stepping: t = %.3f s of %.3f s (%3.0f%%), %.0f s left   ", s.t,
                   run_.duration, 100 * done, done > 0 ? wall * (1 - done) / done : 0.0);
    }
  }
  std::vector<Receivers> finish() {
    if (last_progress_ > 0) std::fprintf(stderr, "\n");
    if (static_state_)
      for (long j = 0; j < cases(); ++j) receivers_[j].add_displacement(*static_state_, j);
    if (world().root())
      for (const SurfaceSnapshots& s : snapshots_) s.finish();
    return std::move(receivers_);
  }
  double seconds_stepping() const { return seconds_since(stepping_); }

 private:
  void snapshot(std::size_t j, const SteppingState& s) {
    SurfaceSnapshots& snap = snapshots_[j];
    if (!snap.due(s.t)) return;
    std::vector<double> values = snap.values(s.u, s.v, static_cast<Eigen::Index>(j));
    if (!owned_.empty()) {  // zero where another process holds the node, then summed
      const std::size_t count = snap.nodes().size();
      for (std::size_t i = 0; i < count; ++i)
        if (!owned_[i])
          for (int c = 0; c < 3; ++c) values[3 * i + c] = values[3 * (count + i) + c] = 0;
      sum_to_root(values);
    }
    if (world().root())
      snap.write(s.t, values);
    else
      snap.skip();
  }
  std::vector<char> owned_;  // per snapshot node, whether this process sends it
  const CaseMatrix* static_state_ = nullptr;
  const RunDescription& run_;
  SimulationOptions options_;
  std::vector<MovingLoads> loads_;
  std::vector<Receivers> receivers_;
  std::vector<SurfaceSnapshots> snapshots_;
  std::chrono::steady_clock::time_point stepping_;
  double step_ = 1, last_progress_ = 0;
  long stride_ = 1;
};

std::optional<double> symmetry_plane(const PreparedRun& p) {
  return p.layout.mesh.half ? std::optional<double>(p.mesh.centre.y()) : std::nullopt;
}

// The initial loads' static state, when they are large enough to matter: a load of less than
// 1e-6 of the case's peak (a pulse's start) starts from rest.
CaseMatrix initial_state(const SpectralModel& model, const CaseMatrix& f0,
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

// The border's perfectly matched layer for the run (none: inactive).
PerfectlyMatchedLayer absorbing_layer(const PreparedRun& p) {
  const double thickness = p.layout.absorbing_layer;
  if (thickness <= 0) return {};
  return PerfectlyMatchedLayer::design(p.mesh.centre, p.mesh.radius, thickness,
                                       p.run.site.fastest_pressure_speed(), p.run.layer_reflection);
}

std::vector<Receivers> simulate_spectral(const PreparedRun& p, const SimulationOptions& options,
                                         SimulationSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  const RunDescription& run = p.run;
  const Processes processes = world();
  // The whole model on every process for the static state and the step (the same on all, so
  // they agree bit for bit); with several processes, each then steps its own part.
  const PerfectlyMatchedLayer layer = absorbing_layer(p);
  auto whole = std::make_unique<SpectralModel>(make_spectral_mesh(p.mesh, run.order), run.site,
                                               run.max_frequency, std::vector<int>{}, 0, layer);
  SurfaceLoadIntegrator surface(p.mesh.surface, 8, symmetry_plane(p));
  surface.use_spectral_faces(whole->mesh().surface_nodes, whole->mesh().basis);
  CaseOutputs outputs(p, surface, p.mesh, options);
  const double limit = stable_time_step(*whole);
  const double dt = std::min(run.time_step.value_or(limit), limit);
  const long steps = std::lround(std::ceil(run.duration / dt));
  if (processes.root()) {
    fmt::print(
        "spectral elements of order {}: {} DOFs ({:.1f} s); time step {:.3g} s (stable limit "
        "{:.3g} s), {} steps{}\n",
        run.order, whole->dofs(), seconds_since(start), dt, limit, steps,
        processes.size > 1 ? fmt::format(", on {} processes", processes.size) : "");
    if (layer.active())
      fmt::print(
          "absorbing layer: {:.2f} m to the border ({:.2f} m to {:.2f} m), d0 = {:.4g} 1/s; {} of "
          "{} element batches step its memory\n",
          layer.thickness, layer.inner_radius, p.mesh.radius, layer.peak_damping,
          whole->stiffness().layer_batches(), whole->stiffness().batches());
    if (whole->damping().active()) {
      std::string ratios;
      for (double f : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
        if (f <= run.max_frequency + 1e-9)
          ratios += fmt::format(" {:.3g}% at {:g} Hz,", 100 * whole->damping().ratio_at(f), f);
      fmt::print("viscoelastic damping ({} mechanisms, speeds as given at {:.3g} Hz):{}\n",
                 whole->damping().weights.size(), whole->damping().reference_frequency,
                 ratios.substr(0, ratios.size() - 1));
    }
    std::fflush(stdout);
  }
  CaseMatrix f0 = CaseMatrix::Zero(whole->dofs(), outputs.cases());
  outputs.add_forces(0.0, f0);
  int iterations = 0;
  const CaseMatrix u0 = initial_state(*whole, f0, peak_loads(p), &iterations);
  // What stepping adds to the loads, row by row. With the layer it steps from rest on the
  // loads' change (spectral_model.h): less the initial loads, on their few rows. Without, from
  // the static state: the border's held reaction, on the border's DOFs only.
  std::vector<long> offset_rows;
  CaseMatrix offset;
  if (layer.active()) {
    offset = -f0;
    for (long d = 0; d < f0.rows(); ++d)
      if (!f0.row(d).isZero()) offset_rows.push_back(d);
  } else {
    offset = held_border_forces(*whole, u0);
  }
  std::unique_ptr<SpectralModel> part;
  if (processes.size > 1)
    part = std::make_unique<SpectralModel>(
        make_spectral_mesh(p.mesh, run.order), run.site, run.max_frequency,
        partition_elements(p.mesh, processes.size), processes.rank, layer);
  const SpectralModel& model = part ? *part : *whole;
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
  run_spectral_explicit(
      model, dt, run.duration,
      [&](double t, CaseMatrix& f) {
        outputs.add_forces(t, f);
        for (long d : offset_rows) f.row(d) += offset.row(d);
      },
      [&](const SteppingState& s) { outputs.sample(s); },
      layer.active() ? CaseMatrix::Zero(model.dofs(), outputs.cases()) : u0);
  if (summary) {
    summary->steps = steps, summary->time_step = dt, summary->dofs = model.dofs();
    summary->seconds_setup = setup, summary->seconds_stepping = outputs.seconds_stepping();
  }
  std::vector<Receivers> receivers = outputs.finish();
  gather_receivers(receivers, model.stiffness().nodes(), model.mesh().nodes.size());
  return receivers;
}

}  // namespace

std::vector<Receivers> simulate(const PreparedRun& p, const SimulationOptions& options,
                                SimulationSummary* summary) {
  std::vector<Receivers> receivers = simulate_spectral(p, options, summary);
  if (options.limit_band)
    for (Receivers& r : receivers) r.limit_band(p.run.max_frequency);
  return receivers;
}

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace soil
