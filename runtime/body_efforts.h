#pragma once
// Resultant applied force R_i and moment M_Gi about G, per body (the seed's Eq. 1), as
// force elements and gravity accumulate them.
#include <Eigen/Dense>
#include <vector>

#include "model_interface.h"

namespace bumpwave {

// A frame that forces act at: a body's G frame or a named point, with the body it moves with.
struct FrameRef {
  enum class Kind { body, point } kind = Kind::body;
  int index = 0;  // into Kinematics::bodies or ::points
  int body = 0;   // the body that carries it

  static FrameRef of_body(int body) { return {Kind::body, body, body}; }
  static FrameRef of_point(const ModelDefinition& model, int point) {
    return {Kind::point, point, model.points[point].body};
  }
  const FrameKinematics& in(const Kinematics& k) const {
    return kind == Kind::body ? k.bodies[index] : k.points[index];
  }
};

struct BodyEfforts {
  std::vector<Eigen::Vector3d> force, moment;  // per body, ground axes; moment about G

  explicit BodyEfforts(std::size_t bodies)
      : force(bodies, Eigen::Vector3d::Zero()), moment(bodies, Eigen::Vector3d::Zero()) {}

  void clear() {
    for (auto& f : force) f.setZero();
    for (auto& m : moment) m.setZero();
  }

  // A force F (ground axes) acting at the origin of `at`.
  void add_force(const Kinematics& k, const FrameRef& at, const Eigen::Vector3d& F) {
    add_force_at(k, at.body, at.in(k).p, F);
  }
  // A force F acting on `body` at the ground position `point`.
  void add_force_at(const Kinematics& k, int body, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& F) {
    force[body] += F;
    moment[body] += (point - k.bodies[body].p).cross(F);
  }
};

}  // namespace bumpwave
