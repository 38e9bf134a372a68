#pragma once
// A place in a model file and the error type that carries one, so that every message the
// generator gives reads `file:line:col: message`, as compilers do.
#include <stdexcept>
#include <string>

namespace mbsgen {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0: the file as a whole (cannot open it)
  int column = 0;  // 1-based
};

inline std::string located(const SourceLocation& where) {
  if (where.line == 0) return where.file;
  return where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

class ModelError : public std::runtime_error {
 public:
  ModelError(const SourceLocation& where, const std::string& message)
      : std::runtime_error(located(where) + ": error: " + message), where_(where) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// The location `offset` characters to the right of `where` on the same line.
inline SourceLocation shifted(SourceLocation where, std::size_t offset) {
  where.column += static_cast<int>(offset);
  return where;
}

}  // namespace mbsgen
