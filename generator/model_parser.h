#pragma once
// Reads a model file (format: docs/model-format.md) into a Model, checking names, parents
// and expression syntax. Every problem is a ModelError at its file, line and column.
#include <string>

#include "model.h"

namespace mbsgen {

Model parse_model(const std::string& text, const std::string& file_name);
Model parse_model_file(const std::string& path);

}  // namespace mbsgen
