#include "receivers.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace soil {

Receivers::Receivers(const SurfaceLoadIntegrator& surface, const std::vector<SurfaceFace>& faces,
                     const std::vector<std::array<double, 2>>& points) {
  for (const auto& p : points) {
    double xi = 0, eta = 0;
    const int f = surface.locate({p[0], p[1]}, xi, eta);
    if (f < 0)
      throw std::invalid_argument(
          fmt::format("receiver ({}, {}) is not on the surface mesh", p[0], p[1]));
    const Eigen::Vector4d w = 0.25 * Eigen::Vector4d((1 - xi) * (1 - eta), (1 + xi) * (1 - eta),
                                                     (1 + xi) * (1 + eta), (1 - xi) * (1 + eta));
    points_.push_back({p, faces[f].nodes, w});
  }
  motion_.resize(points_.size());
}

void Receivers::record(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  times_.push_back(t);
  for (std::size_t r = 0; r < points_.size(); ++r) {
    Eigen::Matrix<double, 6, 1> m = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < 4; ++k) {
      const int n = points_[r].nodes[k];
      m.head<3>() += points_[r].weights[k] * u.segment<3>(3 * n);
      m.tail<3>() += points_[r].weights[k] * v.segment<3>(3 * n);
    }
    motion_[r].push_back(m);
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

namespace {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
  std::ofstream(temporary) << text;
  std::filesystem::rename(temporary, path);
}

}  // namespace

void Receivers::write(const std::string& directory) const {
  std::filesystem::create_directories(directory);
  std::string history = "t,receiver,x,y,ux,uy,uz,vx,vy,vz\n";
  for (std::size_t i = 0; i < times_.size(); ++i)
    for (std::size_t r = 0; r < points_.size(); ++r) {
      const auto& m = motion_[r][i];
      history += fmt::format("{:.6f},{},{:.4f},{:.4f},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n",
                             times_[i], r, points_[r].at[0], points_[r].at[1], m[0], m[1], m[2],
                             m[3], m[4], m[5]);
    }
  std::string table = "receiver,x,y,distance,ppv_x,ppv_y,ppv_z,ppv\n";
  for (std::size_t r = 0; r < points_.size(); ++r) {
    const Eigen::Vector4d p = ppv(r);
    table +=
        fmt::format("{},{:.4f},{:.4f},{:.4f},{:.6e},{:.6e},{:.6e},{:.6e}\n", r, points_[r].at[0],
                    points_[r].at[1], std::abs(points_[r].at[1]), p[0], p[1], p[2], p[3]);
  }
  write_atomically(std::filesystem::path(directory) / "receivers.csv", history);
  write_atomically(std::filesystem::path(directory) / "ppv.csv", table);
}

}  // namespace soil
