#include "elements/axial_element.h"

#include <stdexcept>

namespace bumpwave {

std::unique_ptr<AxialElement> AxialElement::between_points(std::string name, FrameRef a, FrameRef b,
                                                           double length0,
                                                           std::unique_ptr<AxialLaw> law) {
  std::unique_ptr<AxialElement> e(new AxialElement);
  e->name_ = std::move(name);
  e->a_ = a, e->b_ = b, e->length0_ = length0, e->law_ = std::move(law);
  return e;
}

std::unique_ptr<AxialElement> AxialElement::along_axis(std::string name, FrameRef a, FrameRef b,
                                                       const Eigen::Vector3d& axis, double length0,
                                                       std::unique_ptr<AxialLaw> law) {
  if (std::abs(axis.norm() - 1.0) > 1e-12)
    throw std::invalid_argument(name + ": the strut axis must be a unit vector");
  auto e = between_points(std::move(name), a, b, length0, std::move(law));
  e->body_axis_ = true;
  e->axis_ = axis;
  return e;
}

double AxialElement::extension(const Kinematics& k) const {
  const Eigen::Vector3d r = b_.in(k).p - a_.in(k).p;
  if (body_axis_) return (k.bodies[a_.body].R * axis_).dot(r) - length0_;
  return r.norm() - length0_;
}

ElementOutput AxialElement::apply(const Kinematics& k, double, BodyEfforts& efforts) const {
  const FrameKinematics &A = a_.in(k), &B = b_.in(k);
  const Eigen::Vector3d r = B.p - A.p, rd = B.v - A.v;
  Eigen::Vector3d u;
  double extension, rate;
  if (body_axis_) {
    u = k.bodies[a_.body].R * axis_;
    const Eigen::Vector3d ud = k.bodies[a_.body].w.cross(u);
    extension = u.dot(r) - length0_;
    rate = u.dot(rd) + ud.dot(r);
  } else {
    const double length = r.norm();
    if (length < 1e-12) throw std::runtime_error(name_ + ": its two ends coincide");
    u = r / length;
    extension = length - length0_;
    rate = u.dot(rd);
  }
  const double N = law_->force(extension, rate);
  efforts.add_force(k, b_, N * u);
  efforts.add_force(k, a_, -N * u);
  // A guided strut's ends need not lie on one line along u: its guide, fixed in A's body,
  // takes the couple of the two forces, so the element's work is N de and the pair's net
  // moment zero (without it the element would create angular momentum).
  if (body_axis_) efforts.moment[a_.body] -= r.cross(N * u);
  return {N, N * rate};
}

}  // namespace bumpwave
