#pragma once
// Force laws of elements that act along one line: N(e, edot) from the extension e (from the
// reference length) and its rate. N > 0 pushes the two ends apart (compression positive).
#include <memory>
#include <string>
#include <vector>

namespace bumpwave {

class AxialLaw {
 public:
  virtual ~AxialLaw() = default;
  virtual double force(double extension, double rate) const = 0;
};

// y(x) through the origin: a line of given slope, or piecewise linear through (x, y) points
// (x increasing), extrapolated with the end segments' slopes.
class ResponseCurve {
 public:
  static ResponseCurve linear(double slope) { return ResponseCurve({0.0, 1.0}, {0.0, slope}); }
  // Throws std::invalid_argument naming `what` unless x increases and every value is finite.
  static ResponseCurve table(std::vector<double> x, std::vector<double> y, const std::string& what);
  double operator()(double x) const;

 private:
  ResponseCurve(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)), y_(std::move(y)) {}
  std::vector<double> x_, y_;
};

// N = preload + F(d) + D(ddot) in terms of the compression d = -e: a spring of force-deflection
// curve F and a damper of force-velocity curve D in parallel (the model file's spring_damper).
class SpringDamper final : public AxialLaw {
 public:
  SpringDamper(ResponseCurve spring, ResponseCurve damper, double preload)
      : spring_(std::move(spring)), damper_(std::move(damper)), preload_(preload) {}
  double force(double e, double ed) const override { return preload_ + spring_(-e) + damper_(-ed); }

 private:
  ResponseCurve spring_, damper_;
  double preload_;
};

// N = preload - k e - c edot: a linear spring and a viscous damper in parallel.
inline std::unique_ptr<SpringDamper> linear_spring_damper(double stiffness, double damping,
                                                          double preload = 0) {
  return std::make_unique<SpringDamper>(ResponseCurve::linear(stiffness),
                                        ResponseCurve::linear(damping), preload);
}

// A one-sided stop: no force until the compression exceeds the gap, then
// N = k (compression - gap) + c compression rate, never pulling.
class BumpStop final : public AxialLaw {
 public:
  BumpStop(double gap, double stiffness, double damping) : gap_(gap), k_(stiffness), c_(damping) {}
  double force(double e, double ed) const override;

 private:
  double gap_, k_, c_;
};

}  // namespace bumpwave
