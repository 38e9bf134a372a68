#include "expression_syntax.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>

namespace mbsgen {

std::optional<int> function_arity(const std::string& name) {
  static const std::map<std::string, int> arity = {
      {"sin", 1},  {"cos", 1},  {"tan", 1}, {"asin", 1}, {"acos", 1}, {"atan", 1},  {"sinh", 1},
      {"cosh", 1}, {"tanh", 1}, {"exp", 1}, {"log", 1},  {"sqrt", 1}, {"atan2", 2}, {"pow", 2}};
  auto it = arity.find(name);
  if (it == arity.end()) return std::nullopt;
  return it->second;
}

namespace {

// Recursive descent over the grammar
//   sum     := product (('+'|'-') product)*
//   product := unary (('*'|'/') unary)*
//   unary   := ('+'|'-') unary | power
//   power   := primary ('^' unary)?        (a^b^c refused: write a^(b^c) or (a^b)^c)
//   primary := number | name | name '(' sum (',' sum)* ')' | '(' sum ')'
// It only checks; GiNaC builds the expression afterwards. Nesting (parentheses, calls, signs,
// exponents) is limited, well before GiNaC's recursive parser would run out of stack.
constexpr int max_nesting = 100;
class SyntaxChecker {
 public:
  SyntaxChecker(const ExpressionText& e, const SymbolPolicy& policy) : e_(e), policy_(policy) {}

  void check() {
    skip_space();
    if (at_end()) fail(pos_, "empty expression");
    sum();
    skip_space();
    if (!at_end()) fail(pos_, "unexpected '" + std::string(1, peek()) + "'");
  }

 private:
  const ExpressionText& e_;
  const SymbolPolicy& policy_;
  std::size_t pos_ = 0;
  int depth_ = 0;

  // Counts one level of nesting for the lifetime of a rule.
  struct Nested {
    SyntaxChecker& checker;
    explicit Nested(SyntaxChecker& c) : checker(c) {
      if (++checker.depth_ > max_nesting)
        checker.fail(checker.pos_, "expression nested more than " + std::to_string(max_nesting) +
                                       " levels deep (parentheses, calls, signs or powers)");
    }
    ~Nested() { --checker.depth_; }
    Nested(const Nested&) = delete;
    Nested& operator=(const Nested&) = delete;
  };

  [[noreturn]] void fail(std::size_t at, const std::string& message) const {
    throw ModelError(shifted(e_.where, at), message);
  }
  bool at_end() const { return pos_ >= e_.text.size(); }
  char peek() const { return at_end() ? '\0' : e_.text[pos_]; }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(peek()))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (peek() != c) return false;
    ++pos_;
    return true;
  }

  void sum() {
    product();
    while (accept('+') || accept('-')) product();
  }
  void product() {
    unary();
    while (accept('*') || accept('/')) unary();
  }
  void unary() {
    skip_space();
    if (peek() == '+' || peek() == '-') {
      const Nested level(*this);
      ++pos_;
      return unary();
    }
    power();
  }
  // In an exponent a second '^' is refused rather than given an associativity.
  void power(bool in_exponent = false) {
    primary();
    if (!accept('^')) return;
    if (in_exponent) fail(pos_ - 1, "a^b^c is ambiguous: write a^(b^c) or (a^b)^c");
    exponent();
  }
  void exponent() {
    const Nested level(*this);
    while (accept('+') || accept('-')) {
    }
    power(true);
  }
  void primary() {
    skip_space();
    if (at_end()) fail(pos_, "expression ends where a value was expected");
    const char c = peek();
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    if (peek() == '(') {
      const Nested level(*this);
      accept('(');
      sum();
      if (!accept(')')) fail(pos_, "expected ')'");
      return;
    }
    fail(pos_, "unexpected '" + std::string(1, c) + "'");
  }
  void number() {
    const std::size_t start = pos_;
    bool digits = false;
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++pos_, digits = true;
    if (peek() == '.') {
      ++pos_;
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++pos_, digits = true;
    }
    if (!digits) fail(start, "malformed number");
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!std::isdigit(static_cast<unsigned char>(peek()))) fail(start, "malformed exponent");
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++pos_;
    }
    if (std::isalpha(static_cast<unsigned char>(peek())) || peek() == '_')
      fail(pos_, "a name may not start right after a number (write 2*x, not 2x)");
    const std::string literal = e_.text.substr(start, pos_ - start);
    if (!std::isfinite(std::strtod(literal.c_str(), nullptr)))
      fail(start, "number " + literal + " is beyond the range of a double (about 1.8e308)");
  }
  void name() {
    const std::size_t start = pos_;
    while (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_') ++pos_;
    const std::string id = e_.text.substr(start, pos_ - start);
    skip_space();
    if (peek() == '(') return call(id, start);
    if (function_arity(id)) fail(start, "function '" + id + "' needs arguments in parentheses");
    if (const std::string why = policy_(id); !why.empty()) fail(start, why);
  }
  void call(const std::string& id, std::size_t start) {
    const auto arity = function_arity(id);
    if (!arity) fail(start, "unknown function '" + id + "'");
    const Nested level(*this);
    accept('(');
    int count = 0;
    do {
      sum();
      ++count;
    } while (accept(','));
    if (!accept(')')) fail(pos_, "expected ')' or ','");
    if (count != *arity)
      fail(start, "function '" + id + "' takes " + std::to_string(*arity) + " argument" +
                      (*arity == 1 ? "" : "s") + ", got " + std::to_string(count));
  }
};

}  // namespace

void check_expression_syntax(const ExpressionText& expression, const SymbolPolicy& policy) {
  SyntaxChecker(expression, policy).check();
}

}  // namespace mbsgen
