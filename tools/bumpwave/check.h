#pragma once
// A prediction's options checked before any program runs, each against its valid range with
// the option (or the scenario file's field) named: exit 2 and nothing written on bad input.
// The site, the receivers and the soil resolution are checked by soilfe's own validators, on
// the soil run file built in memory (soil_run_file.h).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "prediction_options.h"
#include "programs.h"

namespace bumpwave::driver {

struct Prediction {
  PredictOptions given;  // the texts, as the programs receive them
  std::string bump;      // the road, in the vehicle solvers' --bump syntax
  nlohmann::ordered_json site;
  std::string site_text;               // for the report
  std::vector<std::string> distances;  // the receivers' line's, unless given.receivers_json
};

// Throws std::invalid_argument with the message tools/predict gave.
Prediction check(const PredictOptions& options, const Programs& programs);

}  // namespace bumpwave::driver
