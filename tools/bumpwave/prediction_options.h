#pragma once
// A prediction's options as given, in text (the command line's or a scenario file's), the
// defaults those of tools/predict. Numbers stay text until checked (check.h), so that the
// vehicle solver reads exactly what was given and its load file names the road as written.
#include <nlohmann/json.hpp>
#include <string>

namespace bumpwave::driver {

struct PredictOptions {
  std::string out = "results", vehicle = "fl6", speed = "30", shape = "trapezoid", height = "0.054",
              site = "reference", fmax = "50", radius = "32", duration, distances = "2, 4, 8, 16",
              build_dir, stage = "all", load_json, centre, bump, receivers_x, coarsening,
              domain;    // empty: soilfe's default (a box on a layered site, else a hemisphere)
  std::string scenario;  // the scenario file read first, if any
  // The soil by the ground's transfer functions in this file (soilfe --transfer): reused when
  // they match the run, else computed and kept there (empty: stepped directly).
  std::string transfer;
  // soil.without_features: a second soil run without site.features, for the insertion loss.
  bool without_features = false;
  // The scenario file's own site and receivers in soilfe's format (null: none), and the
  // site's description for the report.
  nlohmann::ordered_json site_json, receivers_json;
  std::string site_text;
};

// One option (its long name without dashes, e.g. "speed") set as the command line gives it,
// in order: --shape and --height replace a --bump given before them, --distances a scenario's
// receivers. False when `name` is not one of predict's options.
bool set_option(PredictOptions& options, const std::string& name, const std::string& value);

// predict's options, in the order of its --help.
struct OptionHelp {
  const char* name;
  const char* value;
  const char* help;
};
extern const OptionHelp predict_option_help[19];

}  // namespace bumpwave::driver
