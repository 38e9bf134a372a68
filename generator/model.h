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

struct Model {
  std::string name;
  SourceLocation name_where;
  std::string description;
  std::string source_file;
  std::vector<Parameter> parameters;
  std::vector<Coordinate> coordinates;
  std::vector<Body> bodies;  // in file order; topological order is derived later
};

}  // namespace mbsgen
