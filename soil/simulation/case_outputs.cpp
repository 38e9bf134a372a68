#include "simulation/case_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "io/interruption.h"
#include "parallel/parallel.h"

namespace soil {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

CaseOutputs::CaseOutputs(const PreparedRun& p, const SurfaceLoadIntegrator& surface,
                         const HexMesh& mesh, const SimulationOptions& options)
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

void CaseOutputs::add_forces(double t, CaseMatrix& f) const {
  for (long j = 0; j < cases(); ++j) loads_[j].add(t, f.col(j));
}

void CaseOutputs::start_stepping(double dt) {
  stepping_ = std::chrono::steady_clock::now();
  // Every so many steps, so that the samples are evenly spaced (the band limit's filter
  // takes them so; recording at the first step past each interval had jittered them).
  step_ = dt;
  stride_ = std::max(1L, std::lround(options_.output_interval / dt));
  // Band-limited outputs are recorded at every step and thinned after the low-pass: point
  // samples every few steps alias the mesh's fast modes that a tyre's impact excites near it
  // into the band (the dipping site at order 5: 2.19 mm/s at 2 m sampled every 1 ms, 1.86
  // recorded at each step or at half the step). A record that would pass 512 MB takes the
  // fewest steps that divide the output's and keep within it.
  if (options_.limit_band) {
    double points = 0;
    for (const Receivers& r : receivers_) points += static_cast<double>(r.size());
    const double steps = std::ceil(run_.duration / dt), budget = 512.0 * (1 << 20);
    long every = 1;
    while (every < stride_ && (stride_ % every != 0 || 48 * points * steps / every > budget))
      ++every;
    stride_ = every;
  }
}

void CaseOutputs::use_processes(const std::vector<int>& local_nodes, std::size_t node_count) {
  if (snapshots_.empty() || world().size == 1) return;
  std::vector<char> local(node_count, 0);
  for (int node : local_nodes) local[node] = 1;
  std::vector<char> mine;
  for (int node : snapshots_.front().nodes()) mine.push_back(local[node]);
  const std::vector<int> owner = lowest_ranks_where(mine);
  owned_.clear();
  for (int o : owner) owned_.push_back(o == world().rank);
}

void CaseOutputs::sample(const SteppingState& stepped) {
  if (const int signal = bumpwave::interrupted())
    throw std::runtime_error(
        fmt::format("interrupted (signal {}) at t = {:.3f} s; the earlier outputs are kept", signal,
                    stepped.t));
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
  show_progress(s.t);
}

void CaseOutputs::show_progress(double t) {
  const double wall = seconds_since(stepping_);
  if (options_.progress && world().root() && wall > last_progress_ + 1.0) {
    last_progress_ = wall;
    const double done = t / run_.duration;
    std::fprintf(stderr, "\r  stepping: t = %.3f s of %.3f s (%3.0f%%), %.0f s left   ", t,
                 run_.duration, 100 * done, done > 0 ? wall * (1 - done) / done : 0.0);
  }
}

std::vector<Receivers> CaseOutputs::finish() {
  if (last_progress_ > 0) std::fprintf(stderr, "\n");
  if (static_state_)
    for (long j = 0; j < cases(); ++j) receivers_[j].add_displacement(*static_state_, j);
  if (world().root())
    for (const SurfaceSnapshots& s : snapshots_) s.finish();
  return std::move(receivers_);
}

double CaseOutputs::seconds_stepping() const {
  return seconds_since(stepping_);
}

void CaseOutputs::snapshot(std::size_t j, const SteppingState& s) {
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

}  // namespace soil
