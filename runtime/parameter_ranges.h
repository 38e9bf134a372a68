#pragma once
// A vehicle's physical limits on its parameters, checked before anything is built: each
// refusal names the parameter, its value and unit, and the valid range.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model_interface.h"

namespace bumpwave {

enum class Range { positive, non_negative };

struct ParameterRange {
  std::string name;
  Range range;
  std::string why;  // what it is, for the message ("a suspension stiffness")
};

// Throws std::invalid_argument for the first parameter outside its range (or unknown).
void check_parameter_ranges(const ModelDefinition& model, const Eigen::VectorXd& parameters,
                            const std::vector<ParameterRange>& ranges);

}  // namespace bumpwave
