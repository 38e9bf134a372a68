#include "symbolic_model.h"

#include <cmath>

#include "expression_syntax.h"

namespace mbsgen {
namespace {

// Every number GiNaC folded (10^400 is exact for it) must still be a double in the C++.
void check_numbers_finite(const GiNaC::ex& e, const ExpressionText& expression) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::numeric>(*it)) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(*it);
      const double value = n.is_real() ? n.to_double() : 0.0;
      if (!std::isfinite(value))
        throw ModelError(expression.where,
                         "a number in this expression is beyond the range of a double "
                         "(about 1.8e308)");
    }
}

GiNaC::ex parse_with(const GiNaC::symtab& table, const ExpressionText& expression) {
  GiNaC::ex e;
  try {
    GiNaC::parser reader(table, /*strict=*/true);
    e = reader(expression.text);
  } catch (const std::exception& error) {
    // The syntax check ran first, so this is rare; GiNaC gives no column of its own.
    throw ModelError(expression.where, std::string("cannot read expression: ") + error.what());
  }
  check_numbers_finite(e, expression);
  return e;
}

}  // namespace

SymbolicModel::SymbolicModel(const Model& model) : model_(model) {
  table_["t"] = t_;
  table_["pi"] = GiNaC::Pi;
  for (const auto& p : model.parameters) {
    parameters_.emplace_back(p.name);
    table_[p.name] = parameters_.back();
  }
  int free_count = 0;
  coordinates_.reserve(model.coordinates.size());
  for (const auto& c : model.coordinates) {
    CoordinateSymbols s{
        &c, GiNaC::symbol(c.name), GiNaC::symbol(c.name + "_d"), GiNaC::symbol(c.name + "_dd"), -1,
        0};
    if (c.kind == CoordinateKind::free) s.free_index = free_count++;
    coordinates_.push_back(s);
  }
  // Prescribed motions and locked values use only parameters and t, so they can be read
  // before the coordinates enter the table.
  for (auto& s : coordinates_)
    if (s.source->kind != CoordinateKind::free) s.value = parse_with(table_, s.source->value);
  for (const auto& s : coordinates_)
    table_[s.source->name] = s.source->kind == CoordinateKind::locked ? s.value : GiNaC::ex(s.q);
}

std::vector<const CoordinateSymbols*> SymbolicModel::free_coordinates() const {
  std::vector<const CoordinateSymbols*> free;
  for (const auto& s : coordinates_)
    if (s.free_index >= 0) free.push_back(&s);
  return free;
}

GiNaC::ex SymbolicModel::parse(const ExpressionText& expression) const {
  return parse_with(table_, expression);
}

GiNaC::ex SymbolicModel::time_derivative(const GiNaC::ex& e) const {
  GiNaC::ex rate = e.diff(t_);
  for (const auto& s : coordinates_) {
    if (s.source->kind == CoordinateKind::locked) continue;
    rate += e.diff(s.q) * s.qd + e.diff(s.qd) * s.qdd;
  }
  return rate;
}

double evaluate_constant(const ExpressionText& expression) {
  check_expression_syntax(expression, [](const std::string& name) {
    return name == "pi" ? std::string{}
                        : "'" + name + "' cannot appear in a default value (only numbers and pi)";
  });
  GiNaC::symtab table;
  table["pi"] = GiNaC::Pi;
  const GiNaC::ex value = parse_with(table, expression).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(value) || !GiNaC::ex_to<GiNaC::numeric>(value).is_real())
    throw ModelError(expression.where, "default value is not a real number");
  const double number = GiNaC::ex_to<GiNaC::numeric>(value).to_double();
  if (!std::isfinite(number))
    throw ModelError(expression.where,
                     "default value is beyond the range of a double (about 1.8e308)");
  return number;
}

}  // namespace mbsgen
