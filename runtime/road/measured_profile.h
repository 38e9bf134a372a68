#pragma once
// A measured profile from a CSV file of (distance [m], height [m]) rows, linear between
// points, zero before the first and after the last. Distances must increase; every problem
// is reported with the file and line.
#include <string>
#include <vector>

#include "road/road_profile.h"

namespace bumpwave {

class MeasuredProfile final : public RoadProfile {
 public:
  static MeasuredProfile from_file(const std::string& path, double offset);
  MeasuredProfile(std::vector<double> distance, std::vector<double> height);
  double height(double s) const override;
  double slope(double s) const override;
  double first() const { return s_.front(); }
  double last() const { return s_.back(); }

 private:
  std::vector<double> s_, z_;
  std::size_t segment(double s) const;  // i with s_[i] <= s < s_[i+1]
};

}  // namespace bumpwave
