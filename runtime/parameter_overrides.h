#pragma once
// Parameter values from files and the command line, over the model's defaults. Every
// problem names its source: the file and line, or the --set argument.
#include <string>

#include "model_interface.h"

namespace bumpwave {

// Index of a parameter by name; throws std::invalid_argument naming `context` if unknown.
int parameter_index(const ModelDefinition& model, const std::string& name,
                    const std::string& context);

// "name=value" (from --set).
void apply_assignment(const ModelDefinition& model, Eigen::VectorXd& parameters,
                      const std::string& assignment);

// A file of "name = value" lines; '#' starts a comment.
void apply_parameter_file(const ModelDefinition& model, Eigen::VectorXd& parameters,
                          const std::string& path);

// A finite number, all of `text`; throws std::invalid_argument naming `context` otherwise.
double parse_number(const std::string& text, const std::string& context);

}  // namespace bumpwave
