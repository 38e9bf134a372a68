#pragma once
// Turns a Program into the body of a C++ function: loads of the inputs it uses, then its
// sections, with every subexpression used more than once computed once into a temporary
// (t1, t2, ... in order of first use). Operations are counted as SymPy's count_ops does
// (an n-term sum or product is n-1 operations; negation, division, power and each function
// call are one), before CSE (every statement's expression tree) and after (what is emitted).
#include <string>

#include "program.h"

namespace mbsgen {

struct StraightLineCode {
  std::string text;
  double operations_before_cse = 0;  // may exceed any integer type for large trees
  long operations_after_cse = 0;
  long temporaries = 0;
};

StraightLineCode emit_straight_line_code(const Program& program, const std::string& indent);

// Shortest text that reads back as the same double, always with a '.' or an exponent.
std::string double_literal(double value);

}  // namespace mbsgen
