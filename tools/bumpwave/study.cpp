#include "study.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "check.h"
#include "io/atomic_output_file.h"
#include "prediction.h"
#include "soil_run_file.h"
#include "study_summary.h"
#include "vehicle_run.h"

namespace bumpwave::driver {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t cases_per_soil_model = 8;

std::vector<std::string> words(const std::string& list) {
  std::stringstream in(list);
  std::vector<std::string> all;
  for (std::string w; in >> w;) all.push_back(w);
  return all;
}

// The scenarios' predictions, each checked as tools/predict checks its options.
std::vector<StudyCase> cases_of(const StudyOptions& o, const Programs& programs) {
  std::vector<StudyCase> cases;
  for (const std::string& shape : words(o.shapes))
    for (const std::string& height : words(o.heights))
      for (const std::string& speed : words(o.speeds)) {
        PredictOptions p = o.base;
        set_option(p, "shape", shape), set_option(p, "height", height);
        set_option(p, "speed", speed);
        cases.push_back({fmt::format("{}_h{}_v{}", shape, height, speed), shape, height, speed,
                         check(p, programs)});
      }
  if (cases.empty())
    throw std::invalid_argument(
        "no scenarios (--shapes, --heights and --speeds need a value each)");
  return cases;
}

// Runs one job per case, at most `jobs` at a time, each case's output appended to its log;
// throws CommandFailed naming the first that failed.
void in_parallel(const std::vector<const StudyCase*>& cases,
                 const std::vector<std::vector<Command>>& work, int jobs, const fs::path& out,
                 const char* stage) {
  bool failed = false;
  run_jobs(work, jobs, [&](std::size_t i, int status) {
    if (status == 0 && std::string(stage) == "report")
      std::cout << fmt::format("  {}: done", cases[i]->name) << std::endl;
    if (status != 0)
      std::cerr << fmt::format("  {}: {} FAILED (see {}/{}.log)\n", cases[i]->name, stage,
                               out.string(), cases[i]->name);
    failed = failed || status != 0;
  });
  if (failed) throw CommandFailed(fmt::format("the {} stage failed", stage));
}

// Cases that share a soil model, the window it steps and, by transfer functions, each case's
// own (empty: the group's).
struct SoilGroup {
  std::vector<const StudyCase*> cases;
  std::string duration;
  std::vector<std::string> windows;
  bool transfer = false;
};

// By the ground's transfer functions (soilfe --transfer): every scenario in one soil model,
// each with its own window (or --duration's), the model's the longest; the impulses are
// stepped once.
SoilGroup transfer_group(const std::vector<const StudyCase*>& pending, const fs::path& out) {
  const std::string& given = pending.front()->prediction.given.duration;
  if (!given.empty()) return {pending, given, {}, true};  // one window for all
  SoilGroup group{pending, "", {}, true};
  double longest = 0;
  for (const StudyCase* c : pending) {
    const SoilWindow w = soil_window((out / c->name / "loads.csv").string());
    group.windows.push_back(window_text(w));
    longest = std::max(longest, std::stod(group.windows.back()));
  }
  group.duration = window_text(longest);
  return group;
}

// Each scenario steps at least its own window (until its tyres' loads have settled, as a
// prediction of it alone does: a common 1.5 s had cut off a slow vehicle's rear axle, 25-36 %
// low at 2-4 m for a cleat at 20 km/h). Sorted by window, up to 8 cases a group whose longest
// window every member's load file covers; a given --duration steps every group alike.
std::vector<SoilGroup> soil_groups(const std::vector<const StudyCase*>& pending,
                                   const fs::path& out) {
  std::vector<SoilGroup> groups;
  const std::string& given = pending.front()->prediction.given.duration;
  if (!given.empty()) {
    for (std::size_t g = 0; g < pending.size(); g += cases_per_soil_model) {
      const auto first = pending.begin() + static_cast<std::ptrdiff_t>(g);
      const std::size_t n = std::min(cases_per_soil_model, pending.size() - g);
      groups.push_back({{first, first + static_cast<std::ptrdiff_t>(n)}, given, {}, false});
    }
    return groups;
  }
  std::vector<std::pair<SoilWindow, const StudyCase*>> windows;
  for (const StudyCase* c : pending)
    windows.emplace_back(soil_window((out / c->name / "loads.csv").string()), c);
  std::stable_sort(windows.begin(), windows.end(),
                   [](const auto& a, const auto& b) { return a.first.settled < b.first.settled; });
  double covered = 0;  // the shortest load file in the group
  for (const auto& [window, c] : windows) {
    if (groups.empty() || groups.back().cases.size() == cases_per_soil_model ||
        window.settled > std::min(covered, window.file_end)) {
      groups.push_back({});
      covered = window.file_end;
    }
    covered = std::min(covered, window.file_end);
    groups.back().cases.push_back(c);
    groups.back().duration = window_text(window);
  }
  return groups;
}

// One soil model for a group of cases: each a load case, its outputs moved into the case's
// folder with the run file and soilfe's log.
void soil_group(const SoilGroup& g, const fs::path& soil, const fs::path& out,
                const Programs& programs) {
  const std::vector<const StudyCase*>& group = g.cases;
  fs::create_directories(soil);
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < group.size(); ++i) {
    cases.push_back({{"name", group[i]->name}, {"file", "../" + group[i]->name + "/loads.csv"}});
    if (!g.windows.empty()) cases.back()["duration"] = number_json(g.windows[i]);
  }
  const Prediction& p = group.front()->prediction;
  AtomicOutputFile run_file((soil / "run.json").string());
  run_file.stream() << run_file_text(soil_run(p, {{"cases", cases}}, g.duration));
  run_file.commit();
  fmt::print("  soil model for {} scenarios{} ({}/soilfe.log)\n", group.size(),
             g.transfer ? fmt::format(", by the ground's transfer functions in {}/transfer.tf",
                                      out.string())
                        : "",
             soil.string());
  std::cout.flush();
  Command soilfe(programs.soilfe());
  // Its report and its errors in one log (a new one for each run of the group).
  soilfe.out = soilfe.err = (soil / "soilfe.log").string();
  std::ofstream{soilfe.out};
  soilfe.append = true;
  for (const std::string& a : {(soil / "run.json").string(), std::string("--out"), soil.string()})
    soilfe.argv.push_back(a);
  if (g.transfer) {  // reused when a study of the same site, road and receivers made it
    soilfe.argv.push_back("--transfer");
    soilfe.argv.push_back((out / "transfer.tf").string());
  }
  if (run(soilfe) != 0)
    throw CommandFailed(fmt::format("soilfe FAILED (see {}/soilfe.log)", soil.string()));
  for (const StudyCase* c : group) {
    const fs::path into = out / c->name / "soil";
    fs::remove_all(into);
    fs::rename(soil / c->name, into);
    for (const char* f : {"soilfe.log", "run.json"})
      fs::copy_file(soil / f, into / f, fs::copy_options::overwrite_existing);
  }
}

}  // namespace

void study(const StudyOptions& o, const Programs& programs) {
  const int jobs = jobs_of(o.jobs);
  const std::vector<StudyCase> cases = cases_of(o, programs);
  programs.soilfe();  // BUMPWAVE_SOIL_PROCESSES checked before anything is written
  const fs::path out = o.out;
  fs::create_directories(out);
  fmt::print("study: {} scenarios, {} at a time, in {}/\n", cases.size(), jobs, out.string());
  const auto start = std::chrono::steady_clock::now();
  std::vector<const StudyCase*> pending;
  for (const StudyCase& c : cases) {
    if (o.resume && fs::exists(out / c.name / "report.md") &&
        fs::file_size(out / c.name / "report.md") > 0)
      fmt::print("  {}: kept\n", c.name);
    else
      pending.push_back(&c);
  }
  std::cout.flush();
  if (!pending.empty()) {
    std::vector<std::vector<Command>> vehicles, reports;
    for (const StudyCase* c : pending) {
      const std::string log = (out / (c->name + ".log")).string();
      std::ofstream{log};  // a new log for each run of the case
      fs::create_directories(out / c->name / "soil");
      vehicles.push_back(vehicle_stage(c->prediction, programs, out / c->name, log));
      reports.push_back(report_stage(c->prediction, programs, out / c->name, log));
    }
    in_parallel(pending, vehicles, jobs, out, "vehicle");
    const bool by_transfer = o.transfer.value_or(pending.size() >= transfer_pays_from ||
                                                 fs::exists(out / "transfer.tf"));
    const std::vector<SoilGroup> groups = by_transfer
                                              ? std::vector<SoilGroup>{transfer_group(pending, out)}
                                              : soil_groups(pending, out);
    for (std::size_t g = 0; g < groups.size(); ++g)
      soil_group(groups[g], out / fmt::format("soil-{}", g + 1), out, programs);
    in_parallel(pending, reports, jobs, out, "report");
  }
  const auto seconds = [&] {
    return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() -
                                                            start)
        .count();
  };
  write_summary(cases, out, seconds());
  fmt::print("study: wrote {0}/ppv.csv, {0}/summary.md, {0}/ppv_distance.png in {1} s\n",
             out.string(), seconds());
}

}  // namespace bumpwave::driver
