#include "vehicle_cli.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "integrator.h"
#include "modes.h"
#include "parameter_overrides.h"
#include "statics.h"
#include "time_history_file.h"

namespace bumpwave {
namespace {

struct Options {
  std::vector<std::string> parameter_files, assignments, initial;
  double duration = 5, rate = 1000, rtol = 1e-6, atol = 1e-8;
  long max_steps = 500000;
  std::string out;
  bool statics = false, modes = false, no_settle = false, list_parameters = false, quiet = false;
};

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
  for (std::size_t i = 0; i < modes.size(); ++i)
    fmt::print("{:>4} {:>10.3f} {:>10.3f} {:>8.3f}  {}\n", i + 1, modes[i].frequency_hz,
               modes[i].damped_frequency_hz, modes[i].damping_ratio,
               describe_shape(*model.definition, modes[i].shape));
}

int run(const Options& o, const VehicleDescription& vehicle) {
  Eigen::VectorXd parameters = vehicle.model.default_parameters();
  for (const auto& file : o.parameter_files) apply_parameter_file(vehicle.model, parameters, file);
  for (const auto& a : o.assignments) apply_assignment(vehicle.model, parameters, a);
  const VehicleModel model = build_vehicle(vehicle, parameters);
  if (o.list_parameters) return list_parameters(model), 0;

  Workspace ws(model);
  const int n = model.free_count();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  apply_initial(vehicle.model, o.initial, q, v);
  if (!o.no_settle || o.statics || o.modes) {
    const StaticsResult s = solve_statics(model, ws, 0.0, q);
    q = s.q;
    if (o.statics) return print_statics(model, ws, s), 0;
  }
  if (o.modes) return print_modes(model, modes(linearise(model, ws, 0.0, q))), 0;

  IntegrationOptions options;
  options.duration = o.duration, options.output_rate = o.rate;
  options.relative_tolerance = o.rtol, options.absolute_tolerance = o.atol;
  options.progress = !o.quiet;
  options.max_steps = o.max_steps;
  std::unique_ptr<TimeHistoryFile> file;
  if (!o.out.empty()) file = std::make_unique<TimeHistoryFile>(o.out, model);
  const IntegrationStatistics stats =
      integrate(model, ws, q, v, options, [&](double t, auto&, auto&, auto&, const Workspace& w) {
        if (file) file->write(t, w);
      });
  if (file) file->commit();
  if (!o.quiet)
    std::cerr << fmt::format(
        "{}: {:.3f} s simulated in {:.3f} s: {} steps, {} residual evaluations, {} Jacobians, "
        "{} Newton iterations, {} error test failures\n",
        vehicle.model.name, o.duration, stats.wall_seconds, stats.steps, stats.residual_evaluations,
        stats.jacobian_evaluations, stats.nonlinear_iterations, stats.error_test_failures);
  return 0;
}

}  // namespace

int run_vehicle_cli(int argc, char** argv, const VehicleDescription& vehicle) {
  const std::string program = std::filesystem::path(argv[0]).filename().string();
  Options o;
  CLI::App app{fmt::format("{}: vehicle solver for model {} ({})", program, vehicle.model.name,
                           vehicle.model.description)};
  app.add_option("--param", o.parameter_files, "parameter file of name = value lines (repeatable)");
  app.add_option("--set", o.assignments, "override one parameter: name=value (repeatable)");
  app.add_option("--init", o.initial, "initial free coordinate or rate: name=value, name_d=value");
  app.add_option("--duration", o.duration, "simulated time [s]")->check(CLI::PositiveNumber);
  app.add_option("--rate", o.rate, "output rate [Hz]")->check(CLI::PositiveNumber);
  app.add_option("--out", o.out,
                 "time history CSV: t, coordinates with rates and accelerations, element forces");
  app.add_option("--rtol", o.rtol, "relative tolerance of the integrator")
      ->check(CLI::PositiveNumber);
  app.add_option("--atol", o.atol, "absolute tolerance of the integrator")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-steps", o.max_steps, "integrator steps allowed before giving up")
      ->check(CLI::PositiveNumber);
  app.add_flag("--statics", o.statics,
               "print the static equilibrium and element forces, then stop");
  app.add_flag("--modes", o.modes,
               "print natural frequencies, damping and mode shapes about equilibrium");
  app.add_flag("--no-settle", o.no_settle, "start from --init values, not from static equilibrium");
  app.add_flag("--list-parameters", o.list_parameters, "print parameters with values and units");
  app.add_flag("--quiet", o.quiet, "no progress line or statistics");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o, vehicle);
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bumpwave
