#include "model_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "expression_syntax.h"
#include "model_validation.h"
#include "symbolic_model.h"

namespace mbsgen {
namespace {

// One line of the file with a cursor; columns are reported 1-based.
class LineCursor {
 public:
  LineCursor(std::string text, SourceLocation start) : text_(std::move(text)), start_(start) {}

  // Where the next token starts.
  SourceLocation here() {
    skip_space();
    return shifted(start_, pos_);
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  [[noreturn]] void fail(const std::string& message) { throw ModelError(here(), message); }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  // A name: letter or underscore, then letters, digits, underscores.
  std::string identifier(const std::string& what) {
    skip_space();
    const std::size_t start = pos_;
    if (pos_ < text_.size() &&
        (std::isalpha(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
    if (pos_ == start) fail("expected " + what);
    return text_.substr(start, pos_ - start);
  }
  void expect(char c, const std::string& context) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != c)
      fail("expected '" + std::string(1, c) + "' " + context);
    ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != c) return false;
    ++pos_;
    return true;
  }
  char peek() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  // Whether the rest of the line is exactly `word` (consumes nothing).
  bool rest_is(const std::string& word) {
    skip_space();
    const std::size_t end = text_.find_last_not_of(" \t\r");
    return end != std::string::npos && text_.compare(pos_, end + 1 - pos_, word) == 0;
  }
  // A trailing "description" ends the line; it is cut off and returned.
  std::string take_trailing_string() {
    std::size_t end = text_.find_last_not_of(" \t\r");
    if (end == std::string::npos || text_[end] != '"') return {};
    const std::size_t open = text_.rfind('"', end - 1);
    if (open == std::string::npos || open < pos_ || end == 0) fail("unterminated string");
    std::string s = text_.substr(open + 1, end - open - 1);
    text_.erase(open);
    return s;
  }
  // A trailing [unit] before any description.
  std::string take_trailing_unit() {
    std::size_t end = text_.find_last_not_of(" \t\r");
    if (end == std::string::npos || text_[end] != ']') return {};
    const std::size_t open = text_.rfind('[', end);
    if (open == std::string::npos || open < pos_)
      throw ModelError(shifted(start_, end), "']' without '['");
    std::string s = text_.substr(open + 1, end - open - 1);
    text_.erase(open);
    return s;
  }
  // The rest of the line as an expression.
  ExpressionText rest(const std::string& what) {
    skip_space();
    if (pos_ >= text_.size()) fail("expected " + what);
    std::size_t end = text_.find_last_not_of(" \t\r");
    ExpressionText e{text_.substr(pos_, end + 1 - pos_), here()};
    pos_ = text_.size();
    return e;
  }
  // Text up to the parenthesis that closes the one just consumed, split at top-level commas.
  std::vector<ExpressionText> arguments() {
    std::vector<ExpressionText> args;
    const std::size_t open = pos_ - 1;
    std::size_t start = pos_;
    int depth = 0;
    for (; pos_ < text_.size(); ++pos_) {
      const char c = text_[pos_];
      if (c == '(') ++depth;
      if ((c == ',' && depth == 0) || (c == ')' && depth == 0)) {
        args.push_back(argument(start, pos_));
        start = pos_ + 1;
        if (c == ')') {
          ++pos_;
          return args;
        }
      }
      if (c == ')') --depth;
    }
    throw ModelError(shifted(start_, open), "missing ')' for this '('");
  }
  // Comma-separated expressions to the end of the line.
  std::vector<ExpressionText> list() {
    std::vector<ExpressionText> items;
    std::size_t start = pos_;
    int depth = 0;
    for (; pos_ <= text_.size(); ++pos_) {
      const char c = pos_ < text_.size() ? text_[pos_] : ',';
      depth += (c == '(') - (c == ')');
      if (c == ',' && depth == 0) {
        items.push_back(argument(start, pos_));
        start = pos_ + 1;
      }
    }
    return items;
  }

 private:
  std::string text_;
  SourceLocation start_;
  std::size_t pos_ = 0;

  ExpressionText argument(std::size_t from, std::size_t to) const {
    while (from < to && std::isspace(static_cast<unsigned char>(text_[from]))) ++from;
    while (to > from && std::isspace(static_cast<unsigned char>(text_[to - 1]))) --to;
    if (from == to) throw ModelError(shifted(start_, from), "empty argument");
    return {text_.substr(from, to - from), shifted(start_, from)};
  }
};

std::string strip_comment(const std::string& line) {
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') in_string = !in_string;
    if (line[i] == '#' && !in_string) return line.substr(0, i);
  }
  return line;
}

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

// A table row `(x, y)`: two expressions with their own locations.
std::pair<ExpressionText, ExpressionText> table_row(const ExpressionText& item) {
  const std::string& t = item.text;
  if (t.size() < 2 || t.front() != '(' || t.back() != ')')
    throw ModelError(item.where, "expected a table row (x, y)");
  int depth = 0;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    depth += (t[i] == '(') - (t[i] == ')');
    if (t[i] == ',' && depth == 0) {
      auto trimmed = [&](std::size_t from, std::size_t to) {
        while (from < to && std::isspace(static_cast<unsigned char>(t[from]))) ++from;
        while (to > from && std::isspace(static_cast<unsigned char>(t[to - 1]))) --to;
        if (from == to) throw ModelError(shifted(item.where, from), "empty value in a table row");
        return ExpressionText{t.substr(from, to - from), shifted(item.where, from)};
      };
      return {trimmed(1, i), trimmed(i + 1, t.size() - 1)};
    }
  }
  throw ModelError(item.where, "a table row takes two values (x, y)");
}

// Fields whose value is a word rather than expressions.
bool word_field(const std::string& field, LineCursor& line) {
  if (field == "track" || field == "model") return true;
  if (field != "preload") return false;
  return line.rest_is("static");
}

Field parse_field(const std::string& name, const SourceLocation& where, LineCursor& line) {
  Field f{name, {}, {}, where};
  if (line.at_end()) line.fail("expected a value for '" + name + "'");
  if (word_field(name, line)) {
    f.word = line.identifier("a word for '" + name + "'");
    if (!line.at_end()) line.fail("unexpected text after '" + f.word + "'");
    return f;
  }
  const std::vector<ExpressionText> items = line.list();
  if (name == "force_deflection" || name == "force_velocity") {
    for (const auto& item : items) {
      auto [x, y] = table_row(item);
      f.values.push_back(std::move(x));
      f.values.push_back(std::move(y));
    }
  } else {
    f.values = items;
  }
  return f;
}

class ModelReader {
 public:
  explicit ModelReader(std::string file) { model_.source_file = std::move(file); }

  Model read(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    while (std::getline(in, raw)) {
      ++number;
      refuse_control_characters(raw, number);
      LineCursor line(strip_comment(raw), {model_.source_file, number, 1});
      if (!line.at_end()) statement(line);
    }
    if (block_ == Block::body)
      throw ModelError(model_.bodies.back().where,
                       "body '" + model_.bodies.back().name + "' has no 'end'");
    if (block_ == Block::force)
      throw ModelError(model_.forces.back().where,
                       "force '" + model_.forces.back().name + "' has no 'end'");
    if (block_ == Block::tyre)
      throw ModelError(model_.tyres.back().where,
                       "tyre '" + model_.tyres.back().name + "' has no 'end'");
    if (model_.name.empty())
      throw ModelError({model_.source_file, std::max(number, 1), 1},
                       "missing 'model NAME' statement");
    validate_model(model_);
    return std::move(model_);
  }

 private:
  Model model_;
  enum class Block { none, body, force, tyre } block_ = Block::none;  // inside NAME ... end

  // A NUL or other control byte would reach messages and the generated code raw.
  void refuse_control_characters(const std::string& raw, int number) const {
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const auto c = static_cast<unsigned char>(raw[i]);
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
        throw ModelError({model_.source_file, number, static_cast<int>(i) + 1},
                         fmt::format("control character 0x{:02x} in the model file", c));
    }
  }

  // A top-level statement inside a block means the block's `end` is missing.
  void refuse_unclosed_block(const std::string& keyword, const SourceLocation& where) const {
    static const std::set<std::string> top_level = {
        "model", "param", "coord", "body", "force", "tyre", "axle", "gravity", "speed", "require"};
    if (block_ == Block::none || !top_level.count(keyword)) return;
    if (block_ == Block::tyre && keyword == "model") return;  // a tyre's field too
    const std::string open = block_ == Block::body    ? "body '" + model_.bodies.back().name
                             : block_ == Block::force ? "force '" + model_.forces.back().name
                                                      : "tyre '" + model_.tyres.back().name;
    throw ModelError(where, "'" + keyword + "' inside " + open + "': its 'end' is missing");
  }

  void statement(LineCursor& line) {
    const SourceLocation where = line.here();
    const std::string keyword = line.identifier("a statement");
    refuse_unclosed_block(keyword, where);
    if (block_ == Block::body) return body_statement(keyword, where, line);
    if (block_ == Block::force)
      return element_statement(model_.forces.back().fields, keyword, where, line);
    if (block_ == Block::tyre)
      return element_statement(model_.tyres.back().fields, keyword, where, line);
    if (keyword == "model") return model_statement(where, line);
    if (keyword == "param") return param_statement(where, line);
    if (keyword == "coord") return coord_statement(where, line);
    if (keyword == "body") return body_start(where, line);
    if (keyword == "force") return force_start(line);
    if (keyword == "tyre") return tyre_start(line);
    if (keyword == "axle") return axle_statement(where, line);
    if (keyword == "gravity") return gravity_statement(where, line);
    if (keyword == "speed") return speed_statement(where, line);
    if (keyword == "require") return require_statement(where, line);
    throw ModelError(where, "unknown statement '" + keyword +
                                "' (expected model, param, coord, body, force, tyre, axle, "
                                "gravity, speed or require)");
  }

  // force NAME LAW FROM TO [along AXIS] ["description"]
  void force_start(LineCursor& line) {
    ForceDeclaration f;
    f.description = line.take_trailing_string();
    f.where = line.here();
    f.name = line.identifier("a force element's name");
    f.law_where = line.here();
    f.law = line.identifier("the force law (spring_damper or bump_stop)");
    if (f.law != "spring_damper" && f.law != "bump_stop")
      throw ModelError(f.law_where,
                       "unknown force law '" + f.law + "' (expected spring_damper or bump_stop)");
    f.from_where = line.here();
    f.from = line.identifier("the first frame (a point or a body)");
    f.to_where = line.here();
    f.to = line.identifier("the second frame (a point or a body)");
    if (!line.at_end()) {
      const SourceLocation along_at = line.here();
      if (line.identifier("'along'") != "along")
        throw ModelError(along_at, "expected 'along AXIS' or the end of the line");
      f.axis_where = line.here();
      const bool minus = line.accept('-');
      f.axis = line.identifier("an axis (x, y, z, -x, -y, -z)");
      if (minus) f.axis.insert(f.axis.begin(), '-');
      if (f.axis != "x" && f.axis != "y" && f.axis != "z" && f.axis != "-x" && f.axis != "-y" &&
          f.axis != "-z")
        throw ModelError(f.axis_where, "unknown axis '" + f.axis +
                                           "' (expected x, y, z, -x, -y or -z of the first "
                                           "frame's body)");
      if (!line.at_end()) line.fail("unexpected text after the axis");
    }
    model_.forces.push_back(std::move(f));
    block_ = Block::force;
  }

  // tyre NAME at FRAME ["description"]
  void tyre_start(LineCursor& line) {
    TyreDeclaration t;
    t.description = line.take_trailing_string();
    t.where = line.here();
    t.name = line.identifier("a tyre's name");
    const SourceLocation at = line.here();
    if (line.identifier("'at'") != "at")
      throw ModelError(at, "expected 'at' (tyre NAME at WHEEL_CENTRE)");
    t.at_where = line.here();
    t.at = line.identifier("the wheel centre (a point or a body)");
    if (!line.at_end()) line.fail("unexpected text after the wheel centre");
    model_.tyres.push_back(std::move(t));
    block_ = Block::tyre;
  }

  void element_statement(std::vector<Field>& fields, const std::string& keyword,
                         const SourceLocation& where, LineCursor& line) {
    if (keyword == "end") {
      if (!line.at_end()) line.fail("unexpected text after 'end'");
      block_ = Block::none;
      return;
    }
    if (const Field* first = find_field(fields, keyword))
      throw ModelError(where, "second '" + keyword + "' (first at line " +
                                  std::to_string(first->where.line) + ")");
    fields.push_back(parse_field(keyword, where, line));
  }

  // axle NAME TYRE... ["description"]
  void axle_statement(const SourceLocation&, LineCursor& line) {
    AxleDeclaration a;
    a.description = line.take_trailing_string();
    a.where = line.here();
    a.name = line.identifier("an axle's name");
    while (!line.at_end()) {
      a.tyre_where.push_back(line.here());
      a.tyres.push_back(line.identifier("a tyre's name"));
    }
    if (a.tyres.empty()) line.fail("expected the axle's tyres (axle NAME TYRE...)");
    model_.axles.push_back(std::move(a));
  }

  void gravity_statement(const SourceLocation& where, LineCursor& line) {
    if (!model_.gravity.text.empty()) throw ModelError(where, "second 'gravity' statement");
    model_.gravity_where = where;
    model_.gravity = line.rest("the acceleration of gravity (along -z), e.g. g");
  }

  // require LEFT OP RIGHT ["why"], OP one of > >= < <= !=
  void require_statement(const SourceLocation& where, LineCursor& line) {
    Requirement r;
    r.where = where;
    r.why = line.take_trailing_string();
    const ExpressionText all = line.rest("a condition on parameters, e.g. x_r < 0");
    int depth = 0;
    for (std::size_t i = 0; i < all.text.size(); ++i) {
      const char c = all.text[i];
      depth += (c == '(') - (c == ')');
      if (depth != 0 || (c != '<' && c != '>' && c != '!')) continue;
      const bool two = i + 1 < all.text.size() && all.text[i + 1] == '=';
      if (c == '!' && !two) break;
      r.comparison = all.text.substr(i, two ? 2 : 1);
      auto part = [&](std::size_t from, std::size_t to) {
        while (from < to && std::isspace(static_cast<unsigned char>(all.text[from]))) ++from;
        while (to > from && std::isspace(static_cast<unsigned char>(all.text[to - 1]))) --to;
        if (from == to) throw ModelError(shifted(all.where, i), "a comparison needs two sides");
        return ExpressionText{all.text.substr(from, to - from), shifted(all.where, from)};
      };
      r.left = part(0, i);
      r.right = part(i + r.comparison.size(), all.text.size());
      r.text = all.text;
      model_.requirements.push_back(std::move(r));
      return;
    }
    throw ModelError(all.where, "expected a comparison (>, >=, <, <= or !=)");
  }

  void speed_statement(const SourceLocation& where, LineCursor& line) {
    if (!model_.speed.empty()) throw ModelError(where, "second 'speed' statement");
    model_.speed_where = line.here();
    model_.speed = line.identifier("the parameter that is the forward speed");
    if (!line.at_end()) line.fail("unexpected text after the speed parameter");
  }

  void model_statement(const SourceLocation& where, LineCursor& line) {
    if (!model_.name.empty()) throw ModelError(where, "second 'model' statement");
    model_.description = line.take_trailing_string();
    model_.name_where = line.here();
    model_.name = line.identifier("the model's name");
    if (!line.at_end()) line.fail("unexpected text after the model's name");
  }

  void param_statement(const SourceLocation& where, LineCursor& line) {
    Parameter p;
    p.where = where;
    p.description = line.take_trailing_string();
    p.unit = line.take_trailing_unit();
    p.where = line.here();
    p.name = line.identifier("a parameter name");
    line.expect('=', "after the parameter name (param NAME = VALUE [unit] \"description\")");
    const ExpressionText value = line.rest("the parameter's default value");
    p.default_value = evaluate_constant(value);
    model_.parameters.push_back(std::move(p));
  }

  void coord_statement(const SourceLocation&, LineCursor& line) {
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
    model_.coordinates.push_back(std::move(c));
  }

  void body_start(const SourceLocation&, LineCursor& line) {
    Body b;
    b.where = line.here();
    b.name = line.identifier("a body name");
    const SourceLocation keyword_at = line.here();
    if (line.identifier("'parent'") != "parent")
      throw ModelError(keyword_at, "expected 'parent' (body NAME parent PARENT)");
    b.parent_where = line.here();
    b.parent = line.identifier("the parent's name (ground or a body)");
    if (!line.at_end()) line.fail("unexpected text after the parent's name");
    model_.bodies.push_back(std::move(b));
    block_ = Block::body;
  }

  void body_statement(const std::string& keyword, const SourceLocation& where, LineCursor& line) {
    Body& b = model_.bodies.back();
    if (keyword == "end") {
      if (!line.at_end()) line.fail("unexpected text after 'end'");
      block_ = Block::none;
    } else if (keyword == "transform") {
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
};

}  // namespace

Model parse_model(const std::string& text, const std::string& file_name) {
  return ModelReader(file_name).read(text);
}

Model parse_model_file(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw ModelError({path, 0, 0}, "is a directory, not a model file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ModelError({path, 0, 0}, std::string("cannot open model file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model(text.str(), path);
}

}  // namespace mbsgen
