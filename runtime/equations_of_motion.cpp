#include "equations_of_motion.h"

#include <fmt/format.h>

#include <stdexcept>

namespace bumpwave {

void residual(const VehicleModel& model, Workspace& ws, double t, VectorRef q, VectorRef qd,
              VectorRef qdd, Eigen::Ref<Eigen::VectorXd> f) {
  Kinematics& k = ws.kinematics;
  model.definition->evaluate(q, qd, qdd, t, model.parameters, k);
  ws.efforts.clear();
  for (std::size_t i = 0; i < k.bodies.size(); ++i)
    ws.efforts.force[i] = model.mass[i].mass * model.gravity;
  for (std::size_t e = 0; e < model.elements.size(); ++e)
    ws.outputs[e] = model.elements[e]->apply(k, t, ws.efforts);
  f.setZero();
  for (std::size_t i = 0; i < k.bodies.size(); ++i) {
    const FrameKinematics& b = k.bodies[i];
    const Eigen::Matrix3d Phi = b.R * model.mass[i].inertia * b.R.transpose();
    const Eigen::Vector3d translational = ws.efforts.force[i] - model.mass[i].mass * b.a;
    const Eigen::Vector3d rotational = ws.efforts.moment[i] - Phi * b.wd - b.w.cross(Phi * b.w);
    f.noalias() += b.d.transpose() * translational;
    f.noalias() += b.th.transpose() * rotational;
  }
}

Eigen::VectorXd generalised_forces(const Kinematics& k, const BodyEfforts& efforts) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(k.bodies.empty() ? 0 : k.bodies[0].d.cols());
  for (std::size_t i = 0; i < k.bodies.size(); ++i)
    f.noalias() += k.bodies[i].d.transpose() * efforts.force[i] +
                   k.bodies[i].th.transpose() * efforts.moment[i];
  return f;
}

Eigen::MatrixXd mass_matrix(const VehicleModel& model, const Workspace& ws) {
  const int n = model.free_count();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  const Kinematics& k = ws.kinematics;
  for (std::size_t i = 0; i < k.bodies.size(); ++i) {
    const FrameKinematics& b = k.bodies[i];
    const Eigen::Matrix3d Phi = b.R * model.mass[i].inertia * b.R.transpose();
    M.noalias() += model.mass[i].mass * b.d.transpose() * b.d;
    M.noalias() += b.th.transpose() * Phi * b.th;
  }
  return M;
}

void check_mass_matrix(const VehicleModel& model, Workspace& ws, double t, VectorRef q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.free_count());
  model.definition->evaluate(q, zero, zero, t, model.parameters, ws.kinematics);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(mass_matrix(model, ws));
  const Eigen::VectorXd& values = eigen.eigenvalues();
  if (values.size() == 0 || values[0] > 1e-9 * std::max(1.0, values.maxCoeff())) return;
  Eigen::Index worst;
  eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
  for (const auto& c : model.definition->coordinates)
    if (c.free_index == worst)
      throw std::invalid_argument(fmt::format(
          "coordinate '{}' moves no mass or inertia (the mass matrix is singular at the start): "
          "check the masses and inertias of the bodies it moves",
          c.name));
}

double kinetic_energy(const VehicleModel& model, const Workspace& ws) {
  double T = 0;
  const Kinematics& k = ws.kinematics;
  for (std::size_t i = 0; i < k.bodies.size(); ++i) {
    const FrameKinematics& b = k.bodies[i];
    const Eigen::Vector3d w_body = b.R.transpose() * b.w;
    T += 0.5 * model.mass[i].mass * b.v.squaredNorm() +
         0.5 * w_body.dot(model.mass[i].inertia * w_body);
  }
  return T;
}

double gravity_potential(const VehicleModel& model, const Workspace& ws) {
  double V = 0;
  for (std::size_t i = 0; i < ws.kinematics.bodies.size(); ++i)
    V -= model.mass[i].mass * model.gravity.dot(ws.kinematics.bodies[i].p);
  return V;
}

}  // namespace bumpwave
