// soilfe: the soil step. Reads a run file (docs/soil-run-format.md) and the load file,
// reports the resolution the physics asks for and the mesh, steps the hemisphere of finite
// elements in time and writes the receivers' histories, PPV and spectra.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <mpi.h>
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "io/atomic_write.h"
#include "io/interruption.h"
#include "io/output_paths.h"
#include "io/output_staging.h"
#include "mesh/nodal_mesh.h"
#include "output/receiver_files.h"
#include "parallel/parallel.h"
#include "setup/prepared_run.h"
#include "setup/run_report.h"
#include "simulation/run_record.h"
#include "simulation/simulation.h"
#include "transfer/stored_transfer.h"
#include "transfer/transfer_file.h"
#include "transfer/transfer_receivers.h"
#include "transfer/transfer_run.h"

namespace {

// Under mpirun, the cores of each machine shared among its processes (unless OMP_NUM_THREADS
// says otherwise): two processes on two cores step with one thread each.
void share_cores() {
  if (std::getenv("OMP_NUM_THREADS")) return;
  MPI_Comm machine;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &machine);
  int here = 1;
  MPI_Comm_size(machine, &here);
  MPI_Comm_free(&machine);
  omp_set_num_threads(std::max(1, omp_get_num_procs() / here));
}

int run(int argc, char** argv);

// Whether this process sums load case j of a run by transfer functions.
bool mine(std::size_t j) {
  return static_cast<int>(j % static_cast<std::size_t>(soil::world().size)) == soil::world().rank;
}

// The receivers of every load case by way of the ground's transfer functions: `stored` when
// given, else computed (every process steps them) and written to `path`; each process sums
// the cases that are `mine` (the others' receivers are left without samples).
std::vector<soil::Receivers> receivers_by_transfer(const soil::PreparedRun& prepared,
                                                   const std::string& path, const std::string& key,
                                                   std::optional<soil::TransferFunctions> t,
                                                   bool quiet, soil::SimulationSummary& summary,
                                                   nlohmann::json& record) {
  const bool root = soil::world().root();
  const bool reused = t.has_value();
  soil::TransferRunSummary built;
  if (reused) {
    if (root) fmt::print("transfer functions: {} (key {}), reused\n", path, key);
  } else {
    soil::SimulationOptions options;
    options.progress = !quiet;
    t = soil::compute_transfer_functions(prepared, options, prepared.run.duration, &built);
    if (root) {
      soil::write_transfer_file(*t, path);
      fmt::print("transfer functions: {} (key {}), computed in {:.1f} s\n", path, key,
                 built.seconds_setup + built.seconds_stepping);
    }
    soil::wait_for_all();
    if (!root) t = soil::read_transfer_file(path);  // (the root alone gathered them)
  }
  // The load cases shared round-robin among the processes: each case's receivers are the same
  // bits on whichever process sums them.
  std::vector<soil::Receivers> receivers =
      soil::receivers_from_transfer(prepared, *t, [](std::size_t j) { return mine(j); });
  for (std::size_t j = 0; j < receivers.size(); ++j)
    if (mine(j)) receivers[j].limit_band(prepared.run.max_frequency);
  summary.time_step = t->time_step;
  summary.steps = std::lround(std::ceil(prepared.run.duration / t->time_step));
  summary.processes = soil::world().size;
  summary.seconds_setup = built.seconds_setup, summary.seconds_stepping = built.seconds_stepping;
  record = {{"file", path},
            {"key", key},
            {"reused", reused},
            {"window_s", t->duration},
            {"recorded_s", t->recorded},
            {"strip_nodes", t->nodes.size()},
            {"impulses", t->cases()},
            {"bins", t->bins}};
  return receivers;
}

// The folders written, all of them up to four, else the first two, the count and the last.
std::string listed(const std::vector<std::string>& folders) {
  if (folders.size() <= 4) return fmt::format("{}", fmt::join(folders, ", "));
  return fmt::format("{}, {}, ... ({} folders), {}", folders[0], folders[1], folders.size(),
                     folders.back());
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  share_cores();
  bumpwave::catch_interruptions();
  const int status = run(argc, argv);
  if (status != 0 && soil::world().size > 1) MPI_Abort(MPI_COMM_WORLD, status);
  MPI_Finalize();
  return status;
}

namespace {

int run(int argc, char** argv) {
  std::string run_file, out_dir, transfer;
  bool check = false, quiet = false, allow_large = false;
  CLI::App app{"soilfe: time-domain finite element model of the ground under moving tyre loads"};
  app.set_version_flag("--version", "soilfe (Bumpwave " BUMPWAVE_VERSION ")");
  app.add_option("run", run_file, "run file (JSON, docs/soil-run-format.md)")->required();
  app.add_option("--out", out_dir, "output directory");
  app.add_flag("--check", check,
               "check the run and load files and report the resolution and mesh; compute nothing");
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_option("--transfer", transfer,
                 "the receivers by reciprocity from the ground's transfer functions in FILE "
                 "(docs/transfer-format.md): reused when of this site, mesh, receivers and a "
                 "window at least as long, else computed and written there")
      ->type_name("FILE");
  app.add_flag("--allow-large", allow_large,
               "run even what the estimate says exceeds this machine's memory or 2e7 steps");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!check && out_dir.empty()) throw std::invalid_argument("--out DIR is required for a run");
    const bool root = soil::world().root();
    const soil::PreparedRun prepared = soil::prepare(
        soil::read_run_description(run_file),
        {.check_only = check, .allow_large = allow_large, .by_transfer = !transfer.empty()});
    if (root) soil::print_report(prepared);
    if (root && prepared.resolution.under_resolved)
      std::cerr << "soilfe: warning: the element size resolves the shortest wavelength with fewer "
                   "GLL intervals than asked\n";
    // A check tells scripts whether the run would go: 3 when soilfe would refuse it.
    if (check) return prepared.estimate.excess.empty() || allow_large ? 0 : 3;
    soil::StoredTransfer stored;
    if (!transfer.empty()) {
      stored = soil::stored_transfer(prepared, transfer);
      if (root && !stored.why_not.empty())
        fmt::print("transfer functions: {} are {}: computed anew\n", transfer, stored.why_not);
    }
    if (root) bumpwave::check_output_folder("--out", out_dir);
    // The root writes everything into a staging folder and commits it as a whole at the end.
    std::optional<bumpwave::OutputStaging> staging;
    if (root) staging.emplace(out_dir);
    const std::string write_to = root ? staging->path().string() : out_dir;
    soil::SimulationSummary summary;
    nlohmann::json transfer_record;
    const auto receivers =
        transfer.empty()
            ? soil::simulate(
                  prepared,
                  {.progress = !quiet, .output_directory = write_to, .allow_large = allow_large},
                  &summary)
            : receivers_by_transfer(prepared, transfer, stored.key, std::move(stored.functions),
                                    quiet, summary, transfer_record);
    if (!transfer.empty()) {  // each process writes the load cases it summed
      const std::string staged = soil::text_from_root(write_to);
      for (std::size_t i = 0; i < receivers.size(); ++i)
        if (mine(i))
          soil::write_receiver_files(receivers[i], soil::case_directory(prepared.run, staged, i),
                                     prepared.run.max_frequency);
      soil::wait_for_all();
    }
    if (!root) return 0;
    // The record beside the results, and in each load case's folder (a study moves those).
    nlohmann::json run_record = soil::run_record(prepared, summary);
    if (!transfer.empty()) run_record["transfer"] = transfer_record;
    const std::string record = run_record.dump(2) + "\n";
    bumpwave::write_atomically(std::filesystem::path(write_to) / "run_record.json", record);
    std::vector<std::string> written;
    for (std::size_t i = 0; i < receivers.size(); ++i) {
      const std::string case_dir = soil::case_directory(prepared.run, write_to, i);
      if (transfer.empty())
        soil::write_receiver_files(receivers[i], case_dir, prepared.run.max_frequency);
      if (case_dir != write_to)
        bumpwave::write_atomically(std::filesystem::path(case_dir) / "run_record.json", record);
      written.push_back(soil::case_directory(prepared.run, out_dir, i));
    }
    staging->commit();
    if (transfer.empty())
      fmt::print("{} steps of {:.3g} s: setup {:.1f} s, stepping {:.1f} s ({:.3g} s per step), ",
                 summary.steps, summary.time_step, summary.seconds_setup, summary.seconds_stepping,
                 summary.seconds_stepping / summary.steps);
    else if (transfer_record.value("reused", false))
      fmt::print("by transfer functions reused: no stepping; ");
    else
      fmt::print("by transfer functions: impulses set up in {:.1f} s, stepped in {:.1f} s; ",
                 summary.seconds_setup, summary.seconds_stepping);
    fmt::print(
        "peak memory {:.0f} MB\nwrote receivers.csv, ppv.csv, spectra.csv, third_octaves.csv, "
        "run_record.json to {}\n",
        soil::peak_memory_mb(), listed(written));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "soilfe: error: " << e.what() << "\n";
    return bumpwave::interrupted() ? 128 + bumpwave::interrupted() : 1;
  }
}

}  // namespace
