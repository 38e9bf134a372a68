#pragma once
// The model format's tokens: one line of a model file with a cursor that reads names,
// punctuation, expression texts and argument lists from it, each with its file, line and
// column (1-based), so that every statement parser can point at the offending character.
#include <string>
#include <vector>

#include "model.h"

namespace mbsgen {

class LineCursor {
 public:
  LineCursor(std::string text, SourceLocation start) : text_(std::move(text)), start_(start) {}

  // Where the next token starts.
  SourceLocation here();
  bool at_end();
  [[noreturn]] void fail(const std::string& message) { throw ModelError(here(), message); }

  void skip_space();
  // A name: letter or underscore, then letters, digits, underscores.
  std::string identifier(const std::string& what);
  void expect(char c, const std::string& context);
  bool accept(char c);
  // Whether the rest of the line is exactly `word` (consumes nothing).
  bool rest_is(const std::string& word);
  // A trailing "description" ends the line; it is cut off and returned.
  std::string take_trailing_string();
  // A trailing [unit] before any description.
  std::string take_trailing_unit();
  // The rest of the line as an expression.
  ExpressionText rest(const std::string& what);
  // Text up to the parenthesis that closes the one just consumed, split at top-level commas.
  std::vector<ExpressionText> arguments();
  // Comma-separated expressions to the end of the line.
  std::vector<ExpressionText> list();

 private:
  std::string text_;
  SourceLocation start_;
  std::size_t pos_ = 0;

  ExpressionText argument(std::size_t from, std::size_t to) const;
};

// The line without its `# comment`; a '#' inside a "string" is text.
std::string strip_comment(const std::string& line);

}  // namespace mbsgen
