#include "transfer/transfer_run.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

#include "io/interruption.h"
#include "operator/element_kernel.h"
#include "output/receivers.h"
#include "parallel/element_partition.h"
#include "parallel/parallel.h"
#include "simulation/run_model.h"
#include "stepping/explicit_stepper.h"
#include "stepping/local_time_stepper.h"
#include "stepping/stable_time_step.h"
#include "stepping/static_solve.h"
#include "transfer/road_strip.h"
#include "transfer/transfer_key.h"
#include "transfer/transfer_length.h"

namespace soil {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Unit forces at each receiver in each direction (column 3 r + d), spread over the nodes of
// the face under it by their shape functions (the receiver's own reading, transposed); a
// hanging node's share goes to its masters.
CaseMatrix receiver_forces(const Receivers& receivers, const NodalMesh& mesh) {
  std::vector<const HangingNode*> hanging(mesh.nodes.size(), nullptr);
  for (const HangingNode& h : mesh.hanging) hanging[h.node] = &h;
  CaseMatrix f = CaseMatrix::Zero(3L * static_cast<long>(mesh.nodes.size()),
                                  3L * static_cast<long>(receivers.size()));
  for (std::size_t r = 0; r < receivers.size(); ++r)
    for (std::size_t k = 0; k < receivers.nodes(r).size(); ++k) {
      const int node = receivers.nodes(r)[k];
      const double w = receivers.weights(r)[k];
      for (int d = 0; d < 3; ++d) {
        const long column = 3L * static_cast<long>(r) + d;
        if (!hanging[node]) {
          f(3L * node + d, column) += w;
          continue;
        }
        for (std::size_t m = 0; m < hanging[node]->masters.size(); ++m)
          f(3L * hanging[node]->masters[m] + d, column) += w * hanging[node]->weights[m];
      }
    }
  return f;
}

// Each strip node's values from the lowest process that steps it, on the root.
void gather_strip(std::vector<double>& history, const std::vector<int>& strip,
                  const std::vector<int>& local_nodes, std::size_t node_count, long per_node) {
  if (world().size == 1) return;
  std::vector<char> local(node_count, 0);
  for (int node : local_nodes) local[node] = 1;
  std::vector<char> mine;
  for (int node : strip) mine.push_back(local[node]);
  const std::vector<int> owner = lowest_ranks_where(mine);
  const long cases = static_cast<long>(history.size()) / (per_node * long(strip.size()));
  std::vector<double> values;
  for (long c = 0; c < cases; ++c) {
    const long first = c * per_node * static_cast<long>(strip.size());
    values.assign(history.begin() + first,
                  history.begin() + first + per_node * static_cast<long>(strip.size()));
    for (std::size_t i = 0; i < strip.size(); ++i)
      if (owner[i] != world().rank)
        std::fill(values.begin() + long(i) * per_node, values.begin() + long(i + 1) * per_node,
                  0.0);
    sum_to_root(values);
    std::copy(values.begin(), values.end(), history.begin() + first);
  }
}

// Steps per sample of the recorded response: every step (the convolution is then the
// stepper's own sum) unless the history would pass 1 GiB, else the fewest steps that divide
// the receivers' stride and keep it within that.
int sampling_stride(int output_stride, long steps, long series) {
  constexpr double budget = 1 << 30;
  for (int m = 1; m < output_stride; ++m)
    if (output_stride % m == 0 && 8.0 * series * std::ceil(double(steps) / m) <= budget) return m;
  return output_stride;
}

void show_progress(double t, double duration, std::chrono::steady_clock::time_point start,
                   double& last) {
  const double wall = seconds_since(start);
  if (!world().root() || wall < last + 1.0) return;
  last = wall;
  const double done = t / duration;
  std::fprintf(stderr, "\r  transfer run: t = %.3f s of %.3f s (%3.0f%%), %.0f s left   ", t,
               duration, 100 * done, done > 0 ? wall * (1 - done) / done : 0.0);
}

}  // namespace

TransferFunctions compute_transfer_functions(const PreparedRun& p, const SimulationOptions& options,
                                             double recorded, TransferRunSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  const RunDescription& run = p.run;
  if (run.pulse || p.loads.empty())
    throw std::invalid_argument(
        fmt::format("{}: transfer functions need the load cases whose road they serve (load.file "
                    "or load.cases), not a test pulse",
                    run.file));
  const PerfectlyMatchedLayer layer = absorbing_layer(p);
  auto whole = std::make_unique<GroundModel>(make_nodal_mesh(p.mesh, run.order), run.site,
                                             run.max_frequency, std::vector<int>{}, 0, layer);
  SurfaceLoadIntegrator surface(p.mesh.surface, 8, symmetry_plane(p));
  surface.use_gll_faces(whole->mesh().surface_nodes, whole->mesh().basis);
  const Receivers receivers(surface, run.receivers);
  TransferFunctions t;
  t.key = transfer_key(p, whole->mesh());
  t.receivers = run.receivers;
  t.nodes = road_strip_nodes(whole->mesh(), p.loads, run.duration);
  t.max_frequency = run.max_frequency;
  t.duration = run.duration;
  const double limit = stable_time_step(*whole);
  const TimeLevels levels = time_levels(*whole, run, limit);
  t.time_step = run_time_step(run, levels, limit);
  t.output_stride =
      static_cast<int>(std::max(1L, std::lround(options.output_interval / t.time_step)));
  recorded = std::min(recorded, run.duration);
  const long steps = std::lround(std::ceil(recorded / t.time_step));
  t.stride = sampling_stride(t.output_stride, steps, t.cases() * t.strip_dofs());
  const long window = window_samples(run.duration, t.time_step, t.stride);
  const long samples = (steps + t.stride - 1) / t.stride;
  t.recorded = static_cast<double>(samples * t.stride) * t.time_step;
  t.transform_length = transform_length(window, samples, t.sample_step());
  t.bins = static_cast<int>(std::ceil(run.max_frequency * t.transform_length * t.sample_step()));
  // The static share: unit forces at the receivers, to 1e-8 (the run's own state is to 1e-6).
  const CaseMatrix unit = receiver_forces(receivers, whole->mesh());
  int iterations = 0;
  const CaseMatrix statics = solve_static(*whole, unit, 1e-8, &iterations);
  t.statics.resize(t.strip_dofs(), t.cases());
  for (std::size_t i = 0; i < t.nodes.size(); ++i)
    for (int c = 0; c < 3; ++c) t.statics.row(3 * long(i) + c) = statics.row(3L * t.nodes[i] + c);
  const Processes processes = world();
  if (processes.root()) {
    fmt::print(
        "transfer run: {} impulses (3 per receiver) on {} DOFs, time step {:.3g} s, {} steps "
        "({:.3g} s of the {:.3g} s window); the road's strip: {} nodes; static share {} CG "
        "iterations\n",
        t.cases(), whole->dofs(), t.time_step, steps, t.recorded, run.duration, t.nodes.size(),
        iterations);
    std::fflush(stdout);
  }
  std::unique_ptr<GroundModel> part;
  if (processes.size > 1)
    part = std::make_unique<GroundModel>(
        make_nodal_mesh(p.mesh, run.order), run.site, run.max_frequency,
        partition_elements(p.mesh, processes.size, kernel_lanes), processes.rank, layer);
  const GroundModel& model = part ? *part : *whole;
  const std::vector<int> local_nodes = model.stiffness().nodes();
  const std::size_t node_count = model.mesh().nodes.size();
  if (part) whole.reset();
  const double setup = seconds_since(start);
  // Impulses of 1 N s: a force of 1/dt over the first step.
  const double dt = t.time_step;
  const CaseForces forces = [&](double time, CaseMatrix& f) {
    if (time == 0) f += unit / dt;
  };
  const long J = t.strip_dofs();
  std::vector<double> history(static_cast<std::size_t>(t.cases() * J * samples), 0.0f);
  const auto stepping = std::chrono::steady_clock::now();
  double last_progress = 0;
  const StateSampler sample = [&](const SteppingState& s) {
    if (const int signal = bumpwave::interrupted())
      throw std::runtime_error(fmt::format("interrupted (signal {}) at t = {:.3f} s", signal, s.t));
    // Each step's displacement shared between the samples before and after it, linearly
    // (the triangle of a sample's neighbours): the sum over steps that a load linear between
    // samples meets. Point samples every few steps would alias the impulse's response near
    // the step's limit (up to 1/(2 dt)) into the band; these weights vanish at the sampling
    // rate and its multiples.
    const long step = std::lround(s.t / dt), n = step / t.stride;
    const double after = static_cast<double>(step % t.stride) / t.stride;
    for (long i = 0; i < J; ++i) {
      const long row = 3L * t.nodes[i / 3] + i % 3;
      for (int c = 0; c < t.cases(); ++c) {
        const long at = (c * J + i) * samples + n;
        const double u = s.u(row, c) / t.stride;
        history[static_cast<std::size_t>(at)] += (1 - after) * u;
        if (after > 0 && n + 1 < samples) history[static_cast<std::size_t>(at + 1)] += after * u;
      }
    }
    if (options.progress) show_progress(s.t, t.recorded, stepping, last_progress);
  };
  const CaseMatrix initial = CaseMatrix::Zero(model.dofs(), t.cases());
  if (levels.active())
    step_local_time_steps(model, levels, t.recorded, forces, sample, initial);
  else
    step_central_differences(model, dt, t.recorded, forces, sample, initial);
  if (options.progress && processes.root() && last_progress > 0) std::fprintf(stderr, "\n");
  gather_strip(history, t.nodes, local_nodes, node_count, 3 * samples);
  if (summary) {
    summary->steps = steps, summary->time_step = dt, summary->seconds_setup = setup;
    summary->seconds_stepping = seconds_since(stepping);
    summary->static_iterations = iterations, summary->processes = processes.size;
  }
  if (!processes.root()) return {};
  // Each series' spectrum below f_max, zero-padded to the transform's length.
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> series(static_cast<std::size_t>(t.transform_length), 0.0);
  std::vector<std::complex<double>> spectrum;
  t.spectra.resize(static_cast<std::size_t>(t.cases() * J * t.bins));
  for (long s = 0; s < t.cases() * J; ++s) {
    std::copy_n(history.begin() + s * samples, samples, series.begin());
    fft.fwd(spectrum, series);
    for (int k = 0; k < t.bins; ++k)
      t.spectra[static_cast<std::size_t>(s * t.bins + k)] = std::complex<float>(spectrum[k]);
  }
  return t;
}

}  // namespace soil
