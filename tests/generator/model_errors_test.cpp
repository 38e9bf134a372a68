// Every kind of bad model input gives its message at the right line and column.
#include <catch2/catch.hpp>

#include "model_parser.h"

namespace {

const char* header = R"(model m
param a = 1 [m] "length"
coord q free
)";

struct Located {
  int line, column;
  std::string message;
};

Located error_of(const std::string& body) {
  try {
    mbsgen::parse_model(std::string(header) + body, "bad.mbs");
  } catch (const mbsgen::ModelError& e) {
    REQUIRE(e.where().file == "bad.mbs");
    return {e.where().line, e.where().column, e.what()};
  }
  FAIL("no error for:\n" << body);
  return {};
}

void check(const std::string& body, int line, int column, const std::string& message) {
  const Located e = error_of(body);
  INFO(e.message);
  CHECK(e.line == line);
  CHECK(e.column == column);
  CHECK_THAT(e.message, Catch::Contains(message));
  CHECK_THAT(e.message, Catch::StartsWith("bad.mbs:" + std::to_string(line) + ":" +
                                          std::to_string(column) + ": error: "));
}

}  // namespace

TEST_CASE("a valid model parses") {
  const auto model = mbsgen::parse_model(std::string(header) + R"(
body b parent ground   # comment
  transform Tdisp(a*sin(q), 0, -a) * Troty(q)
  mass 2*a
  inertia a, a, a
  point tip Tdisp(0, 0, a)
end
)",
                                         "good.mbs");
  CHECK(model.name == "m");
  REQUIRE(model.bodies.size() == 1);
  CHECK(model.bodies[0].chain.size() == 2);
  CHECK(model.bodies[0].points.size() == 1);
  CHECK(model.parameters[0].unit == "m");
  CHECK(model.parameters[0].description == "length");
}

TEST_CASE("syntax errors point at the offending character") {
  check("body b parent ground\n  transform Tdisp(q, 0, 1 + * 2)\nend\n", 5, 29, "unexpected '*'");
  check("body b parent ground\n  transform Tdisp(q, 0, (1 + q)\nend\n", 5, 18,
        "missing ')' for this '('");
  check("body b parent ground\n  mass 2a\nend\n", 5, 9, "name may not start right after a number");
}

TEST_CASE("unknown symbols and functions are reported where they stand") {
  check("body b parent ground\n  mass a + mm\nend\n", 5, 12, "unknown symbol 'mm'");
  check("body b parent ground\n  transform Trotz(foo(q))\nend\n", 5, 19, "unknown function 'foo'");
  check("body b parent ground\n  transform Trotz(sin(q, a))\nend\n", 5, 19,
        "function 'sin' takes 1 argument, got 2");
  check("body b parent ground\n  mass a*q\nend\n", 5, 10, "coordinate 'q' cannot appear in a mass");
  check("coord p prescribed a*q\n", 4, 22, "coordinate 'q' cannot appear in a prescribed motion");
  check("param b = a\n", 4, 11, "'a' cannot appear in a default value");
}

TEST_CASE("unknown and cyclic parents are errors") {
  check("body b parent nowhere\nend\n", 4, 15, "unknown parent 'nowhere'");
  check("body b parent c\nend\nbody c parent b\nend\n", 4, 15, "cyclic parents");
}

TEST_CASE("duplicate and reserved names are errors") {
  check("param q = 2\n", 4, 7, "duplicate name 'q': already a coordinate at line 3");
  check("body b parent ground\n  point b Tdisp(0,0,0)\nend\n", 5, 9, "duplicate name 'b'");
  check("coord t free\n", 4, 7, "'t' is a reserved name");
  check("param t12 = 1\n", 4, 7, "'t12' is a reserved name");
}

TEST_CASE("transforms must exist and get the right number of arguments") {
  check("body b parent ground\n  transform Tdisp(1, 2)\nend\n", 5, 13,
        "Tdisp takes 3 arguments, got 2");
  check("body b parent ground\n  transform Troty(q, 1)\nend\n", 5, 13,
        "Troty takes 1 argument, got 2");
  check("body b parent ground\n  transform Trot(q)\nend\n", 5, 13, "unknown transform 'Trot'");
}

TEST_CASE("statements are checked") {
  check("bodie b parent ground\n", 4, 1, "unknown statement 'bodie'");
  check("body b parent ground\n  mass a\n", 4, 6, "body 'b' has no 'end'");
  check("body b parent ground\n  inertia a, a\nend\n", 5, 3, "inertia takes 3 values");
  check("coord r sliding\n", 4, 9, "unknown coordinate kind 'sliding'");
  check("body b ground\nend\n", 4, 8, "expected 'parent'");
}
