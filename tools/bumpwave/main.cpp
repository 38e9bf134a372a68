// bumpwave: the prediction driver. One prediction from a scenario file or options (predict),
// its checks alone (check), a sweep of shapes, heights and speeds (study), a population of
// passages (traffic), the report stage on a prediction's folder (report). Bad input exits 2 before
// any program runs, naming the option or the scenario file's field; a failed program 1;
// SIGINT/SIGTERM 130/143, the children told.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <utility>

#include "check.h"
#include "io/interruption.h"
#include "prediction.h"
#include "scenario.h"
#include "study.h"
#include "traffic.h"

namespace {

using namespace bumpwave::driver;

// The options as given, in order (later ones override earlier ones, as in tools/predict).
struct Given {
  std::vector<std::pair<std::string, std::string>> options;
  std::vector<std::string> positional;
};

void add_options(CLI::App* app, Given& given, const std::set<std::string>& names,
                 const char* positional = "SCENARIO.json") {
  for (const OptionHelp& o : predict_option_help)
    if (names.empty() || names.count(o.name))
      app->add_option_function<std::string>(
             std::string("--") + o.name,
             [&given, name = std::string(o.name)](const std::string& v) {
               given.options.emplace_back(name, v);
             },
             o.help)
          ->type_name(o.value)
          ->trigger_on_parse();
  app->add_option("scenario", given.positional,
                  "a scenario file (docs/scenario-format.md), read before the options")
      ->type_name(positional);
  app->allow_extras();
}

// The scenario file (any .json among the positionals; anything else is not an option here).
std::string scenario_of(const CLI::App* app, const Given& given, std::size_t skip = 0) {
  if (!app->remaining().empty())
    throw std::invalid_argument(fmt::format("unknown option {} (see bumpwave {} --help)",
                                            app->remaining().front(), app->get_name()));
  std::string scenario;
  for (std::size_t i = skip; i < given.positional.size(); ++i) {
    if (!given.positional[i].ends_with(".json") || !scenario.empty())
      throw std::invalid_argument(fmt::format("unknown option {} (see bumpwave {} --help)",
                                              given.positional[i], app->get_name()));
    scenario = given.positional[i];
  }
  return scenario;
}

PredictOptions predict_options(const CLI::App* app, const Given& given, std::size_t skip = 0) {
  PredictOptions o;
  if (const std::string scenario = scenario_of(app, given, skip); !scenario.empty())
    read_scenario(o, scenario);
  for (const auto& [name, value] : given.options) set_option(o, name, value);
  return o;
}

// "--speed needs a value" for an option given last without one, as tools/predict said.
std::string parse_message(const CLI::ParseError& e, int argc, char** argv) {
  const std::string last = argv[argc - 1];
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && last.starts_with("--"))
    return fmt::format("{} needs a value (see bumpwave --help)", last);
  return e.what();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bumpwave: ground vibration from a vehicle crossing a bump, vehicle to ground to report "
      "(tools/predict and tools/study run it)"};
  app.set_version_flag("--version", "bumpwave (Bumpwave " BUMPWAVE_VERSION ")");
  app.require_subcommand(1);
  Given given;
  CLI::App* predict = app.add_subcommand(
      "predict",
      "one prediction into OUT: loads.csv, axle loads, soil/ (receivers, PPV, spectra), PNG "
      "plots, report.md; staged and swapped in whole");
  add_options(predict, given, {});
  CLI::App* check = app.add_subcommand(
      "check", "check everything predict would check and write nothing: exit 0, or 2 and why");
  add_options(check, given, {});
  CLI::App* report = app.add_subcommand(
      "report", "the report stage on a prediction's folder DIR: the soil plots and report.md");
  add_options(report, given, {"vehicle", "speed", "shape", "height", "bump", "site", "build-dir"},
              "DIR [SCENARIO.json]");
  StudyOptions study_options;
  CLI::App* study = app.add_subcommand(
      "study",
      "every combination of --shapes, --heights and --speeds: the vehicles in parallel, one soil "
      "model per 8 of them, the reports; OUT/ppv.csv, summary.md, ppv_distance.png");
  std::optional<std::string> shapes, heights, speeds;
  study->add_option("--out", study_options.out, "output folder (default results/study)")
      ->type_name("DIR");
  study->add_option("--shapes", shapes, "bump shapes (default \"trapezoid halfsine\")")
      ->type_name("LIST");
  study->add_option("--heights", heights, "bump heights [m] (default 0.054)")->type_name("LIST");
  study->add_option("--speeds", speeds, "speeds [km/h] (default \"30 60\")")->type_name("LIST");
  study
      ->add_option("--jobs", study_options.jobs,
                   "vehicles and reports at a time (default: the cores)")
      ->type_name("N");
  study->add_flag("--resume", study_options.resume,
                  "keep the scenarios an earlier run of the same study completed");
  study->add_flag_callback(
      "--transfer", [&] { study_options.transfer = true; },
      "sum every scenario from the ground's transfer functions (OUT/transfer.tf, reused; the "
      "default from 5 scenarios on, or when OUT/transfer.tf is there)");
  study->add_flag_callback(
      "--no-transfer", [&] { study_options.transfer = false; },
      "step the soil models, up to 8 scenarios each (the default below 5 scenarios)");
  add_options(study, given,
              {"vehicle", "fmax", "radius", "domain", "duration", "distances", "centre",
               "coarsening-depth", "site", "build-dir"});
  TrafficOptions traffic_options;
  CLI::App* traffic = app.add_subcommand(
      "traffic",
      "a population of passages from SCENARIO.json's \"traffic\" section (docs/traffic-format.md): "
      "the vehicle runs in parallel, one soil model by the ground's transfer functions; "
      "OUT/report.md with PPV percentiles and the dose per day and night");
  traffic->add_option("--out", traffic_options.out, "output folder (default results/traffic)")
      ->type_name("DIR");
  traffic
      ->add_option("--passages", traffic_options.passages,
                   "passages drawn (instead of traffic.passages)")
      ->type_name("N")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
  traffic->add_option("--seed", traffic_options.seed, "the draw's seed (instead of traffic.seed)")
      ->type_name("N");
  traffic->add_option("--jobs", traffic_options.jobs, "vehicle runs at a time (default: the cores)")
      ->type_name("N");
  traffic
      ->add_option("--transfer", traffic_options.transfer,
                   "the ground's transfer functions' file, reused when it matches (default "
                   "OUT/transfer.tf)")
      ->type_name("FILE");
  traffic->add_flag("--draw-only", traffic_options.draw_only,
                    "draw the passages into OUT/passages.csv and stop");
  add_options(
      traffic, given,
      {"fmax", "radius", "domain", "distances", "centre", "coarsening-depth", "site", "build-dir"});
  const char* name = "bumpwave";
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      if (const CLI::App* sub = app.get_subcommands().empty() ? nullptr : app.get_subcommands()[0])
        name = sub->get_name().c_str();
      std::cerr << name << ": " << parse_message(e, argc, argv) << "\n";
      return 2;
    }
    bumpwave::catch_interruptions();
    CLI::App* chosen = app.get_subcommands().front();
    name = chosen->get_name().c_str();
    PredictOptions o;
    std::string build_dir;
    for (const auto& [option, value] : given.options)
      if (option == "build-dir") build_dir = value;
    const Programs programs = Programs::locate(build_dir);
    if (chosen == study) {
      const std::string scenario = scenario_of(study, given);
      if (!scenario.empty()) {
        const StudyAxes axes = read_study_axes(scenario);
        for (auto [axis, from] : {std::pair{&study_options.shapes, &axes.shapes},
                                  {&study_options.heights, &axes.heights},
                                  {&study_options.speeds, &axes.speeds}})
          if (!from->empty()) *axis = *from;
      }
      if (shapes) study_options.shapes = *shapes;
      if (heights) study_options.heights = *heights;
      if (speeds) study_options.speeds = *speeds;
      study_options.base = predict_options(study, given);
      bumpwave::driver::study(study_options, programs);
      return 0;
    }
    if (chosen == traffic) {
      traffic_options.base = predict_options(traffic, given);
      bumpwave::driver::traffic(traffic_options, programs);
      return 0;
    }
    if (chosen == report) {
      if (given.positional.empty())
        throw std::invalid_argument("needs the prediction's folder DIR");
      o = predict_options(report, given, 1);
      o.out = given.positional.front(), o.stage = "report";
    } else {
      o = predict_options(chosen, given);
      if (chosen == check) o.stage = "check";
    }
    const Prediction p = bumpwave::driver::check(o, programs);
    if (o.stage == "check") programs.soilfe();  // its BUMPWAVE_SOIL_PROCESSES too
    bumpwave::driver::predict(p, programs);
    return 0;
  } catch (const Interrupted& e) {
    std::cerr << name << ": interrupted\n";
    return 128 + e.signal;
  } catch (const std::invalid_argument& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 1;
  }
}
