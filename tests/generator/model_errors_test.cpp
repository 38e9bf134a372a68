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
  check("coord t free\n", 4, 7, "'t' cannot name a coordinate: it is a name the generated code");
  check("param t12 = 1\n", 4, 7, "'t12' cannot name a parameter");
  check("param t_3fa9c2 = 1\n", 4, 7, "'t_3fa9c2' cannot name a parameter");
}

// Each of these, once accepted, gave C++ that did not compile (tests/generator/compile_corpus.sh
// compiles the names that are accepted).
TEST_CASE(
    "keywords, alternative tokens, library macros and the generated code's names are refused") {
  for (const char* name : {"mutable",  "constexpr", "nullptr",
                           "true",     "goto",      "typename",
                           "and_eq",   "co_await",  "char8_t",
                           "concept",  "requires",  "M_PI",
                           "M_El",     "INFINITY",  "NAN",
                           "NULL",     "EOF",       "errno",
                           "HUGE_VAL", "INT_MAX",   "EIGEN_DEFAULT_DENSE_INDEX_TYPE",
                           "assert",   "stdin",     "offsetof",
                           "SYS_read", "be16toh",   "parameters",
                           "evaluate", "square",    "bumpwave"}) {
    INFO(name);
    check(std::string("param ") + name + " = 1\n", 4, 7, "cannot name a parameter");
  }
}

TEST_CASE("the model's own name is checked like every other") {
  try {
    mbsgen::parse_model("model int\n", "bad.mbs");
    FAIL("model int accepted");
  } catch (const mbsgen::ModelError& e) {
    CHECK(e.where().line == 1);
    CHECK(e.where().column == 7);
    CHECK_THAT(e.what(), Catch::Contains("'int' cannot name a model: it is a C++ keyword"));
  }
}

TEST_CASE("numbers beyond a double's range are refused where they stand") {
  check("param b = 1e999\n", 4, 11, "number 1e999 is beyond the range of a double");
  check("param b = 10^400\n", 4, 11, "is beyond the range of a double");
  // (10^400 in a transform: mbsgen_cli_test, as GiNaC folds it in the generation)
}

TEST_CASE("deep nesting and chained powers get a message, not a crash") {
  const std::string deep = std::string(150, '(') + "q" + std::string(150, ')');
  check("body b parent ground\n  transform Trotz(" + deep + ")\nend\n", 5, 119,
        "nested more than 100 levels deep");  // at the 101st '('
  check("body b parent ground\n  transform Trotz(" + std::string(10000, '-') + "q)\nend\n", 5, 119,
        "nested more than 100 levels deep");
  check("body b parent ground\n  transform Trotz(a^2^2*q)\nend\n", 5, 22, "a^b^c is ambiguous");
}

TEST_CASE("small mistakes are placed exactly") {
  try {
    mbsgen::parse_model("", "empty.mbs");
    FAIL("empty model accepted");
  } catch (const mbsgen::ModelError& e) {
    CHECK(e.where().line == 1);
    CHECK(e.where().column == 1);
  }
  check("param b = 1.5 m]\n", 4, 16, "']' without '['");
  check(std::string("param b = 1 \"a\0b\"\n", 20), 4, 15, "control character 0x00");
  check("coord r free\nbody b parent ground\n  transform Trotz(q)\nend\n", 4, 7,
        "free coordinate 'r' moves no body");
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

namespace {

// A body with two points, for force elements and tyres.
const char* two_frames = R"(body b parent ground
  transform Tdisp(0, 0, q)
  mass a
  inertia a, a, a
  point top Tdisp(0, 0, a)
  point hub Tdisp(0, 0, 0)
end
)";

void check_elements(const std::string& elements, int line, int column, const std::string& message) {
  check(std::string(two_frames) + elements, line, column, message);
}

}  // namespace

TEST_CASE("force elements, tyres, axles, gravity, speed and requirements parse") {
  const auto model = mbsgen::parse_model(std::string(header) + two_frames + R"(
gravity 9.81*a
speed a
require a > 0 "positive"
force s spring_damper top b along -z "a strut"
  force_deflection (0, 0), (0.1, 2*a)
  damping a
  preload static
end
tyre w at hub
  radius a
  stiffness a
  width a
  brush a, a
  friction a
  track right
end
axle front w
)",
                                         "good.mbs");
  REQUIRE(model.forces.size() == 1);
  CHECK(model.forces[0].axis == "-z");
  CHECK(model.forces[0].fields[0].values.size() == 4);  // two rows of (x, y)
  CHECK(model.forces[0].fields[2].word == "static");
  CHECK(model.tyres[0].fields.back().word == "right");
  CHECK(model.axles[0].tyres == std::vector<std::string>{"w"});
  CHECK(model.requirements[0].comparison == ">");
  CHECK(model.speed == "a");
}

TEST_CASE("bad force elements, tyres and axles are located") {
  // Lines: the header takes 3, the body 7, so elements start at line 11.
  check_elements("force s spring top b\nend\n", 11, 9, "unknown force law 'spring'");
  check_elements("force s spring_damper top nowhere\n  stiffness a\nend\n", 11, 27,
                 "unknown frame 'nowhere'");
  check_elements("force s spring_damper top top\n  stiffness a\nend\n", 11, 27,
                 "two different frames");
  check_elements("force s spring_damper top b along w\n  stiffness a\nend\n", 11, 35,
                 "unknown axis 'w'");
  check_elements("force s spring_damper top b\n  stiffnes a\nend\n", 12, 3,
                 "unknown field 'stiffnes'");
  check_elements("force s spring_damper top b\n  stiffness a\n  stiffness a\nend\n", 13, 3,
                 "second 'stiffness' (first at line 12)");
  check_elements("force s spring_damper top b\n  stiffness q\nend\n", 12, 13,
                 "coordinate 'q' cannot appear in a stiffness");
  check_elements("force s spring_damper top b\n  stiffness a, a\nend\n", 12, 3,
                 "stiffness takes 1 value, got 2");
  check_elements("force s spring_damper top b\n  force_deflection (0, 0)\nend\n", 12, 3,
                 "two or more rows");
  check_elements("force s spring_damper top b\n  force_deflection 0, 1\nend\n", 12, 20,
                 "expected a table row (x, y)");
  check_elements(
      "force s spring_damper top b\n  stiffness a\n  force_deflection (0, 0), (1, "
      "1)\nend\n",
      13, 3, "either stiffness or force_deflection");
  check_elements("force s spring_damper top b\n  preload a\nend\n", 11, 7, "has no stiffness");
  check_elements("force s bump_stop top b\n  stiffness a\nend\n", 11, 7, "has no 'gap'");
  check_elements("force s spring_damper top b\n  stiffness a\n", 11, 7, "force 's' has no 'end'");
  check_elements("tyre w hub\n", 11, 8, "expected 'at'");
  check_elements("tyre w at hub\n  radius a\n  stiffness a\n  track middle\nend\n", 14, 3,
                 "track takes left or right");
  check_elements("tyre w at hub\n  radius a\n  stiffness a\nend\n", 11, 6, "has no 'track'");
  check_elements("tyre w at hub\n  radius a\n  stiffness a\n  track left\nend\n", 11, 6,
                 "a Fromm tyre needs width, brush and friction");
  check_elements(
      "tyre w at hub\n  model point\n  radius a\n  stiffness a\n  track left\nend\n"
      "axle front w u\n",
      17, 14, "unknown tyre 'u'");
  check_elements(
      "tyre w at hub\n  model point\n  radius a\n  stiffness a\n  track left\nend\n"
      "axle front w\naxle rear w\n",
      18, 11, "tyre 'w' is already on axle 'front'");
  check_elements("speed g\n", 11, 7, "speed names a parameter");
  check_elements("gravity q\n", 11, 9, "coordinate 'q' cannot appear in the gravity");
  check_elements("require a\n", 11, 9, "expected a comparison");
  check_elements("require a > zz\n", 11, 13, "unknown symbol 'zz'");
  check_elements("force top spring_damper top b\n  stiffness a\nend\n", 11, 7,
                 "duplicate name 'top'");
  check_elements("force s spring_damper top b\n  stiffness a\ntyre w at hub\n", 13, 1,
                 "'tyre' inside force 's': its 'end' is missing");
}
