#include "output/receivers.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "io/spectra.h"

namespace soil {

using bumpwave::low_pass;

Receivers::Receivers(const SurfaceLoadIntegrator& surface,
                     const std::vector<std::array<double, 2>>& points) {
  for (const auto& p : points) {
    double xi = 0, eta = 0;
    const int f = surface.locate({p[0], p[1]}, xi, eta);
    if (f < 0)
      throw std::invalid_argument(
          fmt::format("receiver ({}, {}) is not on the surface mesh", p[0], p[1]));
    Point point{p, {}, {}};
    surface.shape(f, xi, eta, point.nodes, point.weights);
    points_.push_back(std::move(point));
  }
  motion_.resize(points_.size());
}

void Receivers::record(double t, const CaseMatrix& u, const CaseMatrix& v, Eigen::Index column) {
  times_.push_back(t);
  for (std::size_t r = 0; r < points_.size(); ++r) {
    Eigen::Matrix<double, 6, 1> m = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t k = 0; k < points_[r].nodes.size(); ++k) {
      const int n = points_[r].nodes[k];
      m.head<3>() += points_[r].weights[k] * u.block<3, 1>(3 * n, column);
      m.tail<3>() += points_[r].weights[k] * v.block<3, 1>(3 * n, column);
    }
    motion_[r].push_back(m);
  }
}

void Receivers::append(double t, const std::vector<Eigen::Matrix<double, 6, 1>>& motion) {
  if (motion.size() != points_.size())
    throw std::invalid_argument("receivers: one motion per receiver expected");
  times_.push_back(t);
  for (std::size_t r = 0; r < points_.size(); ++r) motion_[r].push_back(motion[r]);
}

void Receivers::keep_first(std::size_t samples) {
  if (samples >= times_.size()) return;
  times_.resize(samples);
  for (auto& m : motion_) m.resize(samples);
}

void Receivers::keep_every(std::size_t every) {
  if (every <= 1) return;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < times_.size(); i += every, ++kept) {
    times_[kept] = times_[i];
    for (auto& m : motion_) m[kept] = m[i];
  }
  times_.resize(kept);
  for (auto& m : motion_) m.resize(kept);
}

void Receivers::add_displacement(const CaseMatrix& u, Eigen::Index column) {
  for (std::size_t r = 0; r < points_.size(); ++r) {
    Eigen::Vector3d steady = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < points_[r].nodes.size(); ++k)
      steady += points_[r].weights[k] * u.block<3, 1>(3 * points_[r].nodes[k], column);
    for (auto& m : motion_[r]) m.head<3>() += steady;
  }
}

std::vector<double> Receivers::history(std::size_t r) const {
  std::vector<double> values;
  for (const auto& m : motion_[r]) values.insert(values.end(), m.data(), m.data() + 6);
  return values;
}

void Receivers::set_history(std::size_t r, const std::vector<double>& values) {
  for (std::size_t i = 0; i < motion_[r].size(); ++i)
    motion_[r][i] = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(&values[6 * i]);
}

void Receivers::limit_band(double max_frequency) {
  if (times_.size() < 2) return;
  const double dt = times_[1] - times_[0];
  for (auto& history : motion_)
    for (int c = 0; c < 6; ++c) {
      std::vector<double> signal;
      for (const auto& m : history) signal.push_back(m[c]);
      const std::vector<double> passed = low_pass(signal, dt, max_frequency);
      for (std::size_t i = 0; i < history.size(); ++i) history[i][c] = passed[i];
    }
}

Eigen::Vector4d Receivers::ppv(std::size_t r) const {
  Eigen::Vector4d peak = Eigen::Vector4d::Zero();
  for (const auto& m : motion_[r]) {
    peak.head<3>() = peak.head<3>().cwiseMax(m.tail<3>().cwiseAbs());
    peak[3] = std::max(peak[3], m.tail<3>().norm());
  }
  return peak;
}

}  // namespace soil
