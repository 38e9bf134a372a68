#include "io/csv_file.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace bumpwave {

struct CsvReader::Input {
  std::ifstream stream;
};

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',')
      fields.push_back(line.substr(start, i - start)), start = i + 1;
  return fields;
}

// The index of column `name` among `names`; throws "PATH: no column 'name' (it has: ...)".
std::size_t column_of(const std::vector<std::string>& names, std::string_view name,
                      const std::string& path) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string listed;
  for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("{}: no column '{}' (it has: {})", path, name, listed));
}

}  // namespace

bool parse_finite(const std::string& text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

CsvReader::CsvReader(std::string path, std::string_view what)
    : path_(std::move(path)), in_(std::make_shared<Input>()) {
  std::error_code error;
  if (std::filesystem::is_directory(path_, error))
    throw std::invalid_argument(fmt::format("{}: is a directory, not a {}", path_, what));
  in_->stream.open(path_);
  if (!in_->stream) throw std::invalid_argument(fmt::format("{}: cannot open {}", path_, what));
}

bool CsvReader::next(const std::function<void(const std::string&, int)>& on_comment) {
  std::string text;
  while (std::getline(in_->stream, text)) {
    ++line_;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    if (text[0] == '#') {
      if (on_comment) on_comment(text.substr(1), line_);
      continue;
    }
    if (header_line_ == 0) {
      names_ = split(text);
      header_line_ = line_;
      continue;
    }
    fields_ = split(text);
    return true;
  }
  return false;
}

std::size_t CsvReader::column(std::string_view name) const {
  return column_of(names_, name, path_);
}

double CsvReader::number(std::size_t column) const {
  double value = 0;
  const std::string name =
      column < names_.size() ? names_[column] : "column " + std::to_string(column + 1);
  if (column >= fields_.size())
    fail(fmt::format("{}: missing (the row has {} fields)", name, fields_.size()));
  if (!parse_finite(fields_[column], value))
    fail(fmt::format("{} '{}' is not a finite number", name, fields_[column]));
  return value;
}

void CsvReader::fail(const std::string& message) const {
  throw std::invalid_argument(fmt::format("{}:{}: {}", path_, line_, message));
}

std::size_t CsvTable::column(std::string_view name) const {
  return column_of(names, name, path);
}

double CsvTable::number(std::size_t row, std::size_t c) const {
  double value = 0;
  const std::string& text = c < rows[row].size() ? rows[row][c] : std::string();
  if (!parse_finite(text, value))
    throw std::invalid_argument(fmt::format("{}:{}: {} '{}' is not a finite number", path,
                                            lines[row], c < names.size() ? names[c] : "?", text));
  return value;
}

std::vector<double> CsvTable::numbers(std::string_view name) const {
  const std::size_t c = column(name);
  std::vector<double> values;
  for (std::size_t r = 0; r < rows.size(); ++r) values.push_back(number(r, c));
  return values;
}

namespace {

std::string after_hash(const std::string& text) {
  return text.starts_with(" ") ? text.substr(1) : text;
}

}  // namespace

std::vector<std::string> read_csv_comments(const std::string& path) {
  std::vector<std::string> lines;
  CsvReader(path).next([&](const std::string& text, int) { lines.push_back(after_hash(text)); });
  return lines;
}

CsvTable read_csv_table(const std::string& path) {
  CsvReader reader(path);
  CsvTable table{path, {}, {}, {}, {}};
  auto comment = [&](const std::string& text, int) { table.comments.push_back(after_hash(text)); };
  while (reader.next(comment)) {
    table.rows.push_back(reader.fields());
    table.lines.push_back(reader.line());
  }
  table.names = reader.names();
  if (table.rows.empty()) throw std::invalid_argument(path + ": no rows");
  return table;
}

}  // namespace bumpwave
