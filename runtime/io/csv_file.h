#pragma once
// The one reader of Bumpwave's CSV files (load files, soilfe's results, the tools' tables):
// '#' comment lines, one header row of column names (with their units: t_s, ppv_m_s, fz),
// then rows of fields. Columns are found by name, so a reordered or missing column is an
// error naming it, never a silently wrong number; numbers must be finite; every problem
// names the file, the line and the column.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bumpwave {

class CsvReader {
 public:
  // Throws std::invalid_argument "PATH: cannot open ..." when it cannot be read.
  CsvReader(std::string path, std::string_view what = "file");

  // Advances to the next row after the header row (read on the way, as the first line that is
  // not a comment); false at the end. Comment lines met go to `on_comment` (their text after
  // '#', their line number).
  bool next(const std::function<void(const std::string&, int)>& on_comment = {});

  const std::string& path() const { return path_; }
  const std::vector<std::string>& names() const { return names_; }  // the header row's
  int header_line() const { return header_line_; }                  // 0: none yet
  const std::vector<std::string>& fields() const { return fields_; }
  int line() const { return line_; }

  // The index of column `name`; throws "PATH: no column 'name' (it has: ...)".
  std::size_t column(std::string_view name) const;
  // This row's field as a finite number; throws "PATH:LINE: NAME 'text' is not a finite
  // number".
  double number(std::size_t column) const;
  // Throws std::invalid_argument "PATH:LINE: message".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string path_;
  std::vector<std::string> names_, fields_;
  int line_ = 0, header_line_ = 0;
  struct Input;
  std::shared_ptr<Input> in_;
};

// A whole file read at once: its comment lines, column names and rows.
struct CsvTable {
  std::string path;
  std::vector<std::string> comments;  // each line's text after "# "
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // each row's line number

  std::size_t column(std::string_view name) const;
  // Throws "PATH:LINE: NAME 'text' is not a finite number".
  double number(std::size_t row, std::size_t column) const;
  std::vector<double> numbers(std::string_view name) const;  // a whole column
};

// Throws std::invalid_argument when the file cannot be read or has no rows.
CsvTable read_csv_table(const std::string& path);

// The comment lines before the first row (a load file's header), each after "# "; reads no
// further.
std::vector<std::string> read_csv_comments(const std::string& path);

// A field of a CSV row as a finite number, or false.
bool parse_finite(const std::string& text, double& value);

}  // namespace bumpwave
