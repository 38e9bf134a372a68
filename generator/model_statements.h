#pragma once
// The parsers of the model file's statements (format: docs/model-format.md), one per kind.
// Each is handed the line after its keyword and returns what it declares; the model reader
// (model_parser.cpp) dispatches the keywords, tracks which NAME ... end block is open and
// refuses a second statement of those given once.
#include <string>
#include <vector>

#include "line_cursor.h"
#include "model.h"

namespace mbsgen {

// Parameters and conditions on them (parameter_statements.cpp).
// param NAME = VALUE [unit] ["description"]
Parameter parse_parameter(LineCursor& line);
// require LEFT OP RIGHT ["why"], OP one of > >= < <= !=; `where` is the keyword's.
Requirement parse_requirement(const SourceLocation& where, LineCursor& line);

// The kinematic tree: coordinates and bodies (body_statements.cpp).
// coord NAME free | prescribed MOTION | locked VALUE ["description"]
Coordinate parse_coordinate(LineCursor& line);
// body NAME parent PARENT, which opens the body's block.
Body parse_body_start(LineCursor& line);
// One statement inside a body's block other than its `end`: transform, mass, inertia or point.
void parse_body_statement(Body& body, const std::string& keyword, const SourceLocation& where,
                          LineCursor& line);

// Force elements, tyres and axles (element_statements.cpp).
// force NAME LAW FROM TO [along AXIS] ["description"], which opens the force's block.
ForceDeclaration parse_force_start(LineCursor& line);
// tyre NAME at FRAME ["description"], which opens the tyre's block.
TyreDeclaration parse_tyre_start(LineCursor& line);
// axle NAME TYRE... ["description"]
AxleDeclaration parse_axle(LineCursor& line);
// One field inside a force's or tyre's block other than its `end`, appended to `fields`;
// `where` is the field name's.
void parse_element_field(std::vector<Field>& fields, const std::string& keyword,
                         const SourceLocation& where, LineCursor& line);

}  // namespace mbsgen
