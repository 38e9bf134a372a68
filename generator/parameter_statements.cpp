// The statements about parameters: `param` declares one with its default value, unit and
// description; `require` states a condition on parameter values that every run must meet.
#include <cctype>

#include "model_statements.h"
#include "symbolic_model.h"

namespace mbsgen {

Parameter parse_parameter(LineCursor& line) {
  Parameter p;
  p.description = line.take_trailing_string();
  p.unit = line.take_trailing_unit();
  p.where = line.here();
  p.name = line.identifier("a parameter name");
  line.expect('=', "after the parameter name (param NAME = VALUE [unit] \"description\")");
  const ExpressionText value = line.rest("the parameter's default value");
  p.default_value = evaluate_constant(value);
  return p;
}

Requirement parse_requirement(const SourceLocation& where, LineCursor& line) {
  Requirement r;
  r.where = where;
  r.why = line.take_trailing_string();
  const ExpressionText all = line.rest("a condition on parameters, e.g. x_r < 0");
  // The comparison is the first <, >, <=, >= or != outside parentheses.
  int depth = 0;
  for (std::size_t i = 0; i < all.text.size(); ++i) {
    const char c = all.text[i];
    depth += (c == '(') - (c == ')');
    if (depth != 0 || (c != '<' && c != '>' && c != '!')) continue;
    const bool two = i + 1 < all.text.size() && all.text[i + 1] == '=';
    if (c == '!' && !two) break;
    r.comparison = all.text.substr(i, two ? 2 : 1);
    auto part = [&](std::size_t from, std::size_t to) {
      while (from < to && std::isspace(static_cast<unsigned char>(all.text[from]))) ++from;
      while (to > from && std::isspace(static_cast<unsigned char>(all.text[to - 1]))) --to;
      if (from == to) throw ModelError(shifted(all.where, i), "a comparison needs two sides");
      return ExpressionText{all.text.substr(from, to - from), shifted(all.where, from)};
    };
    r.left = part(0, i);
    r.right = part(i + r.comparison.size(), all.text.size());
    r.text = all.text;
    return r;
  }
  throw ModelError(all.where, "expected a comparison (>, >=, <, <= or !=)");
}

}  // namespace mbsgen
