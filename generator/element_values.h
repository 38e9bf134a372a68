#pragma once
// The numbers behind the model's force elements, tyres and gravity, laid out as one vector
// that the generated function element_values(param) fills: each slot one expression of
// parameters, in a fixed order (forces, then tyres, each field in file order, then gravity, then
// each requirement's left - (right)), so that the generated tables can point into it.
#include <string>
#include <vector>

#include "model.h"

namespace mbsgen {

struct ValueSlot {
  std::string owner, field;  // "front_suspension", "stiffness"
  ExpressionText expression;
};

struct ValueLayout {
  std::vector<ValueSlot> slots;
  // Index of the first slot of (owner, field), -1 when the field is absent.
  int first(const std::string& owner, const std::string& field) const;
  int count(const std::string& owner, const std::string& field) const;
};

ValueLayout value_layout(const Model& model);

}  // namespace mbsgen
