#pragma once
// A face of the mesh on the free surface (z = 0, or an embankment's or cutting's crest, floor
// and slopes): where the tyre patches' loads are integrated, receivers read and the surface
// snapshots taken. Seen from above the faces tile the box's plan once.
#include <Eigen/Dense>
#include <array>

namespace soil {

struct SurfaceFace {
  std::array<int, 4> nodes;               // counter-clockwise seen from above
  std::array<Eigen::Vector2d, 4> corner;  // their (x, y)
};

}  // namespace soil
