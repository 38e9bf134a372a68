#pragma once
// The vehicle's tyre loads over time, read from a load file (docs/load-format.md): per tyre,
// samples at one fixed rate. Problems are reported with the file, line and column name.
#include <array>
#include <string>
#include <vector>

namespace soil {

struct ContactSample {
  double x, y;        // contact centre [m]
  double fz, fx, fy;  // forces on the road [N], fz pressing down
  double a, b;        // contact half-length and half-width [m]
};

struct TyreHistory {
  std::string name;
  std::vector<ContactSample> samples;  // at times[i]
};

struct LoadHistory {
  std::vector<double> times;
  std::vector<TyreHistory> tyres;
  std::vector<std::string> header;  // the file's comment lines

  // The furthest any contact patch reaches from a point on the surface up to t_end, for the
  // domain check.
  double reach_from(double x, double y, double t_end = 1e300) const;
  // The span of the contact centres along x (the direction of travel) up to t_end.
  std::array<double, 2> x_range(double t_end = 1e300) const;
  // Per tyre, the lateral band [y_min, y_max] its contact patch covers up to t_end.
  std::vector<std::array<double, 2>> lateral_bands(double t_end = 1e300) const;
  // Whether the tyres pair up as mirror images about y = y0 with equal loads, at every sample.
  bool symmetric_about(double y0) const;
  // Throws std::invalid_argument unless the samples span [0, duration].
  void check_covers(double duration, const std::string& path) const;
};

LoadHistory read_load_history(const std::string& path);

}  // namespace soil
