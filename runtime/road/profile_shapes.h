#pragma once
// Closed-form road shapes, each with its exact height and slope. Positions s are along the
// road (ground x); each shape is zero outside [start, end()].
#include <vector>

#include "road/road_profile.h"

namespace bumpwave {

// Trapezoidal plateau: ramp up over `ramp_up`, flat `plateau`, ramp down over `ramp_down`.
class TrapezoidBump final : public RoadProfile {
 public:
  TrapezoidBump(double start, double height, double ramp_up, double plateau, double ramp_down);
  double height(double s) const override;
  double slope(double s) const override;
  double start() const { return start_; }
  double end() const { return start_ + up_ + plateau_ + down_; }

 private:
  double start_, h_, up_, plateau_, down_;
};

// Half-sine bump z = h sin(pi (s - start) / length).
class HalfSineBump final : public RoadProfile {
 public:
  HalfSineBump(double start, double height, double length);
  double height(double s) const override;
  double slope(double s) const override;

 private:
  double start_, h_, l_;
};

// Circular-arc hump of chord `length` and height h.
class CircularHump final : public RoadProfile {
 public:
  CircularHump(double start, double height, double length);
  double height(double s) const override;
  double slope(double s) const override;

 private:
  double centre_, half_, radius_, drop_;
};

// A step of height h at `start` (negative: a step down); with `length` > 0, a rectangular
// cleat that ends there.
class StepOrCleat final : public RoadProfile {
 public:
  StepOrCleat(double start, double height, double length);
  double height(double s) const override;
  double slope(double) const override { return 0; }

 private:
  double start_, h_, l_;
};

// A profile scaled by a constant factor (a lateral shape's share under one tyre).
class ScaledProfile final : public RoadProfile {
 public:
  ScaledProfile(std::shared_ptr<const RoadProfile> p, double factor)
      : p_(std::move(p)), factor_(factor) {}
  double height(double s) const override { return factor_ * p_->height(s); }
  double slope(double s) const override { return factor_ * p_->slope(s); }

 private:
  std::shared_ptr<const RoadProfile> p_;
  double factor_;
};

// The sum of several profiles.
class ProfileSum final : public RoadProfile {
 public:
  void add(std::shared_ptr<const RoadProfile> p) { parts_.push_back(std::move(p)); }
  double height(double s) const override;
  double slope(double s) const override;

 private:
  std::vector<std::shared_ptr<const RoadProfile>> parts_;
};

}  // namespace bumpwave
