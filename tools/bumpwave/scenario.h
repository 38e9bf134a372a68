#pragma once
// Scenario files (docs/scenario-format.md): one prediction in one JSON file, read into the
// options it gives (the command line's options after it override them). Every field is checked
// by name with the validator soilfe's run files use (io/json_object.h); each problem names the
// file and the field, e.g. "my.json: soil.fmax: must be a number, got \"high\"".
#include <string>

#include "prediction_options.h"

namespace bumpwave::driver {

// Throws std::invalid_argument naming the file and the field.
void read_scenario(PredictOptions& options, const std::string& file);

// A scenario's "study" axes, each as a space-separated list (empty when not given).
struct StudyAxes {
  std::string shapes, heights, speeds;
};
StudyAxes read_study_axes(const std::string& file);

}  // namespace bumpwave::driver
