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
// In a box (mesh/box_mesh.h) the layer lines its sides and bottom and stretches each axis on its
// own (the Cartesian PML of sw4 and SPECFEM3D): dx~_k/dx_k = s_k = 1 + d_k / (w0 + i w), d_k
// the same profile of the depth into the layer across face k. With q = w0 + i w and e1, e2, e3
// the sum, pair sum and product of the d_k, the mass term (i w)^2 s_1 s_2 s_3 is
//   rho (u'' + e1 u' + (e2 - w0 e1) u + (w0^2 e1 - 2 w0 e2 + e3) L u
//            + (w0^2 e2 - 2 w0 e3) L^2 u + w0^2 e3 L^3 u),   L = 1 / q (a leaky integral),
// and the stress term div(sigma~ det(L) L^-1) with sigma~ = C : sym(grad u L^-1), L = diag s_k.
#include <Eigen/Dense>
#include <limits>
#include <vector>

#include "mesh/hex_mesh.h"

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
  // The box's: on its sides (x = centre.x +- extent.x, y = centre.y +- extent.y) and bottom
  // (z = -extent.z), with the same profile and d0.
  static PerfectlyMatchedLayer design_box(const Eigen::Vector3d& centre,
                                          const Eigen::Vector3d& extent, double thickness,
                                          double fastest_speed, double reflection);

  DomainShape shape = DomainShape::hemisphere;
  Eigen::Vector3d inner_extent = Eigen::Vector3d::Zero();  // box: where the layer starts
  // Box: s_k = 1 + d_k / (w0 + i w), the complex-frequency-shifted layer (Kuzuoglu and Mittra
  // 1996; Komatitsch and Martin 2007): at w -> 0 a real stretch instead of an infinite one, so
  // that the quasi-static field of moving loads reaching the layer stays bounded (the unshifted
  // layer's integrals of a held stress grow without end). w0 = 2 pi (5 Hz), about pi times the
  // loads' dominant frequency as Komatitsch and Martin advise: measured, a held load 2 m from
  // the layer drifts away without bound with 0.2 and 1 Hz, settles with 5 and 20 Hz; waves well
  // below 5 Hz (longer than the box) pass the layer to the dashpots. And at least d0 / 6: with
  // d0 / w0 above about 10 the layer grows without bound late in a run, whatever the mesh and
  // the step (measured on small homogeneous and two-layer boxes: at d0 / w0 = 33 from 0.3 s,
  // at 12.7 slowly from 1 s, at 10 from 2.2 s, at 8 and 6 none over 2.5-3 s; the same at half
  // and a quarter of the step and on cells half as large; docs/validation.md). Thin layers of
  // fast ground have a large d0; the shift then rises with it.
  double frequency_shift = 0;  // w0 [1/s]
  static constexpr double largest_damping_per_shift = 6;
  // The step its node terms allow: d0 dt at most 0.6 (measured: 0.88 grew without bound after
  // 2.5 s where 0.6 and 0.4 decayed on; realistic meshes step at 0.1-0.2 / d0).
  static constexpr double largest_damping_step = 0.6;
  double largest_step() const;  // infinite without a layer
  // Elements of the mesh it leaves plain ground (no stretch, their nodes none of its mass
  // terms): the stiff elements stepped implicitly, whose trapezoidal rule cannot follow the
  // stretched stress's memory (stepping/implicit_elements.h; measured to grow without bound).
  std::vector<char> plain_elements;

  struct Point {
    Eigen::Vector3d direction;                       // sphere: n, outward
    double d = 0, a = 0;                             // sphere [1/s]
    Eigen::Vector3d axes = Eigen::Vector3d::Zero();  // box: d_x, d_y, d_z [1/s]
    // The mass term's coefficients: of u', of u, of int u.
    double damping() const;
    double stiffness() const;
    double integral() const;
    bool inside() const { return d > 0 || axes.maxCoeff() > 0; }
  };
  Point at(const Eigen::Vector3d& x) const;  // nothing inside R0 (or the box's inner extent)
  bool active() const { return thickness > 0; }
  bool axis_aligned() const { return shape == DomainShape::box; }
};

}  // namespace soil
