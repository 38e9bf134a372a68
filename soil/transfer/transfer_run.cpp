#include "transfer/transfer_run.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

#include "io/interruption.h"
#include "mesh/hanging_nodes.h"
#include "output/receivers.h"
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
// hanging node's share goes to its masters (C^T, as the operator's is).
CaseMatrix receiver_forces(const Receivers& receivers, const NodalMesh& mesh) {
  const int nodes = static_cast<int>(mesh.nodes.size());
  CaseMatrix f = CaseMatrix::Zero(3L * nodes, 3L * static_cast<long>(receivers.size()));
  for (std::size_t r = 0; r < receivers.size(); ++r)
    for (std::size_t k = 0; k < receivers.nodes(r).size(); ++k)
      for (int d = 0; d < 3; ++d)
        f(3L * receivers.nodes(r)[k] + d, 3L * static_cast<long>(r) + d) += receivers.weights(r)[k];
  if (mesh.hanging.empty()) return f;
  return CaseMatrix(constraint_matrix(mesh.hanging, nodes).transpose() * f);
}

// Each strip node's values from the lowest process that steps it, on the root: the others'
// entries zeroed, then one sum.
void gather_strip(std::vector<double>& history, const std::vector<int>& strip,
                  const std::vector<int>& local_nodes, std::size_t node_count, long per_node) {
  if (world().size == 1) return;
  std::vector<char> local(node_count, 0);
  for (int node : local_nodes) local[node] = 1;
  std::vector<char> mine;
  for (int node : strip) mine.push_back(local[node]);
  const std::vector<int> owner = lowest_ranks_where(mine);
  const long nodes = static_cast<long>(strip.size()),
             cases = long(history.size()) / (per_node * nodes);
  for (long c = 0; c < cases; ++c)
    for (long i = 0; i < nodes; ++i)
      if (owner[i] != world().rank) {
        const auto first = history.begin() + (c * nodes + i) * per_node;
        std::fill(first, first + per_node, 0.0);
      }
  sum_to_root(history);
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

// The impulses' response has died away when its largest displacement over the last
// `decay_window` seconds (of every series, on any process) is below `decay_level` of its peak;
// the record is then cut, tapered over its last `cut_taper` seconds. On the reference site
// the receivers' PPV came within 0.028 % and their velocity traces within 0.16 % RMS of the
// direct run's at 3e-3 (0.4-0.65 s), within 0.017 % and 0.10 % at 1e-3 (0.5-0.75 s, a third
// more stepping), 0.24 % and 0.38 % at 1e-2 (0.25-0.55 s); cut at 0.3 s without a taper:
// 0.08 %, 0.92 %.
constexpr double decay_level = 3e-3, decay_window = 0.05, shortest_record = 0.2, cut_taper = 0.1;

constexpr double kept_band = 2;  // the spectra's band over f_max

class DecayWatch {
 public:
  explicit DecayWatch(long samples_per_window) : every_(samples_per_window) {}
  // After sample n of the given values: true once the response has died away.
  bool done(long n, double largest_now) {
    window_max_ = std::max(window_max_, largest_now);
    if ((n + 1) % every_ != 0) return false;
    const double window = max_over_processes(window_max_);
    peak_ = std::max(peak_, window);
    window_max_ = 0;
    return peak_ > 0 && window < decay_level * peak_;
  }

 private:
  long every_;
  double window_max_ = 0, peak_ = 0;
};

void show_progress(const std::string& what, double t, double duration,
                   std::chrono::steady_clock::time_point start, double& last) {
  const double wall = seconds_since(start);
  if (!world().root() || wall < last + 1.0) return;
  last = wall;
  std::fprintf(stderr, "\r  transfer run, %s: t = %.3f s of at most %.3f s, %.0f s so far   ",
               what.c_str(), t, duration, wall);
}

// The strip's displacement (series c J + i: case c of the group, strip DOF i) under unit
// impulses `unit` (one column each) from rest, `samples` at most, until it has died away.
struct GroupRecord {
  std::vector<double> history;  // series by series, `samples` each
  long stepped = 0;             // the samples recorded (the rest zero)
  bool died_away = false;
};

GroupRecord record_impulses(const GroundModel& model, const TimeLevels& levels,
                            const ImplicitSystem* implicit, const TransferFunctions& t,
                            const CaseMatrix& unit, long samples, const std::string& what,
                            bool progress) {
  const double dt = t.time_step;
  const long J = t.strip_dofs(), cases = unit.cols();
  GroupRecord g;
  g.history.assign(static_cast<std::size_t>(cases * J * samples), 0.0);
  // Impulses of 1 N s: a force of 1/dt over the first step.
  const CaseForces forces = [&](double time, CaseMatrix& f) {
    if (time == 0) f += unit / dt;
  };
  const auto start = std::chrono::steady_clock::now();
  double last_progress = 0, last_time = 0, largest = 0;
  const double cap = static_cast<double>(samples * t.stride) * dt;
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
    last_time = s.t;
    if (n >= samples) return;  // a last step the rounding of the cap adds
    for (long i = 0; i < J; ++i) {
      const long row = 3L * t.nodes[i / 3] + i % 3;
      for (long c = 0; c < cases; ++c) {
        const auto at = static_cast<std::size_t>((c * J + i) * samples + n);
        const double u = s.u(row, c) / t.stride;
        largest = std::max(largest, std::abs(u));
        g.history[at] += (1 - after) * u;
        if (after > 0 && n + 1 < samples) g.history[at + 1] += after * u;
      }
    }
    if (progress) show_progress(what, s.t, cap, start, last_progress);
  };
  DecayWatch decay(std::max(1L, std::lround(decay_window / t.sample_step())));
  long last_sample = 0;
  const StopCondition stop = [&] {
    const long step = std::lround(last_time / dt);
    if ((step + 1) % t.stride != 0) return false;
    last_sample = step / t.stride;
    g.died_away = decay.done(last_sample, largest) && last_time >= shortest_record;
    largest = 0;
    return g.died_away;
  };
  const CaseMatrix initial = CaseMatrix::Zero(model.dofs(), cases);
  if (levels.active())
    step_local_time_steps(model, levels, cap, forces, sample, initial, stop);
  else
    step_central_differences(model, dt, cap, forces, sample, initial, stop, implicit);
  if (progress && world().root() && last_progress > 0) std::fprintf(stderr, "\n");
  g.stepped = g.died_away ? last_sample + 1 : samples;
  // Cut where it has died away or at the cap (the window and a taper's length): the last
  // `cut_taper` seconds tapered to zero (a jump there would come back as an echo of every
  // load, delayed by the record's length), the next sample's early share dropped.
  const long taper = std::min(g.stepped, std::lround(cut_taper / t.sample_step()));
  for (long s = 0; s < cases * J; ++s) {
    double* series = g.history.data() + s * samples;
    for (long n = 0; n < taper; ++n)
      series[g.stepped - taper + n] *= 0.5 * (1 + std::cos(std::numbers::pi * (n + 1) / taper));
    std::fill(series + g.stepped, series + samples, 0.0);
  }
  return g;
}

// Receiver r's unit forces (its 3 directions) of all receivers' (3 columns each).
CaseMatrix receiver_columns(const CaseMatrix& unit, long r) {
  return unit.middleCols(3 * r, 3);
}

// The static share: each receiver's 3 unit forces solved apart (to 1e-6 of the force, as a
// run's static state is), the receivers shared round robin among the processes (each solve the
// same on any), their strip rows gathered on the root (3J x cases).
Eigen::MatrixXd strip_statics(const GroundModel& whole, const CaseMatrix& unit,
                              const std::vector<int>& nodes, int* iterations) {
  const long J = 3L * static_cast<long>(nodes.size()), receivers = unit.cols() / 3;
  Eigen::MatrixXd statics = Eigen::MatrixXd::Zero(J, unit.cols());
  const Processes processes = world();
  *iterations = 0;
  for (long r = 0; r < receivers; ++r) {
    const int owner = static_cast<int>(r % processes.size);
    std::vector<double> rows(static_cast<std::size_t>(3 * J), 0.0);
    if (owner == processes.rank) {
      int it = 0;
      const CaseMatrix u = solve_static(whole, receiver_columns(unit, r), 1e-6, &it);
      *iterations += it;
      for (long i = 0; i < J; ++i)
        for (int d = 0; d < 3; ++d)
          rows[static_cast<std::size_t>(d * J + i)] = u(3L * nodes[i / 3] + i % 3, d);
    }
    send_to_root(rows, owner);
    for (long i = 0; i < J; ++i)
      for (int d = 0; d < 3; ++d) statics(i, 3 * r + d) = rows[static_cast<std::size_t>(d * J + i)];
  }
  return statics;
}

// Each series' spectrum below f_max, zero-padded to the transform's length, into the cases
// from `first` on.
void add_spectra(const GroupRecord& g, long samples, long first, TransferFunctions& t) {
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> series(static_cast<std::size_t>(t.transform_length), 0.0);
  std::vector<std::complex<double>> spectrum;
  const long J = t.strip_dofs(), series_count = static_cast<long>(g.history.size()) / samples;
  for (long s = 0; s < series_count; ++s) {
    std::copy_n(g.history.begin() + s * samples, samples, series.begin());
    fft.fwd(spectrum, series);
    std::complex<float>* out = t.spectra.data() + (first * J + s) * t.bins;
    for (int k = 0; k < t.bins; ++k) out[k] = std::complex<float>(spectrum[k]);
  }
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
  PerfectlyMatchedLayer layer = absorbing_layer(p);
  std::unique_ptr<GroundModel> whole = whole_model(p, layer);
  SurfaceLoadIntegrator surface(p.mesh.surface, 8, symmetry_plane(p));
  surface.use_gll_faces(whole->mesh().surface_nodes, whole->mesh().basis);
  const Receivers receivers(surface, run.receivers);
  TransferFunctions t;
  t.key = transfer_key(p, whole->mesh());
  t.receivers = run.receivers;
  std::vector<double> windows;
  for (std::size_t i = 0; i < p.loads.size(); ++i) windows.push_back(run.case_duration(i));
  t.nodes = road_strip_nodes(whole->mesh(), p.loads, windows);
  t.max_frequency = run.max_frequency;
  t.duration = run.duration;
  const double limit = stable_time_step(*whole);
  TimeLevels levels = time_levels(*whole, run, limit);
  const ImplicitChoice stiff = implicit_elements(*whole, run, limit);
  fit_layer_to_stretched_elements(p, stiff, levels, layer, whole);
  t.time_step = bounded_by_layer(run_time_step(run, levels, stiff, limit), layer, levels);
  t.output_stride =
      static_cast<int>(std::max(1L, std::lround(options.output_interval / t.time_step)));
  recorded = std::min(recorded, run.duration) + cut_taper;  // the taper beyond the window
  const long steps = std::lround(std::ceil(recorded / t.time_step));
  t.stride = sampling_stride(t.output_stride, steps, 3 * t.strip_dofs());
  const long window = window_samples(run.duration, t.time_step, t.stride);
  const long samples = (steps + t.stride - 1) / t.stride;
  t.transform_length = transform_length(window, samples, t.sample_step());
  // Kept to twice f_max: cut at f_max, the functions' own band edge would ring (a sinc in time,
  // reaching back from the loads' end into the window) at frequencies the receivers keep;
  // cut beyond, it rings where their band limit takes it out.
  t.bins = static_cast<int>(std::min<double>(
      t.transform_length / 2 + 1,
      std::ceil(kept_band * run.max_frequency * t.transform_length * t.sample_step())));
  const CaseMatrix unit = receiver_forces(receivers, whole->mesh());
  int iterations = 0;
  t.statics = strip_statics(*whole, unit, t.nodes, &iterations);
  const Processes processes = world();
  if (processes.root()) {
    fmt::print(
        "transfer run: 3 impulses at each of {} receivers on {} DOFs, time step {:.3g} s, each "
        "receiver's until their response dies away (at most {:.3g} s, the window); the road's "
        "strip: {} nodes; static share {} CG iterations\n",
        receivers.size(), whole->dofs(), t.time_step,
        static_cast<double>(samples * t.stride) * t.time_step, t.nodes.size(), iterations);
    std::fflush(stdout);
  }
  const std::optional<ImplicitSystem> implicit = implicit_system(*whole, stiff, t.time_step, limit);
  const std::unique_ptr<GroundModel> part =
      process_part(p, layer, whole.get(), implicit ? &*implicit : nullptr);
  const GroundModel& model = part ? *part : *whole;
  const std::vector<int> local_nodes = model.stiffness().nodes();
  const std::size_t node_count = model.mesh().nodes.size();
  if (part) whole.reset();
  const double setup = seconds_since(start);
  const auto stepping = std::chrono::steady_clock::now();
  // Receiver by receiver: each group stops when its own response has died away, and three
  // cases step at a run's cost per case where twelve together had cost a quarter more each.
  t.spectra.resize(static_cast<std::size_t>(t.cases() * t.strip_dofs() * t.bins));
  long stepped = 0;
  for (long r = 0; r < static_cast<long>(receivers.size()); ++r) {
    const std::string what = fmt::format("receiver {} of {}", r + 1, receivers.size());
    GroupRecord g = record_impulses(model, levels, implicit ? &*implicit : nullptr, t,
                                    receiver_columns(unit, r), samples, what, options.progress);
    gather_strip(g.history, t.nodes, local_nodes, node_count, 3 * samples);
    stepped += g.stepped * t.stride;
    t.recorded = std::max(t.recorded, static_cast<double>(g.stepped * t.stride) * t.time_step);
    if (processes.root()) {
      fmt::print(
          "transfer run, {}: the response {} after {:.3g} s\n", what,
          g.died_away ? "died away" : fmt::format("still not below {} of its peak", decay_level),
          static_cast<double>(g.stepped * t.stride) * t.time_step);
      std::fflush(stdout);
      add_spectra(g, samples, 3 * r, t);
    }
  }
  if (summary) {
    summary->steps = stepped, summary->time_step = t.time_step, summary->seconds_setup = setup;
    summary->seconds_stepping = seconds_since(stepping);
    summary->static_iterations = iterations, summary->processes = processes.size;
  }
  if (!processes.root()) return {};
  return t;
}

}  // namespace soil
