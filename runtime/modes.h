#pragma once
// Linearisation about a state, M qdd + C qd + K q = 0, and its modes: undamped natural
// frequencies from K phi = w^2 M phi, damped frequencies and damping ratios from the
// eigenvalues of the first-order system.
#include <string>
#include <vector>

#include "vehicle_model.h"

namespace bumpwave {

struct Linearisation {
  Eigen::MatrixXd M, C, K;
};

struct Mode {
  double frequency_hz;         // undamped natural frequency
  double damped_frequency_hz;  // of the damped system (0 if overdamped)
  double damping_ratio;        // of the damped system's nearest eigenvalue pair
  Eigen::VectorXd shape;       // undamped mode shape, largest component +1
};

Linearisation linearise(const VehicleModel& model, Workspace& ws, double t,
                        const Eigen::VectorXd& q);

// Modes sorted by undamped frequency.
std::vector<Mode> modes(const Linearisation& system);

// "z_f 1.00, th_s -0.12": the largest components of a shape, by coordinate name.
std::string describe_shape(const ModelDefinition& model, const Eigen::VectorXd& shape);

}  // namespace bumpwave
