// The statements of the force elements and tyres: `force` and `tyre` open a block of fields
// (`stiffness k`, `force_deflection (0, 0), (0.05, 2e3)`, `track left`, ...), and `axle` groups
// tyres. Which fields an element takes is checked later (element_validation.cpp).
#include <cctype>

#include "model_statements.h"

namespace mbsgen {
namespace {

// A table row `(x, y)`: two expressions with their own locations.
std::pair<ExpressionText, ExpressionText> table_row(const ExpressionText& item) {
  const std::string& t = item.text;
  if (t.size() < 2 || t.front() != '(' || t.back() != ')')
    throw ModelError(item.where, "expected a table row (x, y)");
  int depth = 0;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    depth += (t[i] == '(') - (t[i] == ')');
    if (t[i] == ',' && depth == 0) {
      auto trimmed = [&](std::size_t from, std::size_t to) {
        while (from < to && std::isspace(static_cast<unsigned char>(t[from]))) ++from;
        while (to > from && std::isspace(static_cast<unsigned char>(t[to - 1]))) --to;
        if (from == to) throw ModelError(shifted(item.where, from), "empty value in a table row");
        return ExpressionText{t.substr(from, to - from), shifted(item.where, from)};
      };
      return {trimmed(1, i), trimmed(i + 1, t.size() - 1)};
    }
  }
  throw ModelError(item.where, "a table row takes two values (x, y)");
}

// Fields whose value is a word rather than expressions.
bool word_field(const std::string& field, LineCursor& line) {
  if (field == "track" || field == "model") return true;
  if (field != "preload") return false;
  return line.rest_is("static");
}

Field parse_field(const std::string& name, const SourceLocation& where, LineCursor& line) {
  Field f{name, {}, {}, where};
  if (line.at_end()) line.fail("expected a value for '" + name + "'");
  if (word_field(name, line)) {
    f.word = line.identifier("a word for '" + name + "'");
    if (!line.at_end()) line.fail("unexpected text after '" + f.word + "'");
    return f;
  }
  const std::vector<ExpressionText> items = line.list();
  if (name == "force_deflection" || name == "force_velocity") {
    for (const auto& item : items) {
      auto [x, y] = table_row(item);
      f.values.push_back(std::move(x));
      f.values.push_back(std::move(y));
    }
  } else {
    f.values = items;
  }
  return f;
}

}  // namespace

ForceDeclaration parse_force_start(LineCursor& line) {
  ForceDeclaration f;
  f.description = line.take_trailing_string();
  f.where = line.here();
  f.name = line.identifier("a force element's name");
  f.law_where = line.here();
  f.law = line.identifier("the force law (spring_damper or bump_stop)");
  if (f.law != "spring_damper" && f.law != "bump_stop")
    throw ModelError(f.law_where,
                     "unknown force law '" + f.law + "' (expected spring_damper or bump_stop)");
  f.from_where = line.here();
  f.from = line.identifier("the first frame (a point or a body)");
  f.to_where = line.here();
  f.to = line.identifier("the second frame (a point or a body)");
  if (!line.at_end()) {
    const SourceLocation along_at = line.here();
    if (line.identifier("'along'") != "along")
      throw ModelError(along_at, "expected 'along AXIS' or the end of the line");
    f.axis_where = line.here();
    const bool minus = line.accept('-');
    f.axis = line.identifier("an axis (x, y, z, -x, -y, -z)");
    if (minus) f.axis.insert(f.axis.begin(), '-');
    if (f.axis != "x" && f.axis != "y" && f.axis != "z" && f.axis != "-x" && f.axis != "-y" &&
        f.axis != "-z")
      throw ModelError(f.axis_where, "unknown axis '" + f.axis +
                                         "' (expected x, y, z, -x, -y or -z of the first "
                                         "frame's body)");
    if (!line.at_end()) line.fail("unexpected text after the axis");
  }
  return f;
}

TyreDeclaration parse_tyre_start(LineCursor& line) {
  TyreDeclaration t;
  t.description = line.take_trailing_string();
  t.where = line.here();
  t.name = line.identifier("a tyre's name");
  const SourceLocation at = line.here();
  if (line.identifier("'at'") != "at")
    throw ModelError(at, "expected 'at' (tyre NAME at WHEEL_CENTRE)");
  t.at_where = line.here();
  t.at = line.identifier("the wheel centre (a point or a body)");
  if (!line.at_end()) line.fail("unexpected text after the wheel centre");
  return t;
}

AxleDeclaration parse_axle(LineCursor& line) {
  AxleDeclaration a;
  a.description = line.take_trailing_string();
  a.where = line.here();
  a.name = line.identifier("an axle's name");
  while (!line.at_end()) {
    a.tyre_where.push_back(line.here());
    a.tyres.push_back(line.identifier("a tyre's name"));
  }
  if (a.tyres.empty()) line.fail("expected the axle's tyres (axle NAME TYRE...)");
  return a;
}

void parse_element_field(std::vector<Field>& fields, const std::string& keyword,
                         const SourceLocation& where, LineCursor& line) {
  if (const Field* first = find_field(fields, keyword))
    throw ModelError(where, "second '" + keyword + "' (first at line " +
                                std::to_string(first->where.line) + ")");
  fields.push_back(parse_field(keyword, where, line));
}

}  // namespace mbsgen
