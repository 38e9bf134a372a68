#include "road/profile_shapes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bumpwave {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(what) + " must be positive and finite");
}
void require_non_negative(double value, const char* what) {
  if (!(value >= 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(what) + " must be non-negative and finite");
}

}  // namespace

TrapezoidBump::TrapezoidBump(double start, double height, double ramp_up, double plateau,
                             double ramp_down)
    : start_(start), h_(height), up_(ramp_up), plateau_(plateau), down_(ramp_down) {
  require_positive(ramp_up, "trapezoid: ramp_up");
  require_positive(ramp_down, "trapezoid: ramp_down");
  require_non_negative(plateau, "trapezoid: plateau");
}

double TrapezoidBump::height(double s) const {
  const double u = s - start_;
  if (u <= 0 || u >= up_ + plateau_ + down_) return 0;
  if (u < up_) return h_ * u / up_;
  if (u <= up_ + plateau_) return h_;
  return h_ * (up_ + plateau_ + down_ - u) / down_;
}

double TrapezoidBump::slope(double s) const {
  const double u = s - start_;
  if (u <= 0 || u >= up_ + plateau_ + down_) return 0;
  if (u < up_) return h_ / up_;
  if (u <= up_ + plateau_) return 0;
  return -h_ / down_;
}

HalfSineBump::HalfSineBump(double start, double height, double length)
    : start_(start), h_(height), l_(length) {
  require_positive(length, "half-sine: length");
}

double HalfSineBump::height(double s) const {
  const double u = s - start_;
  return (u <= 0 || u >= l_) ? 0 : h_ * std::sin(std::numbers::pi * u / l_);
}

double HalfSineBump::slope(double s) const {
  const double u = s - start_;
  return (u <= 0 || u >= l_) ? 0 : h_ * std::numbers::pi / l_ * std::cos(std::numbers::pi * u / l_);
}

CircularHump::CircularHump(double start, double height, double length) {
  require_positive(length, "circular hump: length");
  require_positive(height, "circular hump: height");
  half_ = length / 2;
  centre_ = start + half_;
  radius_ = (half_ * half_ + height * height) / (2 * height);
  drop_ = radius_ - height;
}

double CircularHump::height(double s) const {
  const double u = s - centre_;
  return std::abs(u) >= half_ ? 0 : std::sqrt(radius_ * radius_ - u * u) - drop_;
}

double CircularHump::slope(double s) const {
  const double u = s - centre_;
  return std::abs(u) >= half_ ? 0 : -u / std::sqrt(radius_ * radius_ - u * u);
}

StepOrCleat::StepOrCleat(double start, double height, double length)
    : start_(start), h_(height), l_(length) {
  require_non_negative(length, "step: length");
}

double StepOrCleat::height(double s) const {
  if (s < start_) return 0;
  return (l_ > 0 && s >= start_ + l_) ? 0 : h_;
}

double ProfileSum::height(double s) const {
  double z = 0;
  for (const auto& p : parts_) z += p->height(s);
  return z;
}

double ProfileSum::slope(double s) const {
  double z = 0;
  for (const auto& p : parts_) z += p->slope(s);
  return z;
}

}  // namespace bumpwave
