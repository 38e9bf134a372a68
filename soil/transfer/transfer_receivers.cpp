#include "transfer/transfer_receivers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

#include "loads/moving_loads.h"
#include "simulation/run_model.h"
#include "transfer/strip_load_series.h"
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

// The functions' band closed smoothly, 1 up to 1.25 f_max, a cosine to 0 at 2 f_max: a
// sharp edge would ring (a sinc in time, decaying as 1/t) from the loads' ends into the window;
// the receivers' band limit then takes what is above f_max, as a direct run's does.
double band_edge(double f, double max_frequency) {
  const double from = 1.25 * max_frequency, to = 2 * max_frequency;
  if (f <= from) return 1;
  return f >= to ? 0.0 : 0.5 + 0.5 * std::cos(std::numbers::pi * (f - from) / (to - from));
}

// One series' spectrum, zero-padded to the coarse transform's length.
void load_spectrum(const Eigen::MatrixXd& change, long i, Eigen::FFT<double>& fft,
                   std::vector<double>& series, Spectrum& out) {
  if (static_cast<std::size_t>(change.cols()) > series.size())
    throw std::logic_error("transfer: a load series longer than its transform");
  std::fill(series.begin(), series.end(), 0.0);
  for (long n = 0; n < change.cols(); ++n) series[n] = change(i, n);
  fft.fwd(out, series);
}

// Samples of the functions per sample of the loads' series (strip_load_series.h): the largest
// divisor of the transform's length N whose rate stays at least 8 f_max. On the reference
// prediction's run (2958 samples a second, f_max 50) PPV moved by at most 6e-5 at 10 f_max,
// 8e-5 at 6, 2.3e-4 at 4 (point samples instead of the triangle: 2 % at 10 f_max).
int load_decimation(int N, int K, double step, double max_frequency) {
  constexpr double rate = 8;
  int best = 1;
  for (int m = 1; m <= N; ++m)
    if (N % m == 0 && m * step * rate * max_frequency <= 1 && N / m / 2 + 1 >= K) best = m;
  return best;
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

  const long J = t.strip_dofs();
  const int N = t.transform_length, K = t.bins;
  const int m = load_decimation(N, K, step, run.max_frequency);
  const long taper = taper_samples(step);
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> series(static_cast<std::size_t>(N / m));
  // The coarse transform's bins are the fine one's below its half: m Y / H(f) is the fine
  // series' spectrum there.
  std::vector<double> scale(static_cast<std::size_t>(K));
  for (int k = 0; k < K; ++k) scale[k] = m / triangle_response(k / (N * step), step, m);
  std::vector<Receivers> result;
  for (std::size_t j = 0; j < p.loads.size(); ++j) {
    if (!computes(j)) {
      result.push_back(located);
      continue;
    }
    const long window = window_samples(run.case_duration(j), t.time_step, t.stride);
    const MovingLoads loads(strip, std::nullopt, p.loads[j]);
    const StripLoadSeries series_of =
        strip_load_series(loads, J, window, taper, step, m, run.load_cases[j].file);
    const Eigen::MatrixXd& change = series_of.change;
    const Eigen::VectorXd& initial = series_of.initial;
    // The displacement's spectrum at each receiver and direction: dt-weighted sums of the
    // impulse responses against the loads (a convolution).
    std::vector<Spectrum> displacement(static_cast<std::size_t>(t.cases()),
                                       Spectrum(static_cast<std::size_t>(K), 0.0));
    Spectrum load;
    for (long i = 0; i < J; ++i) {
      if (change.row(i).isZero()) continue;
      load_spectrum(change, i, fft, series, load);
      for (int c = 0; c < t.cases(); ++c) {
        const std::complex<float>* g = t.spectrum(c, i);
        std::complex<double>* w = displacement[static_cast<std::size_t>(c)].data();
        for (int k = 0; k < K; ++k) w[k] += std::complex<double>(g[k]) * (scale[k] * load[k]);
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
