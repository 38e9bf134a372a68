#include "model_validation.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "expression_syntax.h"
#include "reserved_names.h"

namespace mbsgen {
namespace {

class NameTable {
 public:
  void add(const std::string& name, const std::string& what, const SourceLocation& where) {
    if (const std::string why = reserved_because(name); !why.empty())
      throw ModelError(where, "'" + name + "' cannot name a " + what + ": it " + why);
    auto [it, fresh] = seen_.emplace(name, Entry{what, where});
    if (!fresh)
      throw ModelError(where, "duplicate name '" + name + "': already a " + it->second.what +
                                  " at line " + std::to_string(it->second.where.line));
  }

 private:
  struct Entry {
    std::string what;
    SourceLocation where;
  };
  std::map<std::string, Entry> seen_;
};

void check_names(const Model& model) {
  struct Declared {
    std::string name, what;
    SourceLocation where;
  };
  std::vector<Declared> declared;
  for (const auto& p : model.parameters) declared.push_back({p.name, "parameter", p.where});
  for (const auto& c : model.coordinates) {
    declared.push_back({c.name, "coordinate", c.where});
    // The generated code names each coordinate's rate and acceleration after it.
    declared.push_back({c.name + "_d", "coordinate rate", c.where});
    declared.push_back({c.name + "_dd", "coordinate acceleration", c.where});
  }
  for (const auto& b : model.bodies) {
    declared.push_back({b.name, "body", b.where});
    for (const auto& p : b.points) declared.push_back({p.name, "point", p.where});
  }
  for (const auto& f : model.forces) declared.push_back({f.name, "force element", f.where});
  for (const auto& t : model.tyres) declared.push_back({t.name, "tyre", t.where});
  for (const auto& a : model.axles) declared.push_back({a.name, "axle", a.where});
  // In file order, so that the second of two equal names is the one reported.
  std::stable_sort(declared.begin(), declared.end(), [](const Declared& a, const Declared& b) {
    return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
  });
  NameTable names;
  names.add(model.name, "model", model.name_where);
  for (const auto& d : declared) names.add(d.name, d.what, d.where);
}

// The names an expression uses (it has passed the syntax check).
void collect_names(const ExpressionText& e, std::set<std::string>& names) {
  check_expression_syntax(e, [&](const std::string& name) {
    names.insert(name);
    return std::string{};
  });
}

// A free coordinate that moves no body would leave a zero row in the mass matrix.
void check_free_coordinates_used(const Model& model) {
  std::set<std::string> used;
  for (const auto& b : model.bodies)
    for (const auto& transform : b.chain)
      for (const auto& arg : transform.args) collect_names(arg, used);
  for (const auto& c : model.coordinates)
    if (c.kind == CoordinateKind::free && !used.count(c.name))
      throw ModelError(c.where, "free coordinate '" + c.name +
                                    "' moves no body (no body's transform uses it): the mass "
                                    "matrix would be singular; use it, lock it or remove it");
}

std::string refusal(const Model& model, const std::string& name, Allowed allowed,
                    const std::string& context) {
  if (name == "pi") return {};
  for (const auto& p : model.parameters)
    if (p.name == name)
      return allowed == Allowed::constants
                 ? "parameter '" + name + "' cannot appear in " + context + " (only numbers and pi)"
                 : std::string{};
  if (name == "t")
    return allowed >= Allowed::time_and_parameters ? std::string{}
                                                   : "time 't' cannot appear in " + context;
  for (const auto& c : model.coordinates)
    if (c.name == name)
      return allowed == Allowed::everything
                 ? std::string{}
                 : "coordinate '" + name + "' cannot appear in " + context;
  return "unknown symbol '" + name + "'";
}

void check_chain(const Model& model, const std::vector<Transform>& chain) {
  for (const auto& transform : chain)
    for (const auto& arg : transform.args)
      check_expression(model, arg, Allowed::everything, "a transform");
}

void check_expressions(const Model& model) {
  for (const auto& c : model.coordinates) {
    if (c.kind == CoordinateKind::prescribed)
      check_expression(model, c.value, Allowed::time_and_parameters, "a prescribed motion");
    if (c.kind == CoordinateKind::locked)
      check_expression(model, c.value, Allowed::parameters, "a locked value");
  }
  for (const auto& b : model.bodies) {
    check_chain(model, b.chain);
    if (!b.mass.text.empty()) check_expression(model, b.mass, Allowed::parameters, "a mass");
    for (const auto& i : b.inertia) check_expression(model, i, Allowed::parameters, "an inertia");
    for (const auto& p : b.points) check_chain(model, p.chain);
  }
}

}  // namespace

void check_expression(const Model& model, const ExpressionText& e, Allowed allowed,
                      const std::string& context) {
  check_expression_syntax(
      e, [&](const std::string& name) { return refusal(model, name, allowed, context); });
}

std::vector<const Body*> bodies_parent_first(const Model& model) {
  std::map<std::string, const Body*> by_name;
  for (const auto& b : model.bodies) by_name[b.name] = &b;
  std::vector<const Body*> order;
  std::set<std::string> placed;
  // Depth-first from each body in file order; `path` detects cycles.
  std::function<void(const Body&, std::set<std::string>&)> place =
      [&](const Body& b, std::set<std::string>& path) {
        if (placed.count(b.name)) return;
        if (!path.insert(b.name).second)
          throw ModelError(b.parent_where,
                           "body '" + b.name + "' is its own ancestor (cyclic parents)");
        if (b.parent != "ground") {
          auto parent = by_name.find(b.parent);
          if (parent == by_name.end())
            throw ModelError(b.parent_where, "unknown parent '" + b.parent + "' of body '" +
                                                 b.name + "' (expected ground or a body)");
          place(*parent->second, path);
        }
        placed.insert(b.name);
        order.push_back(&b);
      };
  for (const auto& b : model.bodies) {
    std::set<std::string> path;
    place(b, path);
  }
  return order;
}

void validate_model(const Model& model) {
  check_names(model);
  bodies_parent_first(model);
  check_expressions(model);
  check_free_coordinates_used(model);
  if (model.bodies.empty()) throw ModelError({model.source_file, 1, 1}, "the model has no body");
  validate_elements(model);
}

}  // namespace mbsgen
