#pragma once
// Checks on a whole parsed model: names (unique, not reserved), parents (known, acyclic) and
// which symbols each kind of expression may use.
#include <string>
#include <vector>

#include "model.h"

namespace mbsgen {

void validate_model(const Model& model);

// What an expression may use, by where it stands.
enum class Allowed { constants, parameters, time_and_parameters, everything };
void check_expression(const Model& model, const ExpressionText& e, Allowed allowed,
                      const std::string& context);

// Force elements, tyres, axles, gravity and speed (element_validation.cpp).
void validate_elements(const Model& model);

// Bodies ordered so that every parent comes before its children (file order otherwise).
std::vector<const Body*> bodies_parent_first(const Model& model);

}  // namespace mbsgen
