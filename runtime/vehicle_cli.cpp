#include "vehicle_cli.h"

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "contact_load_file.h"
#include "equations_of_motion.h"
#include "integrator.h"
#include "io/output_paths.h"
#include "modes.h"
#include "parameter_overrides.h"
#include "run_plan.h"
#include "statics.h"
#include "time_history_file.h"

namespace bumpwave {
namespace {

struct Options {
  std::vector<std::string> parameter_files, assignments, initial;
  double duration = 5, rate = 1000, rtol = 1e-5, atol = 1e-8;
  long max_steps = 500000;
  std::string out, loads, pressures, record, bump, bump_left, bump_right, tyre;
  double speed_kmh = 0;
  bool speed_given = false, duration_given = false;
  std::vector<std::string> given_empty;  // options given with an empty value
  bool statics = false, modes = false, no_settle = false, list_parameters = false, quiet = false;
};

constexpr double max_speed_kmh = 250;
constexpr double max_output_rows = 5e6;  // about 0.5 GB of load file for a two-axle vehicle

// Output files must differ from each other and from the inputs, and their folders exist and be
// writable: checked before any work, so that a failure never leaves a half-written file.
void check_outputs(const Options& o) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> outputs;  // option, path
  for (const auto& [option, path] : {std::pair{"--out", o.out},
                                     {"--loads", o.loads},
                                     {"--pressures", o.pressures},
                                     {"--record", o.record}})
    if (!path.empty()) outputs.emplace_back(option, path);
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code e;
    return fs::weakly_canonical(a, e) == fs::weakly_canonical(b, e);
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (same(outputs[i].second, outputs[j].second))
        throw std::invalid_argument(fmt::format("{} and {} name the same file {}", outputs[i].first,
                                                outputs[j].first, outputs[i].second));
    for (const auto& input : o.parameter_files)
      if (same(outputs[i].second, input))
        throw std::invalid_argument(fmt::format("{} {} would overwrite the parameter file",
                                                outputs[i].first, outputs[i].second));
    check_output_file(outputs[i].first, outputs[i].second);
  }
}

void list_parameters(const VehicleModel& model) {
  for (std::size_t i = 0; i < model.definition->parameters.size(); ++i) {
    const auto& p = model.definition->parameters[i];
    fmt::print("{:<10} = {:<12.6g} [{}] {}\n", p.name,
               model.parameters[static_cast<Eigen::Index>(i)], p.unit, p.description);
  }
}

// --init name=value for free coordinates, name_d=value for their rates.
void apply_initial(const ModelDefinition& def, const std::vector<std::string>& assignments,
                   Eigen::VectorXd& q, Eigen::VectorXd& v) {
  for (const auto& a : assignments) {
    const auto equals = a.find('=');
    const std::string name = a.substr(0, equals);
    bool found = false;
    for (const auto& c : def.coordinates) {
      if (c.free_index < 0) continue;
      const std::string coordinate(c.name);
      if (name == coordinate || name == coordinate + "_d") {
        const double value =
            parse_number(equals == std::string::npos ? "" : a.substr(equals + 1), "--init " + a);
        (name == coordinate ? q : v)[c.free_index] = value;
        found = true;
      }
    }
    if (!found)
      throw std::invalid_argument(fmt::format("--init {}: no free coordinate '{}'", a, name));
  }
}

void print_statics(const VehicleModel& model, const Workspace& ws, const StaticsResult& s) {
  fmt::print("static equilibrium ({} Newton iterations, |f| = {:.2e})\n", s.iterations,
             s.residual_norm);
  for (const auto& c : model.definition->coordinates)
    if (c.free_index >= 0) fmt::print("  {:<12} {:+.6e}\n", c.name, s.q[c.free_index]);
  fmt::print("element forces (compression or load positive) [N]\n");
  for (std::size_t e = 0; e < model.elements.size(); ++e)
    fmt::print("  {:<24} {:12.1f}\n", model.elements[e]->name(), ws.outputs[e].force);
}

void print_modes(const VehicleModel& model, const std::vector<Mode>& modes) {
  fmt::print("{:>4} {:>10} {:>10} {:>8}  shape\n", "mode", "f [Hz]", "fd [Hz]", "zeta");
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const std::string shape = describe_shape(*model.definition, modes[i].shape);
    // A coordinate nothing holds (a wheel's free spin) has no frequency and no damping ratio.
    if (modes[i].frequency_hz < 1e-6)
      fmt::print("{:>4} {:>10} {:>10} {:>8}  {} (free: no stiffness)\n", i + 1, "0", "-", "-",
                 shape);
    else
      fmt::print("{:>4} {:>10.3f} {:>10.3f} {:>8.3f}  {}\n", i + 1, modes[i].frequency_hz,
                 modes[i].damped_frequency_hz, modes[i].damping_ratio, shape);
  }
}

// fromm or point: the one chosen, or the one every tyre declares ("mixed" otherwise).
std::string tyre_model_text(const ModelDefinition& def, const std::string& chosen) {
  if (!chosen.empty()) return chosen;
  std::string text;
  for (const auto& t : def.tyres) {
    const std::string kind = t.model == TyreModel::fromm ? "fromm" : "point";
    text = text.empty() || text == kind ? kind : "mixed";
  }
  return text.empty() ? "none" : text;
}

// "front = front_left_tyre front_right_tyre; rear = ...": the model's axles and their tyres.
std::string axles_text(const ModelDefinition& def) {
  std::string text;
  for (std::size_t a = 0; a < def.axles.size(); ++a) {
    text += fmt::format("{}{} =", a == 0 ? "" : "; ", def.axles[a].name);
    for (const auto& t : def.tyres)
      if (t.axle == static_cast<int>(a)) text += fmt::format(" {}", t.name);
  }
  return text;
}

LoadFileHeader header_of(const VehicleModel& model, const Options& o, const PlacedRoads& roads,
                         double speed) {
  LoadFileHeader h;
  const ModelDefinition& def = *model.definition;
  h.lines.push_back(fmt::format("model: {} ({})", def.name, def.description));
  std::string changed;
  for (std::size_t i = 0; i < def.parameters.size(); ++i) {
    const double value = model.parameters[static_cast<Eigen::Index>(i)];
    if (value != def.parameters[i].default_value)
      changed += fmt::format("{}{} = {:.6g} {}", changed.empty() ? "" : ", ",
                             def.parameters[i].name, value, def.parameters[i].unit);
  }
  h.lines.push_back("parameters changed from defaults: " +
                    (changed.empty() ? std::string("none") : changed));
  h.lines.push_back(fmt::format("speed: {:.6g} m/s ({:.6g} km/h)", speed, speed * 3.6));
  h.lines.push_back(fmt::format("road, left track: {}", roads.left.text));
  h.lines.push_back(fmt::format("road, right track: {}", roads.right.text));
  if (roads.start() < roads.end())
    h.lines.push_back(
        fmt::format("road placed: s = {:.4f} to {:.4f} m", roads.start(), roads.end()));
  h.lines.push_back(fmt::format("tyre model: {}", tyre_model_text(def, o.tyre)));
  if (!def.axles.empty()) h.lines.push_back("axles: " + axles_text(def));
  h.lines.push_back(fmt::format("output rate: {:.6g} Hz", o.rate));
  return h;
}

// Parameters, speed and tyre model from the options.
VehicleSetup setup_from(const Options& o, const ModelDefinition& def) {
  VehicleSetup setup;
  setup.parameters = def.default_parameters();
  for (const auto& file : o.parameter_files) apply_parameter_file(def, setup.parameters, file);
  for (const auto& a : o.assignments) apply_assignment(def, setup.parameters, a);
  if (o.speed_given) {
    const int v0 = def.speed_parameter;
    if (v0 < 0)
      throw std::invalid_argument(
          "--speed-kmh: this vehicle declares no forward speed (speed PARAMETER in its model)");
    if (!(o.speed_kmh > 0 && o.speed_kmh <= max_speed_kmh))
      throw std::invalid_argument(
          fmt::format("--speed-kmh: must lie in (0, {}] km/h, got {}", max_speed_kmh, o.speed_kmh));
    setup.parameters[v0] = o.speed_kmh / 3.6;
  }
  if (!o.tyre.empty() && o.tyre != "fromm" && o.tyre != "point")
    throw std::invalid_argument(fmt::format("--tyre {}: expected fromm or point", o.tyre));
  if (!o.tyre.empty()) setup.tyre = o.tyre == "point" ? TyreModel::point_contact : TyreModel::fromm;
  return setup;
}

// The run's record (--record): what the driver and the report read of the run, instead of
// the load file's comments (docs/load-format.md).
nlohmann::json record_of(const std::string& program, const RunPlan& plan, const Options& o) {
  nlohmann::json road = {{"left", plan.roads.left.text}, {"right", plan.roads.right.text}};
  if (plan.roads.start() < plan.roads.end())
    road["placed_from_m"] = plan.roads.start(), road["placed_to_m"] = plan.roads.end();
  return {{"program", program},
          {"version", BUMPWAVE_VERSION},
          {"vehicle", plan.model.definition->name},
          {"speed_m_s", plan.speed},
          {"duration_s", plan.duration},
          {"rate_hz", o.rate},
          {"tyre_model", tyre_model_text(*plan.model.definition, o.tyre)},
          {"road", road},
          {"outputs", {{"history", o.out}, {"loads", o.loads}, {"pressures", o.pressures}}}};
}

void simulate(const Options& o, const VehicleModel& model, Workspace& ws, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, double duration, const LoadFileHeader& header,
              nlohmann::json record) {
  IntegrationOptions options;
  options.duration = duration, options.output_rate = o.rate;
  options.relative_tolerance = o.rtol, options.absolute_tolerance = o.atol;
  options.progress = !o.quiet;
  options.max_steps = o.max_steps;
  if (!o.pressures.empty() && o.loads.empty())
    throw std::invalid_argument("--pressures goes with --loads");
  const double rows = duration * o.rate;
  if ((!o.out.empty() || !o.loads.empty()) && !(rows <= max_output_rows))
    throw std::invalid_argument(fmt::format(
        "{:.3g} s at --rate {:.6g} Hz would write {:.3g} rows per file (the limit is {:.0e}): "
        "shorten the run (--duration, the bump's position, the speed) or lower --rate",
        duration, o.rate, rows, max_output_rows));
  std::unique_ptr<TimeHistoryFile> history;
  std::unique_ptr<ContactLoadFile> loads;
  if (!o.out.empty()) history = std::make_unique<TimeHistoryFile>(o.out, model);
  if (!o.loads.empty())
    loads = std::make_unique<ContactLoadFile>(o.loads, o.pressures, model, header);
  const IntegrationStatistics stats =
      integrate(model, ws, q, v, options, [&](double t, auto&, auto&, auto&, const Workspace& w) {
        if (history) history->write(t, w);
        if (loads) loads->write(t, w);
      });
  std::optional<AtomicOutputFile> record_file;
  if (!o.record.empty()) {
    record["integration"] = {{"steps", stats.steps},
                             {"residual_evaluations", stats.residual_evaluations},
                             {"wall_seconds", stats.wall_seconds}};
    record_file.emplace(o.record);
    record_file->stream() << record.dump(2) << "\n";
  }
  // All outputs as one unit: none replaced unless every one is complete.
  std::vector<AtomicOutputFile*> outputs;
  if (record_file) outputs.push_back(&*record_file);
  if (history) outputs.push_back(&history->file());
  if (loads)
    for (AtomicOutputFile* f : loads->files()) outputs.push_back(f);
  commit_together(outputs);
  if (!o.quiet)
    std::cerr << fmt::format(
        "{}: {:.3f} s simulated in {:.3f} s: {} steps, {} residual evaluations, {} Jacobians, "
        "{} Newton iterations, {} error test failures\n",
        model.definition->name, duration, stats.wall_seconds, stats.steps,
        stats.residual_evaluations, stats.jacobian_evaluations, stats.nonlinear_iterations,
        stats.error_test_failures);
}

int run(const std::string& program, const Options& o, const VehicleDescription& vehicle) {
  for (const std::string& option : o.given_empty)
    throw std::invalid_argument(option +
                                ": empty value (a road is e.g. trapezoid:height=0.054,...)");
  check_outputs(o);
  const ModelDefinition& def = vehicle.model;
  RunRequest request;
  request.setup = setup_from(o, def);
  if (o.list_parameters) return list_parameters(build_vehicle(vehicle, request.setup)), 0;
  request.roads = {o.bump, o.bump_left, o.bump_right};
  if (o.duration_given) request.duration = o.duration;
  request.settle = !o.no_settle || o.statics || o.modes;
  const int n = def.free_count();
  request.q = Eigen::VectorXd::Zero(n), request.v = Eigen::VectorXd::Zero(n);
  apply_initial(def, o.initial, request.q, request.v);
  RunPlan plan = plan_run(vehicle, std::move(request));
  Workspace ws(plan.model);
  if (o.statics) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd f(n);
    residual(plan.model, ws, 0.0, plan.q, zero, zero, f);  // element forces at the start
    return print_statics(plan.model, ws, *plan.statics), 0;
  }
  if (o.modes) return print_modes(plan.model, modes(linearise(plan.model, ws, 0.0, plan.q))), 0;
  simulate(o, plan.model, ws, plan.q, plan.v, plan.duration,
           header_of(plan.model, o, plan.roads, plan.speed), record_of(program, plan, o));
  return 0;
}

}  // namespace

int run_vehicle_cli(int argc, char** argv, const VehicleDescription& vehicle) {
  const std::string program = std::filesystem::path(argv[0]).filename().string();
  Options o;
  CLI::App app{fmt::format("{}: vehicle solver for model {} ({})", program, vehicle.model.name,
                           vehicle.model.description)};
  app.set_version_flag("--version", program + " (Bumpwave " BUMPWAVE_VERSION ")");
  app.add_option("--param", o.parameter_files, "parameter file of name = value lines (repeatable)");
  app.add_option("--set", o.assignments, "override one parameter: name=value (repeatable)");
  app.add_option("--init", o.initial, "initial free coordinate or rate: name=value, name_d=value");
  app.add_option("--duration", o.duration,
                 "simulated time [s] (default 5, or with --bump: until the rear tyres have "
                 "crossed, plus 2 s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--speed-kmh", o.speed_kmh, "forward speed [km/h] (sets parameter v0)");
  app.add_option(
      "--bump", o.bump,
      "road profile under both tracks, e.g. trapezoid:height=0.054,length=1.7,ramp=0.4 "
      "(kinds: trapezoid, halfsine, arc, step, cleat, profile, iso8608, flat; join with +)");
  app.add_option("--bump-left", o.bump_left, "road profile under the left track only");
  app.add_option("--bump-right", o.bump_right, "road profile under the right track only");
  app.add_option("--tyre", o.tyre,
                 "tyre model of every tyre: fromm or point (default: as the model declares)");
  app.add_option("--loads", o.loads, "load file for soilfe (docs/load-format.md)");
  app.add_option("--pressures", o.pressures, "companion file: contact pressure along each patch");
  app.add_option("--record", o.record,
                 "the run's record (JSON): vehicle, speed, roads and where they were placed");
  app.add_option("--rate", o.rate, "output rate [Hz]")->check(CLI::PositiveNumber);
  app.add_option("--out", o.out,
                 "time history CSV: t, coordinates with rates and accelerations, element forces");
  app.add_option("--rtol", o.rtol, "relative tolerance of the integrator")
      ->check(CLI::PositiveNumber);
  app.add_option("--atol", o.atol, "absolute tolerance of the integrator")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-steps", o.max_steps,
                 "integrator steps allowed over the whole run before giving up")
      ->check(CLI::PositiveNumber);
  app.add_flag("--statics", o.statics,
               "print the static equilibrium and element forces, then stop");
  app.add_flag("--modes", o.modes,
               "print natural frequencies, damping and mode shapes about equilibrium");
  app.add_flag("--no-settle", o.no_settle, "start from --init values, not from static equilibrium");
  app.add_flag("--list-parameters", o.list_parameters, "print parameters with values and units");
  app.add_flag("--quiet", o.quiet, "no progress line or statistics");
  CLI11_PARSE(app, argc, argv);
  o.duration_given = app.count("--duration") > 0;
  o.speed_given = app.count("--speed-kmh") > 0;
  for (const auto& [option, value] : {std::pair<std::string, const std::string&>{"--bump", o.bump},
                                      {"--bump-left", o.bump_left},
                                      {"--bump-right", o.bump_right},
                                      {"--out", o.out},
                                      {"--loads", o.loads},
                                      {"--pressures", o.pressures},
                                      {"--record", o.record}})
    if (app.count(option) > 0 && value.empty()) o.given_empty.push_back(option);
  try {
    return run(program, o, vehicle);
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bumpwave
