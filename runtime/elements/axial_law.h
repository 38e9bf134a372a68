#pragma once
// Force laws of elements that act along one line: N(e, edot) from the extension e (from the
// reference length) and its rate. N > 0 pushes the two ends apart (compression positive).
#include <string>
#include <vector>

namespace bumpwave {

class AxialLaw {
 public:
  virtual ~AxialLaw() = default;
  virtual double force(double extension, double rate) const = 0;
};

// N = preload - k e - c edot: a linear spring and a viscous damper in parallel.
class LinearSpringDamper final : public AxialLaw {
 public:
  LinearSpringDamper(double stiffness, double damping, double preload = 0)
      : k_(stiffness), c_(damping), preload_(preload) {}
  double force(double e, double ed) const override { return preload_ - k_ * e - c_ * ed; }

 private:
  double k_, c_, preload_;
};

// N = preload - F(e) - c edot with F tabulated (extension [m], force [N]), linear between
// points and extrapolated with the end slopes. Extensions must increase.
class TabulatedSpring final : public AxialLaw {
 public:
  TabulatedSpring(std::vector<double> extension, std::vector<double> force, double damping,
                  double preload = 0);
  double force(double e, double ed) const override;

 private:
  std::vector<double> e_, f_;
  double c_, preload_;
};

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
