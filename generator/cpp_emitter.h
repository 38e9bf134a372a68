#pragma once
// Writes a model's generated header and source: tables of names, evaluate() and
// mass_properties(), against the interface in runtime/model_interface.h.
#include <string>

#include "kinematics_derivation.h"
#include "straight_line_code.h"

namespace mbsgen {

struct GeneratedFiles {
  std::string header_name, header;
  std::string source_name, source;
  StraightLineCode kinematics, mass_properties, element_values;  // for statistics
};

GeneratedFiles emit_cpp(const Model& model, const DerivedModel& derived);

}  // namespace mbsgen
