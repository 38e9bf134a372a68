#include "parameter_overrides.h"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace bumpwave {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

void assign(const ModelDefinition& model, Eigen::VectorXd& parameters, const std::string& text,
            const std::string& context) {
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw std::invalid_argument(fmt::format("{}: expected name=value, got '{}'", context, text));
  const std::string name = trim(text.substr(0, equals));
  const int index = parameter_index(model, name, context);
  parameters[index] = parse_number(trim(text.substr(equals + 1)), context + ": value of " + name);
}

}  // namespace

double parse_number(const std::string& text, const std::string& context) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("{}: '{}' is not a finite number", context, text));
  return value;
}

int parameter_index(const ModelDefinition& model, const std::string& name,
                    const std::string& context) {
  if (const int i = model.find_parameter(name); i >= 0) return i;
  throw std::invalid_argument(
      fmt::format("{}: unknown parameter '{}' (model {} has: see --list-parameters)", context, name,
                  model.name));
}

void apply_assignment(const ModelDefinition& model, Eigen::VectorXd& parameters,
                      const std::string& assignment) {
  assign(model, parameters, assignment, "--set " + assignment);
}

void apply_parameter_file(const ModelDefinition& model, Eigen::VectorXd& parameters,
                          const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw std::invalid_argument(fmt::format("{}: is a directory, not a parameter file", path));
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(
        fmt::format("{}: cannot open parameter file: {}", path, std::strerror(errno)));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = trim(line.substr(0, line.find('#')));
    if (!line.empty()) assign(model, parameters, line, fmt::format("{}:{}", path, number));
  }
}

}  // namespace bumpwave
