#include "road/measured_profile.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bumpwave {

MeasuredProfile MeasuredProfile::from_file(const std::string& path, double offset) {
  constexpr std::size_t max_points = 1'000'000;
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw std::invalid_argument(fmt::format("{}: is a directory, not a profile file", path));
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot open profile file", path));
  std::vector<double> s, z;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double distance, height;
    std::string rest;
    if (!(fields >> distance >> height) || (fields >> rest)) {
      // A header row: the first line, starting with a name, not a number.
      const auto first = line.find_first_not_of(" \t");
      if (s.empty() && number == 1 && first != std::string::npos &&
          std::isalpha(static_cast<unsigned char>(line[first])))
        continue;
      throw std::invalid_argument(
          fmt::format("{}:{}: expected two numbers: distance, height", path, number));
    }
    if (!std::isfinite(distance) || !std::isfinite(height))
      throw std::invalid_argument(
          fmt::format("{}:{}: distance and height must be finite", path, number));
    if (std::abs(height) > 0.5)
      throw std::invalid_argument(
          fmt::format("{}:{}: height {} m: must lie within -0.5 to 0.5 m (about a tyre's radius)",
                      path, number, height));
    if (s.size() >= max_points)
      throw std::invalid_argument(fmt::format(
          "{}:{}: more than {} points (a point every centimetre over 10 km); thin the profile",
          path, number, max_points));
    if (!s.empty() && !(distance + offset > s.back()))
      throw std::invalid_argument(
          fmt::format("{}:{}: distance {} does not increase", path, number, distance));
    s.push_back(distance + offset), z.push_back(height);
  }
  if (s.size() < 2) throw std::invalid_argument(fmt::format("{}: needs at least two points", path));
  return MeasuredProfile(std::move(s), std::move(z));
}

MeasuredProfile::MeasuredProfile(std::vector<double> distance, std::vector<double> height)
    : s_(std::move(distance)), z_(std::move(height)) {}

std::size_t MeasuredProfile::segment(double s) const {
  return static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
}

double MeasuredProfile::height(double s) const {
  if (s < s_.front() || s >= s_.back()) return 0;
  const std::size_t i = segment(s);
  return z_[i] + (z_[i + 1] - z_[i]) * (s - s_[i]) / (s_[i + 1] - s_[i]);
}

double MeasuredProfile::slope(double s) const {
  if (s < s_.front() || s >= s_.back()) return 0;
  const std::size_t i = segment(s);
  return (z_[i + 1] - z_[i]) / (s_[i + 1] - s_[i]);
}

}  // namespace bumpwave
