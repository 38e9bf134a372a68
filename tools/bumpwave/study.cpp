#include "study.h"

#include <fmt/format.h>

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

// One soil model for a group of cases: each a load case, its outputs moved into the case's
// folder with the run file and soilfe's log.
void soil_group(const std::vector<const StudyCase*>& group, const fs::path& soil,
                const fs::path& out, const Programs& programs) {
  fs::create_directories(soil);
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const StudyCase* c : group)
    cases.push_back({{"name", c->name}, {"file", "../" + c->name + "/loads.csv"}});
  const Prediction& p = group.front()->prediction;
  const std::string duration = p.given.duration.empty() ? "1.5" : p.given.duration;
  AtomicOutputFile run_file((soil / "run.json").string());
  run_file.stream() << run_file_text(soil_run(p, {{"cases", cases}}, duration));
  run_file.commit();
  fmt::print("  soil model for {} scenarios ({}/soilfe.log)\n", group.size(), soil.string());
  std::cout.flush();
  Command soilfe(programs.soilfe());
  soilfe.out = (soil / "soilfe.log").string();
  for (const std::string& a : {(soil / "run.json").string(), std::string("--out"), soil.string()})
    soilfe.argv.push_back(a);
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
  const std::string jobs_text = o.jobs.empty() ? std::to_string(cores()) : o.jobs;
  if (!std::regex_match(jobs_text, std::regex("[1-9][0-9]*")))
    throw std::invalid_argument("--jobs must be a whole number from 1, got '" + jobs_text + "'");
  const int jobs = std::stoi(jobs_text);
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
    for (std::size_t g = 0; g < pending.size(); g += cases_per_soil_model) {
      const auto first = pending.begin() + static_cast<std::ptrdiff_t>(g);
      const std::vector<const StudyCase*> group(
          first,
          first + static_cast<std::ptrdiff_t>(std::min(cases_per_soil_model, pending.size() - g)));
      soil_group(group, out / fmt::format("soil-{}", g / cases_per_soil_model + 1), out, programs);
    }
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
