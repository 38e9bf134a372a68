// The emitted code must not depend on GiNaC's internal order, which follows symbol
// creation order and, across runs, memory addresses.
#include <catch2/catch.hpp>

#include "straight_line_code.h"

namespace {

using GiNaC::ex;
using GiNaC::symbol;

// The same expressions, with the symbols created in the given order.
std::string emitted(const std::vector<std::string>& creation_order) {
  std::map<std::string, symbol> s;
  for (const auto& name : creation_order) s.emplace(name, symbol(name));
  const ex a = s.at("a"), b = s.at("b"), c = s.at("c"), d = s.at("d");
  mbsgen::Program program;
  mbsgen::Section section;
  section.statements.push_back({"y0", -(a + b) * c + sin(a - d) * (d - a), true});
  section.statements.push_back({"y1", (-a - b) * c + pow(c - b, 2) / (a + d), true});
  section.statements.push_back({"y2", (a - b) * (b - a) * d + ex(3) / 2 * c * c, true});
  program.sections.push_back(section);
  return mbsgen::emit_straight_line_code(program, "").text;
}

}  // namespace

TEST_CASE("emitted code is independent of symbol creation order") {
  const std::string reference = emitted({"a", "b", "c", "d"});
  CHECK(emitted({"d", "c", "b", "a"}) == reference);
  CHECK(emitted({"b", "d", "a", "c"}) == reference);
  CHECK(emitted({"c", "a", "d", "b"}) == reference);
}

TEST_CASE("equal subexpressions of opposite sign share one temporary") {
  const std::string code = emitted({"a", "b", "c", "d"});
  INFO(code);
  // -(a+b)*c appears in y0 and y1 (once written as (-a-b)*c): one temporary for it.
  CHECK_THAT(code, Catch::Contains("const double t_fa24ea = c*(a + b);"));
  CHECK_THAT(code, Catch::Contains("const double y0 = -(std::sin(t_fcd4a6)*t_fcd4a6 + t_fa24ea);"));
  CHECK_THAT(code, Catch::Contains("const double y1 = square(b - c)/(a + d) - t_fa24ea;"));
  // (a-b)(b-a) = -(a-b)^2: the two factors are one base of opposite sign.
  CHECK_THAT(code, Catch::Contains("const double y2 = 3.0/2.0*square(c) - d*square(a - b);"));
}

// Temporaries named after their text: the statements' diffs when something else changes.
TEST_CASE("a temporary keeps its name when other statements come and go") {
  const symbol a("a"), b("b"), c("c");
  auto code = [&](bool with_extra) {
    mbsgen::Program program;
    mbsgen::Section section;
    if (with_extra) section.statements.push_back({"z", sin(b) * sin(b) + sin(c) * c, true});
    section.statements.push_back({"y0", sin(a + b) * c + sin(a + b) / c, true});
    program.sections.push_back(section);
    return mbsgen::emit_straight_line_code(program, "").text;
  };
  const std::string alone = code(false), beside = code(true);
  INFO(alone << "\n---\n" << beside);
  const std::string temporary = "const double t_";
  REQUIRE(alone.find(temporary) != std::string::npos);
  const std::string line = alone.substr(
      alone.find(temporary), alone.find('\n', alone.find(temporary)) - alone.find(temporary));
  CHECK_THAT(beside, Catch::Contains(line));  // sin(a + b): same name
  CHECK_THAT(beside, Catch::Contains(alone.substr(alone.find("const double y0"))));
  CHECK(beside.find("t_", beside.find("const double z")) != std::string::npos);
}

TEST_CASE("numbers print as exact double literals") {
  CHECK(mbsgen::double_literal(2) == "2.0");
  CHECK(mbsgen::double_literal(0.48) == "0.48");
  CHECK(mbsgen::double_literal(-1e-7) == "-1e-07");
  CHECK(std::stod(mbsgen::double_literal(1.0 / 3.0)) == 1.0 / 3.0);
}
