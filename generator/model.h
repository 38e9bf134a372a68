#pragma once
// The parsed model file, before any symbolic work: names, source locations and expression
// texts. Nothing here depends on GiNaC, so the parser can be tested on its own.
#include <string>
#include <vector>

#include "source_error.h"

namespace mbsgen {

struct ExpressionText {
  std::string text;
  SourceLocation where;  // of the first character of `text`
};

struct Parameter {
  std::string name;
  double default_value = 0.0;
  std::string unit;  // free text, e.g. "kg m^2"; empty for dimensionless
  std::string description;
  SourceLocation where;
};

enum class CoordinateKind { free, prescribed, locked };

struct Coordinate {
  std::string name;
  CoordinateKind kind = CoordinateKind::free;
  ExpressionText value;  // prescribed: function of t and parameters; locked: constant
  std::string description;
  SourceLocation where;
};

enum class TransformKind { disp, rotx, roty, rotz };

// One elementary homogeneous transform: Tdisp(x,y,z) or Trot{x,y,z}(angle).
struct Transform {
  TransformKind kind = TransformKind::disp;
  std::vector<ExpressionText> args;
  SourceLocation where;
};

// A named frame fixed to a body, reached from the body's G frame by a transform chain.
struct Point {
  std::string name;
  std::vector<Transform> chain;
  SourceLocation where;
};

struct Body {
  std::string name;
  std::string parent;  // "ground" or another body
  SourceLocation where, parent_where;
  std::vector<Transform> chain;         // parent's G frame -> this body's G frame
  ExpressionText mass;                  // empty text: massless
  std::vector<ExpressionText> inertia;  // Ixx Iyy Izz [Ixy Ixz Iyz] at G, body axes
  std::vector<Point> points;
};

// One named value of a force element or tyre: `stiffness k_sf`, `brush c_px, c_py`, a table's
// rows `force_deflection (0, 0), (0.05, 2e3)`, or a word (`preload static`, `track left`).
struct Field {
  std::string name;
  std::vector<ExpressionText> values;  // expressions of parameters; a table: x1, y1, x2, y2, ...
  std::string word;                    // a keyword value instead of expressions
  SourceLocation where;                // of the field's name
};

// The field of that name, or null.
inline const Field* find_field(const std::vector<Field>& fields, const std::string& name) {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

// A force element between two frames (bodies or points): a spring-damper or a bump stop,
// along the line through the frames or along an axis of the first frame's body.
struct ForceDeclaration {
  std::string name, law;  // law: spring_damper or bump_stop
  std::string from, to;
  std::string axis;  // "" (along the line) or x, y, z, -x, -y, -z
  std::vector<Field> fields;
  std::string description;
  SourceLocation where, law_where, from_where, to_where, axis_where;
};

// A tyre at a wheel centre (a point or a body) on one road track.
struct TyreDeclaration {
  std::string name, at;
  std::vector<Field> fields;
  std::string description;
  SourceLocation where, at_where;
};

struct AxleDeclaration {
  std::string name;
  std::vector<std::string> tyres;
  std::vector<SourceLocation> tyre_where;
  std::string description;
  SourceLocation where;
};

// A condition on parameter values that every run must meet: `require x_r < 0 "why"`.
struct Requirement {
  ExpressionText left, right;
  std::string comparison;  // >, >=, <, <=, !=
  std::string text, why;   // the condition as written, and the reason
  SourceLocation where;
};

struct Model {
  std::string name;
  SourceLocation name_where;
  std::string description;
  std::string source_file;
  std::vector<Parameter> parameters;
  std::vector<Coordinate> coordinates;
  std::vector<Body> bodies;  // in file order; topological order is derived later
  std::vector<ForceDeclaration> forces;
  std::vector<TyreDeclaration> tyres;
  std::vector<AxleDeclaration> axles;
  std::vector<Requirement> requirements;
  ExpressionText gravity;  // acceleration along -z of ground; empty text: none
  std::string speed;       // the parameter that is the forward speed; empty: none
  SourceLocation gravity_where, speed_where;
};

}  // namespace mbsgen
