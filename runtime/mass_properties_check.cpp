#include "mass_properties_check.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace bumpwave {

void check_mass_properties(const ModelDefinition& model, const std::vector<MassProperties>& mass) {
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const std::string_view body = model.bodies[i].name;
    const double m = mass[i].mass;
    if (!std::isfinite(m) || m < 0)
      throw std::invalid_argument(
          fmt::format("body '{}': mass {} kg is not a non-negative number", body, m));
    // A declared mass of zero is a mistake more often than a massless body (omit `mass`).
    if (m == 0 && !model.bodies[i].mass.empty())
      throw std::invalid_argument(fmt::format(
          "body '{}': mass {} = 0 kg: must be greater than 0 (omit 'mass' for a massless body)",
          body, model.bodies[i].mass));
    const Eigen::Matrix3d& I = mass[i].inertia;
    if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * (1 + I.norm()))
      throw std::invalid_argument(
          fmt::format("body '{}': inertia tensor is not symmetric and finite", body));
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const double tolerance = 1e-12 * (1 + p.cwiseAbs().maxCoeff());
    if (p.minCoeff() < -tolerance || p[0] + p[1] < p[2] - tolerance)
      throw std::invalid_argument(fmt::format(
          "body '{}': inertia tensor is not positive definite or not physical (principal moments "
          "{:.6g}, {:.6g}, {:.6g} kg m^2)",
          body, p[0], p[1], p[2]));
  }
}

}  // namespace bumpwave
