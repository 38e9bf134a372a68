#pragma once
// A perfectly matched layer in the outer shell of the hemisphere, stretching the radius only
// (Collino and Monk 1998: the PML in curvilinear coordinates): in the frequency domain
//   r~ = r + D(r) / (i w),  D(r) = int_R0^r d,  d(r) = d0 ((r - R0) / L)^2  for r > R0,
// so that dx~/dx = s_r P + s_t Q with P = n n^T, Q = I - P (n the radial direction),
// s_r = 1 + d / (i w) and s_t = r~ / r = 1 + a / (i w), a = D / r. Waves leaving the ground
// decay in it as exp(-int d / c) whatever their frequency, and nothing is reflected at its
// inner face in the continuum. In the time domain (derived in docs/soil-engine.md) the mass
// term becomes  rho (u'' + (d + 2a) u' + (2ad + a^2) u + a^2 d int u)  node by node, and the
// stress term div(sigma~ (s_t^2 P + s_r s_t Q)) with sigma~ = C : sym(grad u (P/s_r + Q/s_t)):
// memory variables per quadrature point (the kernel's layer variant, operator/element_kernel.h).
// The layer ends on the border's dashpots, which take what little is left.
#include <Eigen/Dense>

namespace soil {

struct PerfectlyMatchedLayer {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double inner_radius = 0;  // R0: the layer starts here
  double thickness = 0;     // L = R - R0
  double peak_damping = 0;  // d0 at the border [1/s]

  // d0 for a normal-incidence P-wave reflection `reflection` off the layer's far end (taken
  // with no credit for the dashpots there): d0 = 3 c_p ln(1 / reflection) / (2 L).
  static PerfectlyMatchedLayer design(const Eigen::Vector3d& centre, double radius,
                                      double thickness, double fastest_speed, double reflection);

  struct Point {
    Eigen::Vector3d direction;  // n, outward
    double d = 0, a = 0;        // [1/s]
  };
  Point at(const Eigen::Vector3d& x) const;  // d = a = 0 inside R0
  bool active() const { return thickness > 0; }
};

}  // namespace soil
