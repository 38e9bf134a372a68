#pragma once
// Checks on a whole parsed model: names (unique, not reserved), parents (known, acyclic) and
// which symbols each kind of expression may use.
#include <vector>

#include "model.h"

namespace mbsgen {

void validate_model(const Model& model);

// Bodies ordered so that every parent comes before its children (file order otherwise).
std::vector<const Body*> bodies_parent_first(const Model& model);

}  // namespace mbsgen
