#include "straight_line_code.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <map>
#include <set>

#include "expression_graph.h"

namespace mbsgen {

std::string double_literal(double value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string s(buffer, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf, nan
  return s;
}

namespace {

// A comment's text on one line: a backslash at its end would continue the comment onto the
// next line of code, so it is followed by a visible mark.
std::string comment_safe(const std::string& text) {
  const std::size_t end = text.find_last_not_of(" \t");
  if (end != std::string::npos && text[end] == '\\') return text.substr(0, end + 1) + " (end)";
  return text;
}

enum Precedence { sum = 1, product = 2, atom = 4 };

class Emitter {
 public:
  Emitter(const Program& program, std::string indent)
      : program_(program), indent_(std::move(indent)) {
    for (const Section& s : program.sections)
      for (const Statement& st : s.statements) roots_.push_back(graph_.add(st.value));
    uses_.assign(graph_.size(), 0);
    for (std::size_t n = 0; n < graph_.size(); ++n)
      for (int c : graph_.node(static_cast<int>(n)).children) ++uses_[c];
    for (int r : roots_) ++uses_[r];
    name_.assign(graph_.size(), "");
    local_ops_.assign(graph_.size(), 0);
    visited_.assign(graph_.size(), false);
  }

  StraightLineCode run() {
    StraightLineCode code;
    std::string body;
    std::size_t root = 0;
    for (const Section& s : program_.sections) {
      body += "\n";
      for (const auto& line : s.comment) body += indent_ + "//" + comment_safe(line) + "\n";
      for (const auto& line : s.prelude) body += indent_ + line + "\n";
      for (const Statement& st : s.statements) {
        const int id = roots_[root++];
        body += define_temporaries(id);
        const std::string value = print(id, 0);
        body += st.declares_local
                    ? fmt::format("{}const double {} = {};\n", indent_, st.target, value)
                    : fmt::format("{}{} = {};\n", indent_, st.target, value);
      }
    }
    code.text = inputs() + body;
    code.operations_after_cse = ops_after_;
    code.temporaries = temporaries_;
    std::vector<double> tree(graph_.size(), -1);
    for (int r : roots_) code.operations_before_cse += tree_ops(r, tree);
    return code;
  }

 private:
  const Program& program_;
  std::string indent_;
  ExpressionGraph graph_;
  std::vector<int> roots_, uses_;
  std::vector<std::string> name_;                   // temporaries once defined
  std::map<std::string, std::string> names_taken_;  // temporary's name -> its text
  std::vector<long> local_ops_;
  std::vector<bool> visited_;
  long ops_after_ = 0, temporaries_ = 0;

  bool is_leaf(int id) const {
    const NodeKind k = graph_.node(id).kind;
    return k == NodeKind::number || k == NodeKind::symbol || k == NodeKind::constant;
  }

  // Loads of the inputs that the emitted code reads, in the program's order.
  std::string inputs() const {
    std::set<std::string> used;
    for (std::size_t n = 0; n < graph_.size(); ++n)
      if (graph_.node(static_cast<int>(n)).kind == NodeKind::symbol)
        used.insert(graph_.node(static_cast<int>(n)).text);
    std::string text;
    for (const Input& in : program_.inputs) {
      if (!used.count(in.name)) continue;
      text += fmt::format("{}const double {} = {};", indent_, in.name, in.source);
      text += in.comment.empty() ? "\n" : "  // " + comment_safe(in.comment) + "\n";
    }
    return text;
  }

  std::string define_temporaries(int id) {
    if (visited_[id] || is_leaf(id)) return {};
    visited_[id] = true;
    std::string text;
    for (int c : graph_.node(id).children) text += define_temporaries(c);
    if (uses_[id] >= 2) {
      const std::string value = body(id).first;
      name_[id] = content_name(value);
      ++temporaries_;
      text += fmt::format("{}const double {} = {};\n", indent_, name_[id], value);
    }
    return text;
  }

  // A temporary is named after what it computes (a hash of its text, whose temporaries are
  // named the same way), not after its place: an edit elsewhere in the model renames nothing,
  // so diffs of the generated code show only what changed.
  std::string content_name(const std::string& value) {
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a
    for (unsigned char c : value) hash = (hash ^ c) * 1099511628211ull;
    const std::string base = fmt::format("t_{:06x}", (hash ^ (hash >> 32)) & 0xffffff);
    std::string name = base;
    for (int again = 2;; ++again) {  // two texts of one hash: the second gets _2, ...
      const auto [it, fresh] = names_taken_.emplace(name, value);
      if (fresh || it->second == value) return name;
      name = fmt::format("{}_{}", base, again);
    }
  }

  double tree_ops(int id, std::vector<double>& memo) const {
    if (memo[id] >= 0) return memo[id];
    double total = static_cast<double>(local_ops_[id]);
    for (int c : graph_.node(id).children) total += tree_ops(c, memo);
    return memo[id] = total;
  }

  std::string print(int id, int needed) {
    if (!name_[id].empty()) return name_[id];
    auto [text, precedence] = body(id);
    return precedence < needed ? "(" + text + ")" : text;
  }

  void count(int id, long ops) {
    local_ops_[id] += ops;
    ops_after_ += ops;
  }

  // The text of a node and its precedence.
  std::pair<std::string, int> body(int id) {
    const Node& n = graph_.node(id);
    switch (n.kind) {
      case NodeKind::number: return number(n.value);
      case NodeKind::symbol: return {n.text, atom};
      case NodeKind::constant: return {"std::numbers::pi", atom};
      case NodeKind::function: return function(id);
      case NodeKind::power: return power(id);
      case NodeKind::mul: return mul(id);
      case NodeKind::add: return add(id);
    }
    return {};
  }

  static std::pair<std::string, int> number(const GiNaC::numeric& v) {
    if (v.is_integer() || !v.is_rational()) {
      const std::string s = double_literal(v.to_double());
      return {s, v.is_negative() ? product : atom};
    }
    const std::string s = fmt::format("{}/{}", double_literal(v.numer().to_double()),
                                      double_literal(v.denom().to_double()));
    return {s, product};
  }

  std::pair<std::string, int> function(int id) {
    const Node& n = graph_.node(id);
    std::string args;
    for (int c : n.children) args += (args.empty() ? "" : ", ") + print(c, 0);
    count(id, 1);
    return {fmt::format("std::{}({})", n.text, args), atom};
  }

  std::pair<std::string, int> power(int id) {
    const Node& n = graph_.node(id);
    const int base = n.children[0], exponent = n.children[1];
    const Node& e = graph_.node(exponent);
    count(id, 1);
    if (e.kind == NodeKind::number) {
      const GiNaC::numeric& x = e.value;
      if (x == 2) return {fmt::format("square({})", print(base, 0)), atom};
      if (x == GiNaC::numeric(1, 2)) return {fmt::format("std::sqrt({})", print(base, 0)), atom};
      if (x == -1) return {fmt::format("1.0/{}", print(base, atom)), product};
      if (x == GiNaC::numeric(-1, 2)) {
        count(id, 1);
        return {fmt::format("1.0/std::sqrt({})", print(base, 0)), product};
      }
    }
    return {fmt::format("std::pow({}, {})", print(base, 0), print(exponent, 0)), atom};
  }

  std::pair<std::string, int> mul(int id) {
    const Node& n = graph_.node(id);
    GiNaC::numeric coefficient = n.value;
    std::vector<std::string> numerator, denominator;
    for (int c : n.children) {
      const Node& f = graph_.node(c);
      const bool reciprocal = f.kind == NodeKind::power && name_[c].empty() &&
                              graph_.node(f.children[1]).kind == NodeKind::number &&
                              graph_.node(f.children[1]).value == -1;
      if (reciprocal)
        denominator.push_back(print(f.children[0], atom));
      else
        numerator.push_back(print(c, product));
    }
    const bool minus = coefficient.is_negative();
    if (minus) coefficient = -coefficient;
    if (coefficient != 1 || numerator.empty())
      numerator.insert(numerator.begin(), number(coefficient).first);
    std::string text = minus ? "-" : "";
    for (std::size_t i = 0; i < numerator.size(); ++i) text += (i ? "*" : "") + numerator[i];
    if (denominator.size() == 1) text += "/" + denominator[0];
    if (denominator.size() > 1) {
      text += "/(";
      for (std::size_t i = 0; i < denominator.size(); ++i) text += (i ? "*" : "") + denominator[i];
      text += ")";
    }
    count(id, static_cast<long>(numerator.size() - 1 + denominator.size()) + (minus ? 1 : 0));
    return {text, product};
  }

  // Terms in canonical order (the first is positive by construction), constant last.
  std::pair<std::string, int> add(int id) {
    const Node& n = graph_.node(id);
    std::string text;
    long ops = static_cast<long>(n.children.size()) - 1 + (n.value.is_zero() ? 0 : 1);
    for (std::size_t i = 0; i < n.children.size(); ++i) {
      const GiNaC::numeric c = n.coefficients[i];
      const GiNaC::numeric magnitude = c.is_negative() ? -c : c;
      std::string term = print(n.children[i], product);
      if (magnitude != 1) {
        term = number(magnitude).first + "*" + term;
        ++ops;
      }
      if (i == 0)
        text = (c.is_negative() ? (++ops, "-") : "") + term;
      else
        text += (c.is_negative() ? " - " : " + ") + term;
    }
    if (!n.value.is_zero())
      text += (n.value.is_negative() ? " - " : " + ") +
              number(n.value.is_negative() ? -n.value : n.value).first;
    count(id, ops);
    return {text, sum};
  }
};

}  // namespace

StraightLineCode emit_straight_line_code(const Program& program, const std::string& indent) {
  return Emitter(program, indent).run();
}

}  // namespace mbsgen
