#pragma once
// A prediction's soil run file (docs/soil-run-format.md), built as JSON from the checked
// options and written one section a line, as soilfe reads it; checked in memory by soilfe's
// own validator (soil/setup/run_description.h) before any program runs.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "check.h"

namespace bumpwave::driver {

// `load` the run file's "load" entry ({"file": ...} or {"cases": [...]}); `duration` its
// text; the receivers' line at --receivers-x, else at `placed_middle` (the middle of the road
// as the vehicle solver placed it), else at 3.85 m (the default bump's middle).
nlohmann::ordered_json soil_run(const Prediction& p, const nlohmann::ordered_json& load,
                                const std::string& duration,
                                std::optional<double> placed_middle = {});

// The run file's text: each section on its line, values with ", " and ": " between items.
std::string run_file_text(const nlohmann::ordered_json& run);

// The soil run as a prediction would write it, parsed by soilfe's validator: a bad site,
// receivers or resolution fails here, naming the scenario file and the field. Throws
// std::invalid_argument.
void check_soil_run(const Prediction& p);

// A number's text as a JSON number: "32" stays an integer, "0.3333333333333333" the same
// double.
nlohmann::ordered_json number_json(const std::string& text);

}  // namespace bumpwave::driver
