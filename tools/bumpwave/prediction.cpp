#include "prediction.h"

#include <fmt/format.h>

#include <iostream>

#include "io/atomic_output_file.h"
#include "io/staged_folder.h"
#include "soil_run_file.h"
#include "vehicle_run.h"

namespace bumpwave::driver {
namespace {

namespace fs = std::filesystem;

// The plots' title: "fl6 at 30 km/h over trapezoid:height=0.054,length=1.7,ramp=0.4, reference
// site" (the road without its position).
std::string title(const Prediction& p) {
  const std::string& road = p.bump;
  const std::size_t at = road.rfind(",at=");
  const std::string site = p.given.scenario.empty()
                               ? p.given.site + " site"
                               : "site of " + fs::path(p.given.scenario).filename().string();
  return fmt::format("{} at {} km/h over {}, {}", p.given.vehicle, p.given.speed,
                     road.substr(0, at), site);
}

// The same soil run without the site's features, on OUT/soil-without (a box as the features'
// run is, the same resolution): the insertion loss's other half.
void soil_without_features(const Prediction& p, const Programs& programs, const fs::path& out,
                           const std::string& duration, std::optional<double> middle) {
  nlohmann::ordered_json run = soil_run(p, {{"file", "../loads.csv"}}, duration, middle);
  run["site"].erase("features");
  run["domain"]["shape"] = "box";
  const fs::path file = out / "soil-without/run.json";
  fs::create_directories(file.parent_path());
  AtomicOutputFile text(file.string());
  text.stream() << run_file_text(run);
  text.commit();
  Command soilfe(programs.soilfe());
  soilfe.name = "soilfe (without the features)";
  for (const std::string& a : {file.string(), std::string("--out"), file.parent_path().string()})
    soilfe.argv.push_back(a);
  soilfe.out = (out / "soil-without/soilfe.log").string(), soilfe.tee = true;
  run_or_fail(soilfe);
}

// soilfe on OUT/soil under OUT/loads.csv, stepping the settled window unless a duration was
// given, its output copied to OUT/soil/soilfe.log.
void soil_stage(const Prediction& p, const Programs& programs, const fs::path& out) {
  const std::string duration =
      p.given.duration.empty() ? settled_window((out / "loads.csv").string()) : p.given.duration;
  const fs::path record = out / "vehicle_record.json";
  const std::optional<double> middle =
      fs::exists(record) ? placed_middle(record.string()) : std::nullopt;
  const fs::path run = out / "soil/run.json";
  AtomicOutputFile file(run.string());
  file.stream() << run_file_text(soil_run(p, {{"file", "../loads.csv"}}, duration, middle));
  file.commit();
  Command soilfe(programs.soilfe());
  soilfe.name = "soilfe";
  for (const std::string& a : {run.string(), std::string("--out"), (out / "soil").string()})
    soilfe.argv.push_back(a);
  if (!p.given.transfer.empty()) {
    soilfe.argv.push_back("--transfer");
    soilfe.argv.push_back(fs::absolute(p.given.transfer).string());
  }
  soilfe.out = (out / "soil/soilfe.log").string(), soilfe.tee = true;
  run_or_fail(soilfe);
  if (p.given.without_features) soil_without_features(p, programs, out, duration, middle);
}

// Its output appended to `log` (empty: to the terminal).
Command logged(std::vector<std::string> argv, const std::string& log) {
  Command c(std::move(argv));
  c.out = log, c.append = true, c.err = log;
  return c;
}

// Its output discarded, its errors appended to `log` (empty: to the terminal).
Command errors_only(std::vector<std::string> argv, const std::string& log) {
  Command c(std::move(argv));
  c.out = "/dev/null", c.err = log;
  return c;
}

void run_all(const std::vector<Command>& commands) {
  for (const Command& c : commands) run_or_fail(c);
}

void run_stages(const Prediction& p, const Programs& programs, const fs::path& out) {
  fs::create_directories(out / "soil");
  const std::string& stage = p.given.stage;
  if (stage == "all" || stage == "vehicle") run_all(vehicle_stage(p, programs, out));
  if (stage == "all" || stage == "soil") soil_stage(p, programs, out);
  if (stage == "all" || stage == "report") run_all(report_stage(p, programs, out));
}

}  // namespace

std::vector<Command> vehicle_stage(const Prediction& p, const Programs& programs,
                                   const fs::path& out, const std::string& log) {
  const auto in = [&](const char* name) { return (out / name).string(); };
  return {
      logged({programs.vehicle_solver(p.given.vehicle), "--speed-kmh", p.given.speed, "--bump",
              p.bump, "--loads", in("loads.csv"), "--pressures", in("pressures.csv"), "--out",
              in("vehicle.csv"), "--quiet", "--record", in("vehicle_record.json")},
             log),
      errors_only({programs.plot("axle-loads"), in("loads.csv"), out.string(), "--build-dir",
                   programs.build.string()},
                  log),
  };
}

std::vector<Command> report_stage(const Prediction& p, const Programs& programs,
                                  const fs::path& out, const std::string& log) {
  const auto in = [&](const char* name) { return (out / name).string(); };
  std::vector<std::string> report = {programs.prediction_report(),
                                     "--loads",
                                     in("loads.csv"),
                                     "--axles",
                                     in("axle_loads.csv"),
                                     "--soil",
                                     in("soil"),
                                     "--site",
                                     p.site_text,
                                     "--out",
                                     in("report.md")};
  if (p.given.without_features) report.insert(report.end(), {"--without", in("soil-without")});
  return {
      errors_only({programs.plot("ground-vibration"), in("soil"), "8", title(p)}, log),
      errors_only({programs.plot("site-section"), in("soil"), title(p), "--build-dir",
                   programs.build.string()},
                  log),
      logged(report, log),
  };
}

void predict(const Prediction& p, const Programs& programs) {
  const std::string& stage = p.given.stage;
  if (stage == "check") return;
  if (stage == "soil-run") {
    const auto load = nlohmann::ordered_json::parse(p.given.load_json, nullptr, false);
    if (!load.is_object())
      throw std::invalid_argument("--load-json must be a JSON object, got '" + p.given.load_json +
                                  "'");
    const std::string duration = p.given.duration.empty() ? "1.5" : p.given.duration;
    std::cout << run_file_text(soil_run(p, load, duration));
    return;
  }
  if (stage != "all") return run_stages(p, programs, p.given.out);
  programs.soilfe();  // BUMPWAVE_SOIL_PROCESSES checked before anything runs
  StagedFolder staged(p.given.out);
  run_stages(p, programs, staged.path());
  staged.commit();
  fmt::print("predict: the complete prediction is in {}/\n", p.given.out);
}

}  // namespace bumpwave::driver
