#pragma once
// Names a model may not give to a parameter, coordinate, body, point or itself, because the
// generated C++ would then not compile or would mean something else: C++ keywords and
// alternative tokens, macros of the C and C++ libraries and Eigen that the generated code
// includes, and the generated code's own identifiers.
#include <string>

namespace mbsgen {

// Empty when `name` is free; else why it is not (to follow "'NAME' ...").
std::string reserved_because(const std::string& name);

}  // namespace mbsgen
