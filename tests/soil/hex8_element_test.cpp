// The hexahedron against closed forms: rigid-body modes, a uniform strain field (patch
// test), the mass of a distorted element, and the stiffness of a cube in uniaxial strain.
#include "mesh/hex8_element.h"

#include <catch2/catch.hpp>

using namespace soil;

namespace {

ElementNodes unit_cube() {
  ElementNodes x;
  x << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  return x;
}

// A general trilinear map of the cube: sheared, stretched, one corner pulled out.
ElementNodes distorted() {
  ElementNodes x = unit_cube();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = x.row(i);
    x.row(i) = Eigen::Vector3d(2 * p.x() + 0.3 * p.z(), 1.5 * p.y() + 0.1 * p.x(),
                               0.8 * p.z() - 0.2 * p.y());
  }
  x.row(6) += Eigen::RowVector3d(0.2, 0.1, 0.15);
  return x;
}

}  // namespace

TEST_CASE("hex8: six rigid-body modes give no force") {
  const ElementNodes x = distorted();
  const ElementMatrix K = hex8_stiffness(x, isotropic_elasticity(2e8, 7e7));
  Eigen::SelfAdjointEigenSolver<ElementMatrix> eig(K);
  const double largest = eig.eigenvalues().maxCoeff();
  int zero = 0;
  for (int i = 0; i < 24; ++i) zero += std::abs(eig.eigenvalues()[i]) < 1e-9 * largest;
  CHECK(zero == 6);
  CHECK(eig.eigenvalues().minCoeff() > -1e-9 * largest);
  // A rotation about z: u = w x p.
  Eigen::Matrix<double, 24, 1> u;
  for (int i = 0; i < 8; ++i)
    u.segment<3>(3 * i) = Eigen::Vector3d(0, 0, 1e-3).cross(Eigen::Vector3d(x.row(i)));
  CHECK((K * u).norm() < 1e-9 * largest * u.norm());
}

TEST_CASE("hex8: a linear displacement field gives its exact uniform strain (patch test)") {
  const ElementNodes x = distorted();
  // u = E p with a constant displacement gradient E.
  Eigen::Matrix3d E;
  E << 1e-3, 2e-4, -1e-4, 5e-4, -3e-4, 1e-4, 0, 2e-4, 4e-4;
  Eigen::Matrix<double, 24, 1> u;
  for (int i = 0; i < 8; ++i) u.segment<3>(3 * i) = E * Eigen::Vector3d(x.row(i));
  const Eigen::Matrix3d strain = 0.5 * (E + E.transpose());
  Eigen::Matrix<double, 6, 1> expected_strain;
  expected_strain << strain(0, 0), strain(1, 1), strain(2, 2), 2 * strain(1, 2), 2 * strain(0, 2),
      2 * strain(0, 1);
  for (double xi : {-0.7, 0.1, 0.9}) {
    const auto B = hex8_strain_matrix(x, xi, -0.3, 0.5, nullptr);
    CHECK((B * u - expected_strain).norm() < 1e-12);
  }
}

TEST_CASE("hex8: lumped masses add up to the element's mass") {
  const ElementNodes x = distorted();
  // Volume of the trilinear element by a fine midpoint rule on its Jacobian.
  double volume = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        double det = 0;
        hex8_strain_matrix(x, -1 + (2 * i + 1.0) / n, -1 + (2 * j + 1.0) / n,
                           -1 + (2 * k + 1.0) / n, &det);
        volume += det * 8.0 / (n * n * n);
      }
  const auto m = hex8_lumped_mass(x, 1800);
  CHECK(m.sum() == Approx(1800 * volume).epsilon(1e-6));
  CHECK(m.minCoeff() > 0);
}

TEST_CASE("hex8: a unit cube in uniaxial strain carries (lambda + 2 mu) on its face") {
  const double lambda = 2e8, mu = 7e7;
  const ElementMatrix K = hex8_stiffness(unit_cube(), isotropic_elasticity(lambda, mu));
  // Top face moved up by 1e-3 with lateral motion held: sigma_zz = (lambda + 2 mu) 1e-3 on 1 m^2.
  Eigen::Matrix<double, 24, 1> u = Eigen::Matrix<double, 24, 1>::Zero();
  for (int i = 4; i < 8; ++i) u[3 * i + 2] = 1e-3;
  const Eigen::Matrix<double, 24, 1> f = K * u;
  double top = 0;
  for (int i = 4; i < 8; ++i) top += f[3 * i + 2];
  CHECK(top == Approx((lambda + 2 * mu) * 1e-3));
}
