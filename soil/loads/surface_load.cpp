#include "loads/surface_load.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {
namespace {

// Gauss-Legendre points and weights on [-1, 1] by Newton on the Legendre polynomial.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n), w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int k = 0; k < 100; ++k) {
      double p0 = 1, p1 = t;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2 * j - 1) * t * p1 - (j - 1) * p0) / j;
        p0 = p1, p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-15) break;
    }
    x[i] = t, w[i] = 2 / ((1 - t * t) * dp * dp);
  }
}

Eigen::Vector4d bilinear(double xi, double eta) {
  return 0.25 * Eigen::Vector4d((1 - xi) * (1 - eta), (1 + xi) * (1 - eta), (1 + xi) * (1 + eta),
                                (1 - xi) * (1 + eta));
}

}  // namespace

SurfaceLoadIntegrator::SurfaceLoadIntegrator(std::vector<SurfaceFace> faces, int points,
                                             std::optional<double> symmetry_plane)
    : faces_(std::move(faces)), symmetry_plane_(symmetry_plane) {
  if (faces_.empty()) throw std::invalid_argument("surface load: no surface faces");
  gauss_legendre(points, gauss_points_, gauss_weights_);
  Eigen::Vector2d lo = faces_[0].corner[0], hi = lo;
  double size = 0;
  for (const auto& f : faces_)
    for (const auto& c : f.corner) {
      lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
      size = std::max(size, (c - f.corner[0]).norm());
    }
  cell_ = std::max(size, 1e-9);
  origin_ = lo;
  columns_ = static_cast<int>((hi.x() - lo.x()) / cell_) + 1;
  rows_ = static_cast<int>((hi.y() - lo.y()) / cell_) + 1;
  buckets_.assign(static_cast<std::size_t>(columns_ * rows_), {});
  for (int i = 0; i < static_cast<int>(faces_.size()); ++i) {
    Eigen::Vector2d a = faces_[i].corner[0], b = a;
    for (const auto& c : faces_[i].corner) a = a.cwiseMin(c), b = b.cwiseMax(c);
    const double pad = 1e-9 * cell_;
    bounds_.emplace_back(a.x() - pad, a.y() - pad, b.x() + pad, b.y() + pad);
    const auto& x = faces_[i].corner;
    AffineInverse map;
    map.affine = (x[0] + x[2] - x[1] - x[3]).norm() <= 1e-12 * cell_;
    map.centre = 0.25 * (x[0] + x[1] + x[2] + x[3]);
    Eigen::Matrix2d A;
    A.col(0) = 0.25 * (-x[0] + x[1] + x[2] - x[3]);
    A.col(1) = 0.25 * (-x[0] - x[1] + x[2] + x[3]);
    map.inverse = A.inverse();
    affine_.push_back(map);
    const int c0 = static_cast<int>((a.x() - lo.x()) / cell_),
              c1 = static_cast<int>((b.x() - lo.x()) / cell_);
    const int r0 = static_cast<int>((a.y() - lo.y()) / cell_),
              r1 = static_cast<int>((b.y() - lo.y()) / cell_);
    for (int r = r0; r <= std::min(r1, rows_ - 1); ++r)
      for (int c = c0; c <= std::min(c1, columns_ - 1); ++c)
        buckets_[static_cast<std::size_t>(r * columns_ + c)].push_back(i);
  }
}

bool SurfaceLoadIntegrator::natural_coordinates(int f, const Eigen::Vector2d& p, double& xi,
                                                double& eta) const {
  // A face's bilinear map keeps its points inside its corners' box: most candidates are
  // refused by it before Newton (the patches' quadrature had spent 20 % of a case here).
  const Eigen::Vector4d& box = bounds_[f];
  if (p.x() < box[0] || p.y() < box[1] || p.x() > box[2] || p.y() > box[3]) return false;
  const auto& x = faces_[f].corner;
  // Newton on the bilinear map x(xi, eta) = p; one exact step on a parallelogram.
  double s = 0, t = 0;
  if (affine_[f].affine) {
    const Eigen::Vector2d st = affine_[f].inverse * (p - affine_[f].centre);
    s = st.x(), t = st.y();
  }
  for (int k = 0; k < 20 && !affine_[f].affine; ++k) {
    const Eigen::Vector4d N = bilinear(s, t);
    Eigen::Vector2d g = -p;
    for (int i = 0; i < 4; ++i) g += N[i] * x[i];
    Eigen::Matrix2d J;
    J.col(0) = 0.25 * (-(1 - t) * x[0] + (1 - t) * x[1] + (1 + t) * x[2] - (1 + t) * x[3]);
    J.col(1) = 0.25 * (-(1 - s) * x[0] - (1 + s) * x[1] + (1 + s) * x[2] + (1 - s) * x[3]);
    const Eigen::Vector2d step = J.inverse() * g;
    s -= step.x(), t -= step.y();
    if (step.norm() < 1e-14) break;
  }
  if (std::abs(s) > 1 + 1e-10 || std::abs(t) > 1 + 1e-10) return false;
  xi = std::clamp(s, -1.0, 1.0), eta = std::clamp(t, -1.0, 1.0);
  return true;
}

int SurfaceLoadIntegrator::locate(const Eigen::Vector2d& p, double& xi, double& eta,
                                  int hint) const {
  if (hint >= 0 && natural_coordinates(hint, p, xi, eta)) return hint;
  const int c = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int r = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  if (c < 0 || r < 0 || c >= columns_ || r >= rows_) return -1;
  for (int f : buckets_[static_cast<std::size_t>(r * columns_ + c)])
    if (natural_coordinates(f, p, xi, eta)) return f;
  return -1;
}

void SurfaceLoadIntegrator::add(const PatchLoad& load, NodalForces forces) const {
  if (!(load.a > 0) || !(load.b > 0))
    throw std::invalid_argument("surface load: patch sizes must be positive");
  // Pressure p(u) = p0 (1 - u^2) with u = (x - xc)/a: resultant (4/3) p0 a (2b) = fz.
  const double p0 = load.fz / (8.0 / 3.0 * load.a * load.b);
  const double tx = load.fx / (4 * load.a * load.b), ty = load.fy / (4 * load.a * load.b);
  const std::size_t n = gauss_points_.size();
  std::vector<int> nodes;
  std::vector<double> values;
  int face = -1;  // the last point's: its neighbour on the patch is most often on it too
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double u = gauss_points_[i], v = gauss_points_[j];
      const double area = gauss_weights_[i] * gauss_weights_[j] * load.a * load.b;
      const Eigen::Vector2d point(load.x + u * load.a, load.y + v * load.b);
      if (symmetry_plane_ && point.y() < *symmetry_plane_) continue;
      double xi = 0, eta = 0;
      const int f = locate(point, xi, eta, face);
      if (f < 0)
        throw std::invalid_argument(
            fmt::format("surface load: the patch at ({:.3f}, {:.3f}) m leaves the surface mesh",
                        load.x, load.y));
      face = f;
      shape(f, xi, eta, nodes, values);
      const Eigen::Vector3d traction(tx, ty, -p0 * (1 - u * u));  // on the ground, z up
      for (std::size_t k = 0; k < nodes.size(); ++k)
        forces.segment<3>(3 * nodes[k]) += values[k] * area * traction;
    }
}

void SurfaceLoadIntegrator::use_gll_faces(std::vector<std::vector<int>> face_nodes,
                                          GllBasis basis) {
  if (face_nodes.size() != faces_.size())
    throw std::invalid_argument("surface load: one node list per face is needed");
  spectral_nodes_ = std::move(face_nodes);
  basis_ = std::move(basis);
  const int n = basis_.order + 1;
  lagrange_scale_.assign(static_cast<std::size_t>(n), 1.0);
  for (int j = 0; j < n; ++j)
    for (int m = 0; m < n; ++m)
      if (m != j) lagrange_scale_[j] /= basis_.points[j] - basis_.points[m];
}

void SurfaceLoadIntegrator::shape(int f, double xi, double eta, std::vector<int>& nodes,
                                  std::vector<double>& values) const {
  if (spectral_nodes_.empty()) {
    const Eigen::Vector4d N = bilinear(xi, eta);
    nodes.assign(faces_[f].nodes.begin(), faces_[f].nodes.end());
    values.assign(N.data(), N.data() + 4);
    return;
  }
  const int n = basis_.order + 1;
  // The 1D Lagrange polynomials at xi and eta (order <= 10): the products of (x - x_m) before
  // and after j, scaled.
  double a[11], b[11];
  double before_a = 1, before_b = 1;
  for (int j = 0; j < n; ++j) {
    a[j] = before_a, b[j] = before_b;
    before_a *= xi - basis_.points[j], before_b *= eta - basis_.points[j];
  }
  double after_a = 1, after_b = 1;
  for (int j = n - 1; j >= 0; --j) {
    a[j] *= after_a * lagrange_scale_[j], b[j] *= after_b * lagrange_scale_[j];
    after_a *= xi - basis_.points[j], after_b *= eta - basis_.points[j];
  }
  nodes.assign(spectral_nodes_[f].begin(), spectral_nodes_[f].end());
  values.resize(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) values[i + n * j] = a[i] * b[j];
}

}  // namespace soil
