// Checks on the model's force elements, tyres, axles, gravity and speed: every frame and tyre
// named exists, every field is known, given once and has the right number of values, and
// every value is an expression of parameters. Value ranges (a positive stiffness, increasing
// table rows) depend on parameter values and are checked at run time, by field.
#include <fmt/format.h>

#include <map>
#include <set>

#include "model_validation.h"

namespace mbsgen {
namespace {

// How many values a field takes: 1, 2, or a table (-1).
struct FieldRule {
  int values;
  bool required;
};
using FieldRules = std::map<std::string, FieldRule>;

const FieldRules& rules_for(const std::string& kind) {
  static const std::map<std::string, FieldRules> rules = {
      {"spring_damper",
       {{"stiffness", {1, false}},
        {"force_deflection", {-1, false}},
        {"damping", {1, false}},
        {"force_velocity", {-1, false}},
        {"preload", {1, false}},
        {"length", {1, false}}}},
      {"bump_stop", {{"gap", {1, true}}, {"stiffness", {1, true}}, {"damping", {1, false}}}},
      {"tyre",
       {{"radius", {1, true}},
        {"stiffness", {1, true}},
        {"damping", {1, false}},
        {"width", {1, false}},
        {"brush", {2, false}},
        {"friction", {1, false}},
        {"model", {0, false}},
        {"track", {0, true}}}}};
  return rules.at(kind);
}

std::string word_choices(const std::string& field) {
  if (field == "track") return "track takes left or right (the road track under the tyre)";
  if (field == "model") return "model takes fromm (the default) or point";
  return "preload takes an expression or 'static'";
}

std::string field_list(const FieldRules& rules) {
  std::string list;
  for (const auto& [name, rule] : rules) list += (list.empty() ? "" : ", ") + name;
  return list;
}

void check_fields(const Model& model, const std::string& kind, const std::string& owner,
                  const SourceLocation& where, const std::vector<Field>& fields) {
  const FieldRules& rules = rules_for(kind);
  for (const Field& f : fields) {
    const auto rule = rules.find(f.name);
    if (rule == rules.end())
      throw ModelError(f.where, fmt::format("unknown field '{}' in {} '{}' (expected {})", f.name,
                                            kind, owner, field_list(rules)));
    const int n = rule->second.values;
    if (!f.word.empty()) {
      const bool valid = (f.name == "track" && (f.word == "left" || f.word == "right")) ||
                         (f.name == "model" && (f.word == "fromm" || f.word == "point")) ||
                         (f.name == "preload" && f.word == "static");
      if (!valid) throw ModelError(f.where, word_choices(f.name));
      continue;
    }
    if (n == 0) throw ModelError(f.where, word_choices(f.name));
    const int given = static_cast<int>(f.values.size());
    if (n == -1 && given < 4) throw ModelError(f.where, f.name + " takes two or more rows (x, y)");
    if (n > 0 && given != n)
      throw ModelError(
          f.where, fmt::format("{} takes {} value{}, got {}", f.name, n, n == 1 ? "" : "s", given));
    for (const auto& value : f.values)
      check_expression(model, value, Allowed::parameters, "a " + f.name);
  }
  for (const auto& [name, rule] : rules)
    if (rule.required && !find_field(fields, name))
      throw ModelError(where, fmt::format("{} '{}' has no '{}'", kind, owner, name));
}

std::set<std::string> frame_names(const Model& model) {
  std::set<std::string> names;
  for (const auto& b : model.bodies) {
    names.insert(b.name);
    for (const auto& p : b.points) names.insert(p.name);
  }
  return names;
}

void check_frame(const std::set<std::string>& frames, const std::string& name,
                 const SourceLocation& where) {
  if (!frames.count(name))
    throw ModelError(where, "unknown frame '" + name + "' (expected a body or a point)");
}

void check_force(const Model& model, const std::set<std::string>& frames,
                 const ForceDeclaration& f) {
  check_frame(frames, f.from, f.from_where);
  check_frame(frames, f.to, f.to_where);
  if (f.from == f.to) throw ModelError(f.to_where, "a force element needs two different frames");
  check_fields(model, f.law, f.name, f.where, f.fields);
  if (f.law != "spring_damper") return;
  auto both = [&](const char* a, const char* b) {
    if (find_field(f.fields, a) && find_field(f.fields, b))
      throw ModelError(find_field(f.fields, b)->where,
                       fmt::format("give either {} or {}, not both", a, b));
  };
  both("stiffness", "force_deflection");
  both("damping", "force_velocity");
  if (!find_field(f.fields, "stiffness") && !find_field(f.fields, "force_deflection") &&
      !find_field(f.fields, "damping") && !find_field(f.fields, "force_velocity"))
    throw ModelError(f.where, "spring_damper '" + f.name +
                                  "' has no stiffness, force_deflection, damping or "
                                  "force_velocity");
}

void check_axles(const Model& model) {
  std::map<std::string, std::string> axle_of;
  for (const auto& t : model.tyres) axle_of[t.name] = "";
  for (const auto& a : model.axles)
    for (std::size_t i = 0; i < a.tyres.size(); ++i) {
      const auto tyre = axle_of.find(a.tyres[i]);
      if (tyre == axle_of.end())
        throw ModelError(a.tyre_where[i], "unknown tyre '" + a.tyres[i] + "'");
      if (!tyre->second.empty())
        throw ModelError(a.tyre_where[i],
                         "tyre '" + a.tyres[i] + "' is already on axle '" + tyre->second + "'");
      tyre->second = a.name;
    }
}

}  // namespace

void validate_elements(const Model& model) {
  const std::set<std::string> frames = frame_names(model);
  for (const auto& f : model.forces) check_force(model, frames, f);
  for (const auto& t : model.tyres) {
    check_frame(frames, t.at, t.at_where);
    check_fields(model, "tyre", t.name, t.where, t.fields);
    const Field* kind = find_field(t.fields, "model");
    if (kind && kind->word == "point") continue;
    for (const char* needed : {"width", "brush", "friction"})
      if (!find_field(t.fields, needed))
        throw ModelError(t.where, fmt::format("tyre '{}' has no '{}' (a Fromm tyre needs width, "
                                              "brush and friction; or declare 'model point')",
                                              t.name, needed));
  }
  check_axles(model);
  for (const auto& r : model.requirements) {
    check_expression(model, r.left, Allowed::parameters, "a requirement");
    check_expression(model, r.right, Allowed::parameters, "a requirement");
  }
  if (!model.gravity.text.empty())
    check_expression(model, model.gravity, Allowed::parameters, "the gravity");
  if (!model.speed.empty()) {
    bool parameter = false;
    for (const auto& p : model.parameters) parameter |= p.name == model.speed;
    if (!parameter)
      throw ModelError(model.speed_where,
                       "speed names a parameter (the forward speed), not '" + model.speed + "'");
  }
}

}  // namespace mbsgen
