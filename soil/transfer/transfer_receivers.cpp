#include "transfer/transfer_receivers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

#include "loads/moving_loads.h"
#include "simulation/run_model.h"
#include "transfer/transfer_key.h"
#include "transfer/transfer_length.h"

namespace soil {
namespace {

using Spectrum = std::vector<std::complex<double>>;

// The surface faces of the strip (every node of theirs on it), their GLL nodes numbered along
// the strip: patches integrate onto these alone, and one off the strip is refused.
SurfaceLoadIntegrator strip_integrator(const NodalMesh& mesh, const std::vector<int>& strip,
                                       std::optional<double> symmetry_plane) {
  std::vector<int> index(mesh.nodes.size(), -1);
  for (std::size_t i = 0; i < strip.size(); ++i) index[strip[i]] = static_cast<int>(i);
  std::vector<SurfaceFace> faces;
  std::vector<std::vector<int>> face_nodes;
  for (std::size_t f = 0; f < mesh.hex.surface.size(); ++f) {
    std::vector<int> nodes;
    for (int node : mesh.surface_nodes[f]) nodes.push_back(index[node]);
    if (std::find(nodes.begin(), nodes.end(), -1) != nodes.end()) continue;
    faces.push_back(mesh.hex.surface[f]);
    face_nodes.push_back(std::move(nodes));
  }
  SurfaceLoadIntegrator surface(std::move(faces), 8, symmetry_plane);
  surface.use_gll_faces(std::move(face_nodes), mesh.basis);
  return surface;
}

// The loads' change on the strip's DOFs at every sample of the window (row i, column n), and
// their values at t = 0; throws when a patch leaves the strip.
Eigen::MatrixXd strip_loads(const MovingLoads& loads, long strip_dofs, long window,
                            double sample_step, const std::string& what, Eigen::VectorXd& initial) {
  Eigen::MatrixXd change = Eigen::MatrixXd::Zero(strip_dofs, window);
  for (long n = 0; n < window; ++n) {
    const double t = static_cast<double>(n) * sample_step;
    try {
      loads.add(t, change.col(n));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(fmt::format(
          "{}: at t = {:.3f} s a tyre's patch leaves the transfer functions' road strip (build "
          "them from these loads, or run directly)",
          what, t));
    }
  }
  initial = change.col(0);
  change.colwise() -= initial;
  return change;
}

// The functions' band closed smoothly, 1 up to 1.25 f_max, a cosine to 0 at 2 f_max: a
// sharp edge would ring (a sinc in time, decaying as 1/t) from the loads' ends into the window;
// the receivers' band limit then takes what is above f_max, as a direct run's does.
double band_edge(double f, double max_frequency) {
  const double from = 1.25 * max_frequency, to = 2 * max_frequency;
  if (f <= from) return 1;
  return f >= to ? 0.0 : 0.5 + 0.5 * std::cos(std::numbers::pi * (f - from) / (to - from));
}

// One series' spectrum below the functions' bins: the window, then its last value tapered to
// zero, zero-padded to the transform's length.
void load_spectrum(const Eigen::MatrixXd& change, long i, long taper, Eigen::FFT<double>& fft,
                   std::vector<double>& series, Spectrum& out) {
  std::fill(series.begin(), series.end(), 0.0);
  const long window = change.cols();
  for (long n = 0; n < window; ++n) series[n] = change(i, n);
  const double last = change(i, window - 1);
  for (long n = 0; n < taper; ++n)
    series[window + n] = last * 0.5 * (1 + std::cos(std::numbers::pi * (n + 1) / (taper + 1)));
  fft.fwd(out, series);
}

}  // namespace

std::vector<Receivers> receivers_from_transfer(const PreparedRun& p, const TransferFunctions& t,
                                               const std::function<bool(std::size_t)>& computes) {
  const RunDescription& run = p.run;
  const NodalMesh mesh = make_nodal_mesh(p.mesh, run.order);
  if (transfer_key(p, mesh) != t.key)
    throw std::invalid_argument(
        fmt::format("{}: the transfer functions are of another site, mesh or receivers (key {})",
                    run.file, t.key));
  if (run.duration > t.duration * (1 + 1e-12))
    throw std::invalid_argument(
        fmt::format("{}: time.duration {:.3g} s is longer than the transfer functions' {:.3g} s",
                    run.file, run.duration, t.duration));
  const SurfaceLoadIntegrator strip = strip_integrator(mesh, t.nodes, symmetry_plane(p));
  SurfaceLoadIntegrator surface(p.mesh.surface, 8, symmetry_plane(p));
  surface.use_gll_faces(mesh.surface_nodes, mesh.basis);
  const Receivers located(surface, run.receivers);  // (their faces, not only the strip's)
  const double step = t.sample_step();

  const long taper = taper_samples(step), J = t.strip_dofs();
  const int N = t.transform_length, K = t.bins;
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> series(static_cast<std::size_t>(N));
  std::vector<Receivers> result;
  for (std::size_t j = 0; j < p.loads.size(); ++j) {
    if (!computes(j)) {
      result.push_back(located);
      continue;
    }
    const long window = window_samples(run.case_duration(j), t.time_step, t.stride);
    const MovingLoads loads(strip, std::nullopt, p.loads[j]);
    Eigen::VectorXd initial;
    const Eigen::MatrixXd change =
        strip_loads(loads, J, window, step, run.load_cases[j].file, initial);
    // The displacement's spectrum at each receiver and direction: dt-weighted sums of the
    // impulse responses against the loads (a convolution).
    std::vector<Spectrum> displacement(static_cast<std::size_t>(t.cases()),
                                       Spectrum(static_cast<std::size_t>(K), 0.0));
    Spectrum load;
    for (long i = 0; i < J; ++i) {
      if (change.row(i).isZero()) continue;
      load_spectrum(change, i, taper, fft, series, load);
      for (int c = 0; c < t.cases(); ++c) {
        const std::complex<float>* g = t.spectrum(c, i);
        std::complex<double>* w = displacement[static_cast<std::size_t>(c)].data();
        for (int k = 0; k < K; ++k) w[k] += std::complex<double>(g[k]) * load[k];
      }
    }
    Receivers receivers = located;
    std::vector<std::vector<double>> u(t.cases()), v(t.cases());
    for (int c = 0; c < t.cases(); ++c) {
      Spectrum U(static_cast<std::size_t>(N / 2 + 1), 0.0), V = U;
      for (int k = 0; k < K; ++k) {
        const double f = k / (N * step);
        U[k] =
            step * band_edge(f, run.max_frequency) * displacement[static_cast<std::size_t>(c)][k];
        V[k] = std::complex<double>(0, 2 * std::numbers::pi * f) * U[k];
      }
      fft.inv(u[c], U, N);
      fft.inv(v[c], V, N);
      u[c].resize(window), v[c].resize(window);
      const double steady = t.statics.col(c).dot(initial);
      for (double& x : u[c]) x += steady;
    }
    std::vector<Eigen::Matrix<double, 6, 1>> motion(receivers.size());
    const long every = t.output_stride / t.stride;  // the direct run's samples
    for (long n = 0; n < window; n += every) {
      for (std::size_t r = 0; r < receivers.size(); ++r)
        for (int d = 0; d < 3; ++d) {
          motion[r][d] = u[3 * r + d][n];
          motion[r][3 + d] = v[3 * r + d][n];
        }
      receivers.append(static_cast<double>(n * t.stride) * t.time_step, motion);
    }
    result.push_back(std::move(receivers));
  }
  return result;
}

}  // namespace soil
