// The spectral elements' matrix-free stiffness on the reference case's mesh (half hemisphere
// R = 32 m, f_max 50 Hz, c_s 200 m/s): seconds per product on 1 and on all threads, the
// operations per second, and the time step. Prints one Markdown table row per order.
#include <fmt/format.h>
#include <omp.h>

#include <chrono>

#include "simulation/simulation.h"
#include "stepping/ground_model.h"
#include "stepping/stable_time_step.h"

using namespace soil;

namespace {

double seconds_per_apply(const GroundModel& model, int threads) {
  omp_set_num_threads(threads);
  CaseMatrix x = CaseMatrix::Random(model.dofs(), 1), y;
  model.internal_forces(x, nullptr, y);  // warm up
  int repeats = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  do {
    model.internal_forces(x, nullptr, y);
    ++repeats;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed < 2.0);
  return elapsed / repeats;
}

}  // namespace

int main() {
  const int threads = omp_get_max_threads();
  fmt::print(
      "| order | elements | DOFs | time step [s] | product, 1 thread [ms] | product, {} threads "
      "[ms] | GFLOP/s ({} threads) | ns per DOF ({} threads) |\n",
      threads, threads, threads);
  fmt::print("|---|---|---|---|---|---|---|---|\n");
  for (int order : {2, 3, 4, 5, 6}) {
    const std::string json = fmt::format(R"({{
      "site": {{"halfspace": {{"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}}}},
      "domain": {{"radius": 32}}, "resolution": {{"fmax": 50, "order": {}}}, "time": {{"duration": 1}},
      "load": {{"pulse": {{"kind": "hann", "amplitude": 1000, "duration": 0.08}}}},
      "receivers": {{"points": [[8, 0]]}}}})",
                                         order);
    const PreparedRun p = prepare(parse_run_description(json, "bench.json"));
    const GroundModel model(make_nodal_mesh(p.mesh, order), p.run.site, p.run.max_frequency);
    const double one = seconds_per_apply(model, 1), all = seconds_per_apply(model, threads);
    fmt::print("| {} | {} | {} | {:.3g} | {:.2f} | {:.2f} | {:.2f} | {:.1f} |\n", order,
               model.mesh().elements(), model.dofs(), stable_time_step(model), 1e3 * one, 1e3 * all,
               2 * model.stiffness().operations_per_apply() / all / 1e9, all / model.dofs() * 1e9);
  }
}
