#pragma once
// An element that acts along one line between two frames A and B, with a force law N(e, edot).
// The line is either the line through A and B (a spring between two points), or a direction
// fixed in A's body (a suspension strut guided by its linkage, which takes the couple when the
// ends are offset across u). N pushes B along +u and A along -u, u the line's unit vector from
// A towards B; its work is N de, so the element is conservative.
#include <Eigen/Dense>
#include <memory>

#include "elements/axial_law.h"
#include "force_element.h"

namespace bumpwave {

class AxialElement final : public ForceElement {
 public:
  // Along the line through A and B; e = |pB - pA| - length0.
  static std::unique_ptr<AxialElement> between_points(std::string name, FrameRef a, FrameRef b,
                                                      double length0,
                                                      std::unique_ptr<AxialLaw> law);
  // Along `axis` (unit, in A's body axes); e = u . (pB - pA) - length0.
  static std::unique_ptr<AxialElement> along_axis(std::string name, FrameRef a, FrameRef b,
                                                  const Eigen::Vector3d& axis, double length0,
                                                  std::unique_ptr<AxialLaw> law);

  const std::string& name() const override { return name_; }
  // The extension e at the kinematics `k` (zero at the reference length).
  double extension(const Kinematics& k) const;
  ElementOutput apply(const Kinematics& k, double t, BodyEfforts& efforts) const override;

 private:
  AxialElement() = default;
  std::string name_;
  FrameRef a_, b_;
  bool body_axis_ = false;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  double length0_ = 0;
  std::unique_ptr<AxialLaw> law_;
};

}  // namespace bumpwave
