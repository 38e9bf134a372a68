#pragma once
// The seed's Eq. (1) for the free coordinates, by d'Alembert's principle:
//   f_j = sum_i d^{i,j} . (R_i - m_i a_i) + th^{i,j} . (M_Gi - Phi_i wd_i - w_i x Phi_i w_i)
// with Phi_i = R Phi_Gi R^T the central inertia tensor in ground axes. Prescribed and locked
// coordinates have no equation: the generated kinematics already contain their motion.
#include "vehicle_model.h"

namespace bumpwave {

// Evaluates kinematics, gravity and every element at (t, q, qd, qdd), leaving them in `ws`,
// and writes the residual f (size: free coordinates). Zero at a solution of the motion.
void residual(const VehicleModel& model, Workspace& ws, double t, VectorRef q, VectorRef qd,
              VectorRef qdd, Eigen::Ref<Eigen::VectorXd> f);

// The generalised forces of `efforts` alone (no inertia) at the kinematics `k`:
// f_j = sum_i d^{i,j} . R_i + th^{i,j} . M_Gi.
Eigen::VectorXd generalised_forces(const Kinematics& k, const BodyEfforts& efforts);

// The mass matrix M = -df/dqdd = sum_i m_i d_i^T d_i + th_i^T Phi_i th_i, from the
// kinematics left in `ws` by the last evaluation.
Eigen::MatrixXd mass_matrix(const VehicleModel& model, const Workspace& ws);

// Throws std::invalid_argument naming the coordinate when the mass matrix at (t, q) is
// singular: a coordinate that moves no mass (a zero inertia of a body that only rotates
// with it) would otherwise stop the integrator without a reason.
void check_mass_matrix(const VehicleModel& model, Workspace& ws, double t, VectorRef q);

// Kinetic energy and the potential of gravity (zero at z = 0), from the kinematics in `ws`.
double kinetic_energy(const VehicleModel& model, const Workspace& ws);
double gravity_potential(const VehicleModel& model, const Workspace& ws);

}  // namespace bumpwave
