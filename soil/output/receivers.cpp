#include "output/receivers.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_write.h"
#include "io/spectra.h"

namespace soil {

using bumpwave::amplitude_spectrum;
using bumpwave::Band;
using bumpwave::low_pass;
using bumpwave::third_octave_bands;
using bumpwave::write_atomically;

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

void Receivers::write(const std::string& directory, double max_frequency) const {
  // Nothing non-finite is written: a run that produced it has failed.
  for (std::size_t r = 0; r < points_.size(); ++r)
    for (std::size_t i = 0; i < times_.size(); ++i)
      if (!motion_[r][i].allFinite())
        throw std::runtime_error(fmt::format(
            "receiver {} at ({}, {}): non-finite motion at t = {:.4g} s; nothing written", r,
            points_[r].at[0], points_[r].at[1], times_[i]));
  std::filesystem::create_directories(directory);
  std::string history = "t_s,receiver,x_m,y_m,ux_m,uy_m,uz_m,vx_m_s,vy_m_s,vz_m_s\n";
  for (std::size_t i = 0; i < times_.size(); ++i)
    for (std::size_t r = 0; r < points_.size(); ++r) {
      const auto& m = motion_[r][i];
      history += fmt::format("{:.6f},{},{:.4f},{:.4f},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n",
                             times_[i], r, points_[r].at[0], points_[r].at[1], m[0], m[1], m[2],
                             m[3], m[4], m[5]);
    }
  std::string table = "receiver,x_m,y_m,distance_m,ppv_x_m_s,ppv_y_m_s,ppv_z_m_s,ppv_m_s\n";
  for (std::size_t r = 0; r < points_.size(); ++r) {
    const Eigen::Vector4d p = ppv(r);
    table +=
        fmt::format("{},{:.4f},{:.4f},{:.4f},{:.6e},{:.6e},{:.6e},{:.6e}\n", r, points_[r].at[0],
                    points_[r].at[1], std::abs(points_[r].at[1]), p[0], p[1], p[2], p[3]);
  }
  // Spectra of each velocity component.
  const double dt = times_.size() > 1 ? times_[1] - times_[0] : 1.0;
  std::vector<double> frequencies;
  for (double f = 0; f <= max_frequency + 1e-9; f += 0.25) frequencies.push_back(f);
  std::string spectra = "receiver,f_Hz,vx_m_s_per_Hz,vy_m_s_per_Hz,vz_m_s_per_Hz\n",
              octaves = "receiver,centre_Hz,lower_Hz,upper_Hz,rms_x_m_s,rms_y_m_s,rms_z_m_s\n";
  for (std::size_t r = 0; r < points_.size(); ++r) {
    std::vector<std::vector<double>> amplitude, bands_rms;
    std::vector<Band> bands;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> signal;
      for (const auto& m : motion_[r]) signal.push_back(m[3 + c]);
      amplitude.push_back(amplitude_spectrum(signal, dt, frequencies));
      bands = third_octave_bands(signal, dt, 1.0, max_frequency);
      bands_rms.emplace_back();
      for (const Band& b : bands) bands_rms.back().push_back(b.rms);
    }
    for (std::size_t i = 0; i < frequencies.size(); ++i)
      spectra += fmt::format("{},{:.2f},{:.6e},{:.6e},{:.6e}\n", r, frequencies[i], amplitude[0][i],
                             amplitude[1][i], amplitude[2][i]);
    for (std::size_t i = 0; i < bands.size(); ++i)
      octaves += fmt::format("{},{:.3f},{:.3f},{:.3f},{:.6e},{:.6e},{:.6e}\n", r, bands[i].centre,
                             bands[i].lower, bands[i].upper, bands_rms[0][i], bands_rms[1][i],
                             bands_rms[2][i]);
  }
  write_atomically(std::filesystem::path(directory) / "spectra.csv", spectra);
  write_atomically(std::filesystem::path(directory) / "third_octaves.csv", octaves);
  write_atomically(std::filesystem::path(directory) / "receivers.csv", history);
  write_atomically(std::filesystem::path(directory) / "ppv.csv", table);
}

}  // namespace soil
