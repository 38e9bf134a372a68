#pragma once
// A face of the mesh on the free surface z = 0: where the tyre patches' loads are integrated
// and the surface snapshots are read.
#include <Eigen/Dense>
#include <array>

namespace soil {

struct SurfaceFace {
  std::array<int, 4> nodes;               // counter-clockwise seen from above
  std::array<Eigen::Vector2d, 4> corner;  // their (x, y) on the surface z = 0
};

}  // namespace soil
