#include "traffic.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <set>

#include "check.h"
#include "io/atomic_output_file.h"
#include "processes.h"
#include "soil_run_file.h"
#include "traffic_population.h"
#include "traffic_summary.h"
#include "vehicle_run.h"

namespace bumpwave::driver {
namespace {

namespace fs = std::filesystem;

void write_passages(const std::vector<Passage>& passages, const fs::path& out) {
  AtomicOutputFile file((out / "passages.csv").string());
  file.stream() << "passage,vehicle,speed_kmh,bump,roughness,seed,run\n";
  for (const Passage& p : passages)
    file.stream() << fmt::format("{},{},{},{},{},{},{}\n", p.number, p.vehicle, p.speed_kmh,
                                 p.bump_name, p.iso_class ? std::string(1, p.iso_class) : "smooth",
                                 p.iso_class ? std::to_string(p.seed) : "", p.run);
  file.commit();
}

// The passages' distinct vehicle runs, in the order first drawn.
std::vector<const Passage*> distinct_runs(const std::vector<Passage>& passages) {
  std::vector<const Passage*> runs;
  std::set<std::string> seen;
  for (const Passage& p : passages)
    if (seen.insert(p.run).second) runs.push_back(&p);
  return runs;
}

// What a failed program said: its log's first line naming an error, else its last line (MPI's
// own lines after it are noise).
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find("error: ") != std::string::npos && line.find("----") == std::string::npos)
      return line;
    if (!line.empty()) last = line;
  }
  return last;
}

void vehicle_runs(const std::vector<const Passage*>& runs, const Programs& programs,
                  const fs::path& out, int jobs) {
  std::vector<std::vector<Command>> work;
  for (const Passage* r : runs) {
    const fs::path folder = out / "runs" / r->run;
    fs::create_directories(folder);
    Command solver({programs.vehicle_solver(r->vehicle), "--speed-kmh",
                    std::to_string(r->speed_kmh), "--bump", r->road, "--loads",
                    (folder / "loads.csv").string(), "--quiet", "--record",
                    (folder / "vehicle_record.json").string()});
    solver.out = solver.err = (folder / "vehicle.log").string();
    std::ofstream{solver.out};
    work.push_back({solver});
  }
  std::size_t failed = 0, done = 0;
  run_jobs(work, jobs, [&](std::size_t i, int status) {
    ++done;
    if (status != 0 && failed++ == 0)
      std::cerr << fmt::format("  {}: the vehicle run FAILED: {}\n", runs[i]->run,
                               last_line(out / "runs" / runs[i]->run / "vehicle.log"));
    if (done % 50 == 0 || done == runs.size())
      std::cout << fmt::format("  vehicles: {} of {} run\n", done, runs.size()) << std::flush;
  });
  if (failed > 0)
    throw CommandFailed(fmt::format("{} vehicle runs failed (their logs: {}/runs/RUN/vehicle.log)",
                                    failed, out.string()));
}

// Every run a load case of one soil model, each stepped over its own window, by the ground's
// transfer functions.
void soil_by_transfer(const std::vector<const Passage*>& runs, const Prediction& base,
                      const Programs& programs, const fs::path& out, const std::string& transfer) {
  const fs::path soil = out / "soil";
  fs::create_directories(soil);
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  double longest = 0;
  for (const Passage* r : runs) {
    const std::string loads = (out / "runs" / r->run / "loads.csv").string();
    const std::string window = window_text(soil_window(loads));
    longest = std::max(longest, std::stod(window));
    cases.push_back({{"name", r->run},
                     {"file", "../runs/" + r->run + "/loads.csv"},
                     {"duration", number_json(window)}});
  }
  const std::optional<double> middle =
      placed_middle((out / "runs" / runs.front()->run / "vehicle_record.json").string());
  AtomicOutputFile run_file((soil / "run.json").string());
  run_file.stream() << run_file_text(
      driver::soil_run(base, {{"cases", cases}}, window_text(longest), middle));
  run_file.commit();
  fmt::print("  soil: {} load cases by the ground's transfer functions in {} ({}/soilfe.log)\n",
             runs.size(), transfer, soil.string());
  std::cout.flush();
  Command soilfe(programs.soilfe());
  soilfe.out = soilfe.err = (soil / "soilfe.log").string();
  std::ofstream{soilfe.out};
  for (const std::string& a : {(soil / "run.json").string(), std::string("--out"), soil.string(),
                               std::string("--transfer"), transfer})
    soilfe.argv.push_back(a);
  if (run(soilfe) != 0)
    throw CommandFailed(fmt::format("soilfe FAILED: {} (see {}/soilfe.log)",
                                    last_line(soil / "soilfe.log"), soil.string()));
}

}  // namespace

void traffic(const TrafficOptions& o, const Programs& programs) {
  if (o.base.scenario.empty())
    throw std::invalid_argument(
        "needs a scenario file with a \"traffic\" section (docs/traffic-format.md)");
  const int jobs = jobs_of(o.jobs);
  const Prediction base = check(o.base, programs);
  Population population =
      read_population(o.base.scenario, base.bump, built_vehicles(programs.source));
  if (o.passages) population.passages = *o.passages;
  if (o.seed) population.seed = *o.seed;
  programs.soilfe();  // BUMPWAVE_SOIL_PROCESSES checked before anything is written
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Passage> passages = draw_passages(population);
  const std::vector<const Passage*> runs = distinct_runs(passages);
  const fs::path out = o.out;
  fs::create_directories(out);
  write_passages(passages, out);
  fmt::print("traffic: {} passages drawn (seed {}), {} distinct vehicle runs, in {}/\n",
             passages.size(), population.seed, runs.size(), out.string());
  std::cout.flush();
  if (o.draw_only) return;
  auto lap = [last = start]() mutable {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    return seconds;
  };
  vehicle_runs(runs, programs, out, jobs);
  fmt::print("  vehicles in {:.1f} s\n", lap());
  soil_by_transfer(runs, base, programs, out,
                   o.transfer.empty() ? (out / "transfer.tf").string() : o.transfer);
  fmt::print("  soil in {:.1f} s\n", lap());
  const auto seconds = [&] {
    return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() -
                                                            start)
        .count();
  };
  write_traffic_summary(passages, population, out, seconds());
  fmt::print("  summary in {:.1f} s\n", lap());
  fmt::print(
      "traffic: wrote {0}/report.md, {0}/percentiles.csv, {0}/passage_ppv.csv, "
      "{0}/ppv_exceedance.png in {1} s\n",
      out.string(), seconds());
}

}  // namespace bumpwave::driver
