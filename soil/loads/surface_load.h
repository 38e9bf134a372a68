#pragma once
// Tyre loads onto the ground surface: a contact patch (a rectangle |x - xc| <= a,
// |y - yc| <= b) with a pressure parabolic along the travel and uniform across, plus uniform
// horizontal tractions, integrated consistently onto the nodes of the surface faces under
// it. Patches are smaller than elements and move continuously: quadrature points are placed
// on the patch, each locates its face, so nodal forces change smoothly with the position
// (shape functions are continuous across faces) and never jump from node to node.
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <vector>

#include "mesh/gll_basis.h"
#include "mesh/surface_face.h"

namespace soil {

// Nodal forces (3 per node), possibly a column of a row-major matrix of load cases.
using NodalForces = Eigen::Ref<Eigen::VectorXd, 0, Eigen::InnerStride<>>;

struct PatchLoad {
  double x, y;        // centre [m]
  double a, b;        // half-length along x, half-width along y [m]
  double fz, fx, fy;  // resultant forces on the ground [N], fz > 0 pressing down
};

class SurfaceLoadIntegrator {
 public:
  // On a half mesh cut at y = symmetry_plane, the parts of patches beyond the plane are left
  // to the mirrored half (a patch on the plane puts half its load on this side).
  explicit SurfaceLoadIntegrator(std::vector<SurfaceFace> faces, int points_per_direction = 8,
                                 std::optional<double> symmetry_plane = std::nullopt);

  // Adds the patch's nodal forces to `forces` (ux, uy, uz per node; z up). Throws
  // std::invalid_argument if part of the patch lies outside the surface mesh.
  void add(const PatchLoad& load, NodalForces forces) const;

  // The face under (x, y) and the natural coordinates there; -1 when outside. Face `hint` is
  // tried first (a neighbouring point's).
  int locate(const Eigen::Vector2d& point, double& xi, double& eta, int hint = -1) const;

  // Spectral elements: each face's (p+1)^2 GLL nodes (i + (p+1) j at the basis points
  // (x_i, x_j) of the face's coordinates); loads and receivers then use the tensor Lagrange
  // basis instead of the bilinear one.
  void use_gll_faces(std::vector<std::vector<int>> face_nodes, GllBasis basis);
  // The nodes of face f and their shape functions' values at (xi, eta).
  void shape(int face, double xi, double eta, std::vector<int>& nodes,
             std::vector<double>& values) const;

 private:
  // True when face f holds p (its natural coordinates then in xi, eta).
  bool natural_coordinates(int f, const Eigen::Vector2d& p, double& xi, double& eta) const;

  std::vector<SurfaceFace> faces_;
  std::optional<double> symmetry_plane_;
  std::vector<double> gauss_points_, gauss_weights_;  // on [-1, 1]
  // A uniform bucket grid over the faces' bounding box, for locating points.
  Eigen::Vector2d origin_;
  double cell_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<int>> buckets_;
  std::vector<Eigen::Vector4d> bounds_;  // each face's x_min, y_min, x_max, y_max (padded)
  // A parallelogram's map is affine, x = centre + A (xi, eta): its inverse, no Newton.
  struct AffineInverse {
    bool affine = false;
    Eigen::Vector2d centre;
    Eigen::Matrix2d inverse;
  };
  std::vector<AffineInverse> affine_;
  std::vector<std::vector<int>> spectral_nodes_;  // empty: bilinear faces
  GllBasis basis_;
  std::vector<double> lagrange_scale_;  // 1 / prod_{m != j} (x_j - x_m), per GLL point j
};

}  // namespace soil
