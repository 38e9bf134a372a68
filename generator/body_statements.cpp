// The statements of the kinematic tree: `coord` declares a generalized coordinate, `body`
// opens a body whose block places it (transform), weighs it (mass, inertia) and names frames
// fixed to it (point), each placement a chain of elementary transforms.
#include <map>

#include "model_statements.h"

namespace mbsgen {
namespace {

// Tdisp(x, y, z) * Trotx(a) * ..., the '*' optional.
std::vector<Transform> parse_chain(LineCursor& line) {
  static const std::map<std::string, std::pair<TransformKind, int>> kinds = {
      {"Tdisp", {TransformKind::disp, 3}},
      {"Trotx", {TransformKind::rotx, 1}},
      {"Troty", {TransformKind::roty, 1}},
      {"Trotz", {TransformKind::rotz, 1}}};
  std::vector<Transform> chain;
  while (!line.at_end()) {
    if (!chain.empty()) line.accept('*');
    Transform transform;
    transform.where = line.here();
    const std::string name = line.identifier("a transform (Tdisp, Trotx, Troty, Trotz)");
    const auto kind = kinds.find(name);
    if (kind == kinds.end())
      throw ModelError(transform.where,
                       "unknown transform '" + name + "' (expected Tdisp, Trotx, Troty or Trotz)");
    line.expect('(', "after " + name);
    transform.kind = kind->second.first;
    transform.args = line.arguments();
    const int arity = kind->second.second;
    if (static_cast<int>(transform.args.size()) != arity)
      throw ModelError(transform.where, name + " takes " + std::to_string(arity) + " argument" +
                                            (arity == 1 ? "" : "s") + ", got " +
                                            std::to_string(transform.args.size()));
    chain.push_back(std::move(transform));
  }
  return chain;
}

}  // namespace

Coordinate parse_coordinate(LineCursor& line) {
  Coordinate c;
  c.description = line.take_trailing_string();
  c.where = line.here();
  c.name = line.identifier("a coordinate name");
  const SourceLocation kind_at = line.here();
  const std::string kind = line.identifier("free, prescribed or locked");
  if (kind == "free") {
    c.kind = CoordinateKind::free;
    if (!line.at_end()) line.fail("unexpected text after 'free'");
  } else if (kind == "prescribed") {
    c.kind = CoordinateKind::prescribed;
    c.value = line.rest("the prescribed motion, a function of t");
  } else if (kind == "locked") {
    c.kind = CoordinateKind::locked;
    c.value = line.rest("the locked value");
  } else {
    throw ModelError(
        kind_at, "unknown coordinate kind '" + kind + "' (expected free, prescribed or locked)");
  }
  return c;
}

Body parse_body_start(LineCursor& line) {
  Body b;
  b.where = line.here();
  b.name = line.identifier("a body name");
  const SourceLocation keyword_at = line.here();
  if (line.identifier("'parent'") != "parent")
    throw ModelError(keyword_at, "expected 'parent' (body NAME parent PARENT)");
  b.parent_where = line.here();
  b.parent = line.identifier("the parent's name (ground or a body)");
  if (!line.at_end()) line.fail("unexpected text after the parent's name");
  return b;
}

void parse_body_statement(Body& b, const std::string& keyword, const SourceLocation& where,
                          LineCursor& line) {
  if (keyword == "transform") {
    if (!b.chain.empty()) throw ModelError(where, "second 'transform' in body '" + b.name + "'");
    b.chain = parse_chain(line);
    if (b.chain.empty()) line.fail("expected a transform chain");
  } else if (keyword == "mass") {
    if (!b.mass.text.empty()) throw ModelError(where, "second 'mass' in body '" + b.name + "'");
    b.mass = line.rest("the mass");
  } else if (keyword == "inertia") {
    if (!b.inertia.empty()) throw ModelError(where, "second 'inertia' in body '" + b.name + "'");
    if (line.at_end()) line.fail("expected Ixx, Iyy, Izz [, Ixy, Ixz, Iyz]");
    b.inertia = line.list();
    if (b.inertia.size() != 3 && b.inertia.size() != 6)
      throw ModelError(where,
                       "inertia takes 3 values (Ixx, Iyy, Izz) or 6 (and Ixy, Ixz, Iyz), got " +
                           std::to_string(b.inertia.size()));
  } else if (keyword == "point") {
    Point p;
    p.where = line.here();
    p.name = line.identifier("a point name");
    p.chain = parse_chain(line);
    if (p.chain.empty()) line.fail("expected the point's transform chain");
    b.points.push_back(std::move(p));
  } else {
    throw ModelError(where, "unknown statement '" + keyword + "' in body '" + b.name +
                                "' (expected transform, mass, inertia, point or end)");
  }
}

}  // namespace mbsgen
