#include "line_cursor.h"

#include <cctype>

namespace mbsgen {

SourceLocation LineCursor::here() {
  skip_space();
  return shifted(start_, pos_);
}

bool LineCursor::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

void LineCursor::skip_space() {
  while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
}

std::string LineCursor::identifier(const std::string& what) {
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

void LineCursor::expect(char c, const std::string& context) {
  skip_space();
  if (pos_ >= text_.size() || text_[pos_] != c)
    fail("expected '" + std::string(1, c) + "' " + context);
  ++pos_;
}

bool LineCursor::accept(char c) {
  skip_space();
  if (pos_ >= text_.size() || text_[pos_] != c) return false;
  ++pos_;
  return true;
}

bool LineCursor::rest_is(const std::string& word) {
  skip_space();
  const std::size_t end = text_.find_last_not_of(" \t\r");
  return end != std::string::npos && text_.compare(pos_, end + 1 - pos_, word) == 0;
}

std::string LineCursor::take_trailing_string() {
  std::size_t end = text_.find_last_not_of(" \t\r");
  if (end == std::string::npos || text_[end] != '"') return {};
  const std::size_t open = text_.rfind('"', end - 1);
  if (open == std::string::npos || open < pos_ || end == 0) fail("unterminated string");
  std::string s = text_.substr(open + 1, end - open - 1);
  text_.erase(open);
  return s;
}

std::string LineCursor::take_trailing_unit() {
  std::size_t end = text_.find_last_not_of(" \t\r");
  if (end == std::string::npos || text_[end] != ']') return {};
  const std::size_t open = text_.rfind('[', end);
  if (open == std::string::npos || open < pos_)
    throw ModelError(shifted(start_, end), "']' without '['");
  std::string s = text_.substr(open + 1, end - open - 1);
  text_.erase(open);
  return s;
}

ExpressionText LineCursor::rest(const std::string& what) {
  skip_space();
  if (pos_ >= text_.size()) fail("expected " + what);
  std::size_t end = text_.find_last_not_of(" \t\r");
  ExpressionText e{text_.substr(pos_, end + 1 - pos_), here()};
  pos_ = text_.size();
  return e;
}

std::vector<ExpressionText> LineCursor::arguments() {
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

std::vector<ExpressionText> LineCursor::list() {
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

ExpressionText LineCursor::argument(std::size_t from, std::size_t to) const {
  while (from < to && std::isspace(static_cast<unsigned char>(text_[from]))) ++from;
  while (to > from && std::isspace(static_cast<unsigned char>(text_[to - 1]))) --to;
  if (from == to) throw ModelError(shifted(start_, from), "empty argument");
  return {text_.substr(from, to - from), shifted(start_, from)};
}

std::string strip_comment(const std::string& line) {
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') in_string = !in_string;
    if (line[i] == '#' && !in_string) return line.substr(0, i);
  }
  return line;
}

}  // namespace mbsgen
