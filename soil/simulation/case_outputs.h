#pragma once
// What stepping needs besides the model: the loads of every case, the receivers, the
// snapshots and the progress line.
#include <chrono>
#include <vector>

#include "loads/moving_loads.h"
#include "loads/surface_load.h"
#include "mesh/case_matrix.h"
#include "mesh/hemisphere_mesh.h"
#include "output/receivers.h"
#include "output/surface_snapshots.h"
#include "setup/prepared_run.h"
#include "simulation/simulation_options.h"
#include "stepping/stepping_state.h"

namespace soil {

class CaseOutputs {
 public:
  CaseOutputs(const PreparedRun& p, const SurfaceLoadIntegrator& surface, const HexMesh& mesh,
              const SimulationOptions& options);
  long cases() const { return static_cast<long>(loads_.size()); }
  // Every case's nodal forces at t, one column each, added to f.
  void add_forces(double t, CaseMatrix& f) const;
  void start_stepping(double dt);
  // Several processes: each snapshot node's values from the lowest process that steps it.
  void use_processes(const std::vector<int>& local_nodes, std::size_t node_count);
  // Stepping from rest on the loads' change: the static state to add to the displacements.
  void add_static_state(const CaseMatrix& u0) { static_state_ = &u0; }
  // Throws std::runtime_error when SIGINT or SIGTERM arrived.
  void sample(const SteppingState& stepped);
  std::vector<Receivers> finish();
  double seconds_stepping() const;

 private:
  void snapshot(std::size_t j, const SteppingState& s);
  void show_progress(double t);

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

}  // namespace soil
