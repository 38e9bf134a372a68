#pragma once
// The one interface behind every force element (springs, dampers, struts, bump stops,
// tyres): efforts at frames from their kinematics. Elements hold no state that changes during
// a run, so evaluating one twice at the same state gives the same answer.
#include <string>
#include <vector>

#include "body_efforts.h"

namespace bumpwave {

struct ElementOutput {
  double force = 0;  // the element's scalar force (compression or normal load positive)
  double power = 0;  // power of its forces on the system, sum of F . v over the frames [W]
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  virtual const std::string& name() const = 0;
  // Adds the element's forces to `efforts` and reports its force and power.
  virtual ElementOutput apply(const Kinematics& k, double t, BodyEfforts& efforts) const = 0;
};

}  // namespace bumpwave
