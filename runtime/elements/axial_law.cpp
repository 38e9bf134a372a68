#include "elements/axial_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bumpwave {

ResponseCurve ResponseCurve::table(std::vector<double> x, std::vector<double> y,
                                   const std::string& what) {
  if (x.size() != y.size() || x.size() < 2)
    throw std::invalid_argument(what + ": needs two or more (x, y) rows");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument(what + ": row " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw std::invalid_argument(what + ": the first values must increase (row " +
                                  std::to_string(i + 1) + ")");
  }
  return ResponseCurve(std::move(x), std::move(y));
}

double ResponseCurve::operator()(double x) const {
  const auto upper = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
  const std::size_t i = static_cast<std::size_t>(upper - x_.begin());
  const double slope = (y_[i] - y_[i - 1]) / (x_[i] - x_[i - 1]);
  return y_[i - 1] + slope * (x - x_[i - 1]);
}

double BumpStop::force(double e, double ed) const {
  const double closure = -e - gap_;
  if (closure <= 0) return 0;
  return std::max(0.0, k_ * closure - c_ * ed);
}

}  // namespace bumpwave
