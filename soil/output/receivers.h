#pragma once
// Surface receivers: motion interpolated from the face under each point, recorded over
// time, and the peak particle velocity of each (the seed's Eq. 5, per component and of the
// vector). Their files: receiver_files.h.
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "loads/surface_load.h"
#include "mesh/case_matrix.h"

namespace soil {

class Receivers {
 public:
  Receivers(const SurfaceLoadIntegrator& surface, const std::vector<std::array<double, 2>>& points);
  // Records load case `column` of the stepped state (u, v: DOFs x cases).
  void record(double t, const CaseMatrix& u, const CaseMatrix& v, Eigen::Index column = 0);
  // Adds a steady displacement field (case `column` of u) to every recorded displacement:
  // the static state, when the stepping ran on the loads' change from it.
  void add_displacement(const CaseMatrix& u, Eigen::Index column = 0);
  // Low-passes every recorded history at f_max (spectra.h), once the run is done: the mesh
  // resolves the ground's motion up to f_max only, and PPV is a peak, which content above that
  // (the mesh's own, not the ground's) would set.
  void limit_band(double max_frequency);
  Eigen::Vector4d ppv(std::size_t receiver) const;  // x, y, z, vector
  std::size_t size() const { return points_.size(); }
  const std::array<double, 2>& point(std::size_t receiver) const { return points_[receiver].at; }
  const std::vector<double>& times() const { return times_; }
  // The nodes receiver r reads (of the face under it).
  const std::vector<int>& nodes(std::size_t receiver) const { return points_[receiver].nodes; }
  // Their shape functions' values at the receiver (its motion is their weighted sum).
  const std::vector<double>& weights(std::size_t receiver) const {
    return points_[receiver].weights;
  }
  // Appends one sample of every receiver's motion (u, v): a history computed elsewhere
  // (transfer/transfer_receivers.h).
  void append(double t, const std::vector<Eigen::Matrix<double, 6, 1>>& motion);
  // Drops every sample from `samples` on (a load case's window shorter than its run's).
  void keep_first(std::size_t samples);
  // Keeps samples 0, every, 2 every, ... (after a low-pass: the thinning aliases nothing).
  void keep_every(std::size_t every);
  // Its history as one array (6 values per recorded time), and back: for gathering the
  // receivers of several processes on one.
  std::vector<double> history(std::size_t receiver) const;
  void set_history(std::size_t receiver, const std::vector<double>& values);
  // The receiver's displacement (head) and velocity (tail) at each recorded time.
  const std::vector<Eigen::Matrix<double, 6, 1>>& motion(std::size_t receiver) const {
    return motion_[receiver];
  }

 private:
  struct Point {
    std::array<double, 2> at;
    std::vector<int> nodes;  // of the face under it, and their shape functions there
    std::vector<double> weights;
  };
  std::vector<Point> points_;
  std::vector<double> times_;
  std::vector<std::vector<Eigen::Matrix<double, 6, 1>>> motion_;  // per receiver: u, v
};

}  // namespace soil
