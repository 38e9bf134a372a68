// The infinite elements on the spherical border against the strain energy of 1/r fields
// outside a hemisphere in closed form (stepping from the static state they give:
// spectral_elements_test.cpp).
#include "boundary/infinite_element.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "mesh/hemisphere_mesh.h"

using namespace soil;

namespace {

const double cs = 200, nu = 1.0 / 3.0, rho = 1800;
const Material ground{cs, Material::pressure_speed_from(cs, nu), rho, 0.0};

HexMesh hemisphere(double radius, double size) {
  MeshSpec s;
  s.radius = radius, s.element_size = size;
  return make_hemisphere_mesh(s);
}

// u^T K u over the border's nodes for the nodal field `at` (displacement of a border point).
template <class Field>
double energy_twice(const HexMesh& mesh, Field at) {
  const Eigen::SparseMatrix<double> K = infinite_elements(mesh, SoilProfile({}, ground));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(K.rows());
  for (const BorderFace& f : mesh.border)
    for (int n : f.nodes) u.segment<3>(3 * n) = at(mesh.nodes[n] - mesh.centre);
  return u.dot(K * u);
}

}  // namespace

TEST_CASE("infinite elements: the strain energy of 1/r fields outside a hemisphere") {
  // Outside r = R below the surface, u = U R / r e (a fixed direction e) stores
  // pi R (lambda + 4 G) U^2 / 3, and the radial u = U R / r e_r stores pi R (lambda + 6 G) U^2:
  // twice those are u^T K u. The faces are flat and the radial field is interpolated between
  // nodes, so the error falls as (h / R)^2 (measured: 0.035 -> 0.007 % for the fixed
  // direction, 2.7 -> 0.7 % for the radial field, from 1 m to 0.5 m cells at R = 6 m).
  const double R = 6, U = 1e-3, G = ground.shear_modulus(), lambda = ground.lame_lambda();
  const double pi = std::numbers::pi;
  const double fixed_exact = 2 * pi * R * (lambda + 4 * G) * U * U / 3,
               radial_exact = 2 * pi * R * (lambda + 6 * G) * U * U;
  const HexMesh coarse = hemisphere(R, 1.0), fine = hemisphere(R, 0.5);
  auto check = [&](const char* name, auto field, double exact) {
    const double e_coarse = std::abs(energy_twice(coarse, field) / exact - 1),
                 e_fine = std::abs(energy_twice(fine, field) / exact - 1);
    INFO(name << ": relative error " << e_coarse << " (1 m cells) -> " << e_fine << " (0.5 m)");
    CHECK(e_fine < 0.01);
    CHECK(e_fine < e_coarse / 3);
  };
  for (const Eigen::Vector3d& e : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0)})
    check(
        "fixed direction", [&](const Eigen::Vector3d&) -> Eigen::Vector3d { return U * e; },
        fixed_exact);
  check(
      "radial", [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return U * p.normalized(); },
      radial_exact);
}

TEST_CASE("infinite elements: a face numbered inward, or not seen from the pole, is refused") {
  FaceNodes face;
  face << 1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1;  // on x = 1, normal +x as numbered
  const ElasticityAt D = [](const Eigen::Vector3d&) { return isotropic_elasticity(1, 1); };
  CHECK_NOTHROW(infinite_element_stiffness(face, Eigen::Vector3d::Zero(), D));
  CHECK_THROWS_AS(infinite_element_stiffness(face, Eigen::Vector3d(2, 0, 0), D),
                  std::invalid_argument);
  face.row(1).swap(face.row(3));
  CHECK_THROWS_AS(infinite_element_stiffness(face, Eigen::Vector3d::Zero(), D),
                  std::invalid_argument);
}
