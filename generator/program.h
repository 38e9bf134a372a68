#pragma once
// What the derivation hands to the C++ emitter: straight-line code as ordered sections of
// assignments whose right-hand sides are GiNaC expressions.
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace mbsgen {

struct Statement {
  std::string target;  // "chassis.p(2)" or, for a local, its name
  GiNaC::ex value;
  bool declares_local = false;  // emitted as `const double target = value;`
};

struct Section {
  std::vector<std::string> comment;  // lines, without the leading "//"
  std::vector<std::string> prelude;  // verbatim C++ lines, e.g. a reference declaration
  std::vector<Statement> statements;
};

// A value the function reads from its arguments, emitted only where the code uses it.
struct Input {
  std::string name;     // symbol name as it appears in expressions
  std::string source;   // C++ expression, e.g. "param[3]"
  std::string comment;  // e.g. "[kg] chassis mass"
};

struct Program {
  std::vector<Input> inputs;
  std::vector<Section> sections;
};

}  // namespace mbsgen
