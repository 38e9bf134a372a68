// The spectral elements against Lamb's problem in closed form (Mooney's solution for any nu):
// the vertical surface displacement under a vertical Hann pulse on a small patch, through the
// whole soil step (run file, half mesh, explicit scheme, receivers between nodes), at 5, 10
// and 20 m. Traces are compared low-passed at the run's f_max (both of them: the mesh is
// built for that band) by their RMS error over the pulse's passage.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "io/spectra.h"
#include "lamb_closed_form.h"
#include "simulation/simulation.h"

using namespace soil;

namespace {

struct LambRun {
  double nu = 1.0 / 3.0, radius = 40;
  int order = 4;
  double points_per_wavelength = 0;  // 0: the default
};

constexpr double cs = 100, rho = 2000, fmax = 20, T = 0.08, P = 1000;
const std::vector<double> distances = {5, 10, 20};

// RMS error of the low-passed vertical displacement at each distance, relative to the
// closed form's RMS, over [0, r / c_R + 1.5 T].
std::vector<double> lamb_errors(const LambRun& c) {
  const double cr = cs / lamb::rayleigh_tau(c.nu);
  const double duration = distances.back() / cr + 1.5 * T;
  std::string points;
  for (double r : distances) points += (points.empty() ? "" : ", ") + fmt::format("[{}, 0]", r);
  const std::string json = fmt::format(
      R"({{"site": {{"halfspace": {{"cs": {}, "nu": {}, "rho": {}, "damping": 0}}}},
          "domain": {{"radius": {}}},
          "resolution": {{"fmax": {}, "order": {}{}}},
          "time": {{"duration": {}}},
          "load": {{"pulse": {{"kind": "hann", "amplitude": {}, "duration": {}, "half_size": 0.05}}}},
          "receivers": {{"points": [{}]}}}})",
      cs, c.nu, rho, c.radius, fmax, c.order,
      c.points_per_wavelength > 0
          ? fmt::format(R"(, "points_per_wavelength": {})", c.points_per_wavelength)
          : "",
      duration, P, T, points);
  const PreparedRun prepared = prepare(parse_run_description(json, "lamb.json"));
  REQUIRE(prepared.layout.mesh.half);
  const Receivers rec =
      simulate(
          prepared,
          {.progress = false, .output_interval = 0, .output_directory = "", .limit_band = false})
          .at(0);
  const std::vector<double>& t = rec.times();
  const double dt = t[1] - t[0];
  std::vector<double> errors;
  for (std::size_t k = 0; k < distances.size(); ++k) {
    const double r = distances[k];
    std::vector<double> uz;
    for (const auto& m : rec.motion(k)) uz.push_back(m[2]);
    const auto computed = bumpwave::low_pass(uz, dt, fmax);
    const auto exact =
        bumpwave::low_pass(lamb::hann_response(c.nu, cs, rho * cs * cs, P, T, r, t), dt, fmax);
    double misfit = 0, norm = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] <= r / cr + 1.5 * T)
        misfit += std::pow(computed[i] - exact[i], 2), norm += exact[i] * exact[i];
    errors.push_back(std::sqrt(misfit / norm));
  }
  return errors;
}

}  // namespace

// Measured (order 4, 5 GLL intervals per shortest wavelength, the default, the perfectly matched
// layer on the border): nu = 1/3 1.6, 0.52, 1.5 % at 5, 10, 20 m (with the dashpots alone 2.0,
// 0.74, 0.98 %, the same with R = 80 m); the issue's bars are 2 % at 10 m and 3 % at 20 m.
TEST_CASE("spectral elements, Lamb nu = 1/3 at the default resolution: RMS error at 5, 10, 20 m") {
  const auto e = lamb_errors({});
  INFO("RMS errors " << e[0] << " (5 m), " << e[1] << " (10 m), " << e[2] << " (20 m)");
  CHECK(e[0] < 0.03);
  CHECK(e[1] < 0.02);
  CHECK(e[2] < 0.03);
}

// The trilinear engine's own Lamb case (nu = 1/4, Pekeris' classic), on the spectral elements.
// Measured: 1.1, 0.51, 1.4 % at 5, 10, 20 m (the same with the dashpots alone).
TEST_CASE("spectral elements, Lamb nu = 1/4 at the default resolution: RMS error at 5, 10, 20 m") {
  const auto e = lamb_errors({.nu = 0.25});
  INFO("RMS errors " << e[0] << " (5 m), " << e[1] << " (10 m), " << e[2] << " (20 m)");
  CHECK(e[0] < 0.03);
  CHECK(e[1] < 0.02);
  CHECK(e[2] < 0.03);
}

TEST_CASE("spectral elements, Lamb nu = 0.45 at the default resolution: RMS error at 5, 10, 20 m") {
  // R = 80 m: with R = 40 m the border's echo of the fast P wave (c_p = 3.3 c_s) reaches 20 m
  // within the pulse's passage (5.4 % there; 2.0 % with R = 80 m). Measured: 3.9, 0.86, 2.0 %.
  const auto e = lamb_errors({.nu = 0.45, .radius = 80});
  INFO("RMS errors " << e[0] << " (5 m), " << e[1] << " (10 m), " << e[2] << " (20 m)");
  CHECK(e[0] < 0.05);
  CHECK(e[1] < 0.02);
  CHECK(e[2] < 0.03);
}

TEST_CASE("spectral elements, Lamb: errors against the domain's radius (measurement only)",
          "[.radius]") {
  for (double R : {40.0, 80.0}) {
    const auto e = lamb_errors({.nu = 0.45, .radius = R});
    std::printf("R %.0f: %.4f %.4f %.4f\n", R, e[0], e[1], e[2]);
  }
}

TEST_CASE("spectral elements, Lamb: errors against resolution and order (measurement only)",
          "[.measure]") {
  for (int order : {3, 4, 5})
    for (double ppw : {4.0, 5.0, 6.0, 7.0}) {
      const auto e = lamb_errors({.order = order, .points_per_wavelength = ppw});
      std::printf("order %d, %.1f points per wavelength: %.4f %.4f %.4f\n", order, ppw, e[0], e[1],
                  e[2]);
    }
}
