#pragma once
// Boussinesq's settlement as a check of a mesh's static state: a 10 kN load on a 0.3 m square
// at the origin of an elastic half-space (c_s 200, nu 1/3, rho 1800), solved with the
// infinite elements on the mesh's border, against w(r) = P (1 - nu) / (2 pi G r) at (r, 0.1).
#include <cmath>
#include <numbers>
#include <vector>

#include "loads/surface_load.h"
#include "stepping/ground_model.h"
#include "stepping/static_solve.h"

namespace soil::testing {

struct Settlement {
  double r, computed, boussinesq;  // [m], [m], [m]
};

inline std::vector<Settlement> boussinesq_settlements(NodalMesh mesh,
                                                      const std::vector<double>& radii) {
  const Material elastic{200, Material::pressure_speed_from(200, 1.0 / 3.0), 1800, 0.0};
  const GroundModel model(std::move(mesh), SoilProfile({}, elastic), 50);
  SurfaceLoadIntegrator surface(model.mesh().hex.surface);
  surface.use_gll_faces(model.mesh().surface_nodes, model.mesh().basis);
  CaseMatrix f = CaseMatrix::Zero(model.dofs(), 1);
  const double P = 10e3, G = elastic.shear_modulus(), nu = 1.0 / 3.0;
  surface.add({0, 0, 0.15, 0.15, P, 0, 0}, f.col(0));
  const CaseMatrix u = solve_static(model, f);
  std::vector<Settlement> out;
  std::vector<int> nodes;
  std::vector<double> values;
  for (double r : radii) {
    double xi = 0, eta = 0;
    const int face = surface.locate({r, 0.1}, xi, eta);
    surface.shape(face, xi, eta, nodes, values);
    double w = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) w -= values[k] * u(3 * nodes[k] + 2, 0);
    out.push_back({r, w, P * (1 - nu) / (2 * std::numbers::pi * G * std::hypot(r, 0.1))});
  }
  return out;
}

}  // namespace soil::testing
