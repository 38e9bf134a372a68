// The model reader: splits the file into lines, dispatches each statement's keyword to its
// parser (model_statements.h), tracks the open NAME ... end block, and sets the statements
// given once per model (model, gravity, speed).
#include "model_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "line_cursor.h"
#include "model_statements.h"
#include "model_validation.h"

namespace mbsgen {
namespace {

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
    if (block_ != Block::none) return block_statement(keyword, where, line);
    if (keyword == "model") return model_statement(where, line);
    if (keyword == "param") return model_.parameters.push_back(parse_parameter(line));
    if (keyword == "coord") return model_.coordinates.push_back(parse_coordinate(line));
    if (keyword == "body") return open_block(Block::body, model_.bodies, parse_body_start(line));
    if (keyword == "force") return open_block(Block::force, model_.forces, parse_force_start(line));
    if (keyword == "tyre") return open_block(Block::tyre, model_.tyres, parse_tyre_start(line));
    if (keyword == "axle") return model_.axles.push_back(parse_axle(line));
    if (keyword == "gravity") return gravity_statement(where, line);
    if (keyword == "speed") return speed_statement(where, line);
    if (keyword == "require") return model_.requirements.push_back(parse_requirement(where, line));
    throw ModelError(where, "unknown statement '" + keyword +
                                "' (expected model, param, coord, body, force, tyre, axle, "
                                "gravity, speed or require)");
  }

  // The block stays open until its `end`; its statements go to the declaration just added.
  template <typename Declaration>
  void open_block(Block block, std::vector<Declaration>& declarations, Declaration declaration) {
    declarations.push_back(std::move(declaration));
    block_ = block;
  }

  // A statement inside the open block: its `end`, or one of the block's own statements.
  void block_statement(const std::string& keyword, const SourceLocation& where, LineCursor& line) {
    if (keyword == "end") {
      if (!line.at_end()) line.fail("unexpected text after 'end'");
      block_ = Block::none;
    } else if (block_ == Block::body) {
      parse_body_statement(model_.bodies.back(), keyword, where, line);
    } else if (block_ == Block::force) {
      parse_element_field(model_.forces.back().fields, keyword, where, line);
    } else {
      parse_element_field(model_.tyres.back().fields, keyword, where, line);
    }
  }

  void model_statement(const SourceLocation& where, LineCursor& line) {
    if (!model_.name.empty()) throw ModelError(where, "second 'model' statement");
    model_.description = line.take_trailing_string();
    model_.name_where = line.here();
    model_.name = line.identifier("the model's name");
    if (!line.at_end()) line.fail("unexpected text after the model's name");
  }

  void gravity_statement(const SourceLocation& where, LineCursor& line) {
    if (!model_.gravity.text.empty()) throw ModelError(where, "second 'gravity' statement");
    model_.gravity_where = where;
    model_.gravity = line.rest("the acceleration of gravity (along -z), e.g. g");
  }

  void speed_statement(const SourceLocation& where, LineCursor& line) {
    if (!model_.speed.empty()) throw ModelError(where, "second 'speed' statement");
    model_.speed_where = line.here();
    model_.speed = line.identifier("the parameter that is the forward speed");
    if (!line.at_end()) line.fail("unexpected text after the speed parameter");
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
