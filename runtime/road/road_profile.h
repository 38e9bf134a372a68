#pragma once
// The road's height along a wheel track, as a function of the distance s along the road
// (the ground x axis), with its exact slope.
#include <memory>

namespace bumpwave {

class RoadProfile {
 public:
  virtual ~RoadProfile() = default;
  virtual double height(double s) const = 0;
  virtual double slope(double s) const = 0;
};

class FlatRoad final : public RoadProfile {
 public:
  double height(double) const override { return 0; }
  double slope(double) const override { return 0; }
};

}  // namespace bumpwave
