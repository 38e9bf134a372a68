#include "layered_halfspace.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil::testing {
namespace {

using cd = std::complex<double>;
using Matrix2 = Eigen::Matrix2cd;
using Matrix4 = Eigen::Matrix4cd;
constexpr double pi = std::numbers::pi;
constexpr cd I{0, 1};

// A material at one complex frequency: moduli with the hysteretic factor, and the vertical
// wavenumbers nu = sqrt(k^2 - k_p,s^2) on the principal branch (Re nu >= 0: decaying downwards;
// with exp(i omega t), Im omega < 0 and damping, Im nu > 0 for the travelling part: outgoing).
struct Medium {
  cd mu, kp2, ks2;
  Medium(const LayeredMaterial& m, cd omega, const ReferenceOptions& options) {
    const double causal_reference_hz = options.causal_reference_hz;
    const double cp = m.cp > 0 ? m.cp : m.cs * std::sqrt((2 - 2 * m.nu) / (1 - 2 * m.nu));
    cd factor{1, 2 * m.xi};
    if (causal_reference_hz > 0 && m.xi > 0) {
      // Kjartansson's constant Q: (i omega / omega_r)^(2 gamma), tan(pi gamma) = 2 xi, scaled so
      // that the phase speed omega / Re k is the given one at omega_r.
      const double gamma = std::atan(2 * m.xi) / pi;
      factor = std::pow(I * omega / (2 * pi * causal_reference_hz), 2 * gamma) *
               std::pow(std::cos(pi * gamma / 2), 2);
    }
    if (options.modulus_factor) factor = options.modulus_factor(m.xi, omega);
    mu = m.rho * m.cs * m.cs * factor;
    const cd M = m.rho * cp * cp * factor;  // lambda + 2 mu
    ks2 = m.rho * omega * omega / mu;
    kp2 = m.rho * omega * omega / M;
  }
};

// Displacements (u_x, u_z) and tractions on horizontal planes (sigma_xz, sigma_zz) of the four
// plane waves exp(-i k x) exp(-s nu z) (z down): P from the potential phi, u = grad phi; SV
// from psi, u = (-d psi / dz, d psi / dx); s = +1 down-going, -1 up-going.
struct Wave {
  Eigen::Vector2cd u, t;
};
Wave p_wave(const Medium& m, double k, cd nu_p, double s) {
  return {{-I * k, -s * nu_p}, {2.0 * I * m.mu * k * s * nu_p, m.mu * (2 * k * k - m.ks2)}};
}
Wave s_wave(const Medium& m, double k, cd nu_s, double s) {
  return {{s * nu_s, -I * k}, {-m.mu * (2 * k * k - m.ks2), 2.0 * I * m.mu * k * s * nu_s}};
}

// The layer's stiffness: forces on its top and bottom faces (x, z each) from the displacements
// there. Down-going waves are referred to the top, up-going ones to the bottom, so that every
// exponential is exp(-nu h) <= 1 in modulus (stable for thick layers at large k).
Matrix4 layer_stiffness(const Medium& m, double h, double k) {
  const cd nu_p = std::sqrt(k * k - m.kp2), nu_s = std::sqrt(k * k - m.ks2);
  const cd ep = std::exp(-nu_p * h), es = std::exp(-nu_s * h);
  const Wave waves[4] = {p_wave(m, k, nu_p, 1), s_wave(m, k, nu_s, 1), p_wave(m, k, nu_p, -1),
                         s_wave(m, k, nu_s, -1)};
  const cd top[4] = {1, 1, ep, es}, bottom[4] = {ep, es, 1, 1};
  Matrix4 D, S;
  for (int j = 0; j < 4; ++j) {
    D.block<2, 1>(0, j) = waves[j].u * top[j];
    D.block<2, 1>(2, j) = waves[j].u * bottom[j];
    S.block<2, 1>(0, j) = -waves[j].t * top[j];  // the top face's outward normal is -z
    S.block<2, 1>(2, j) = waves[j].t * bottom[j];
  }
  // K = S D^-1, from D^T K^T = S^T.
  return Eigen::PartialPivLU<Matrix4>(D.transpose()).solve(S.transpose()).transpose();
}

Matrix2 halfspace_stiffness(const Medium& m, double k) {
  const cd nu_p = std::sqrt(k * k - m.kp2), nu_s = std::sqrt(k * k - m.ks2);
  const Wave p = p_wave(m, k, nu_p, 1), s = s_wave(m, k, nu_s, 1);
  Matrix2 D, S;
  D << p.u, s.u;
  S << -p.t, -s.t;
  return Eigen::PartialPivLU<Matrix2>(D.transpose()).solve(S.transpose()).transpose();
}

struct SiteAtFrequency {
  std::vector<Medium> layers;
  std::vector<double> thickness;
  Medium halfspace;
  SiteAtFrequency(const LayeredSite& site, cd omega, const ReferenceOptions& options = {})
      : halfspace(site.halfspace, omega, options) {
    for (const auto& l : site.layers)
      layers.emplace_back(l, omega, options), thickness.push_back(l.thickness);
  }
  // The assembled stiffness condensed onto the surface node, from the bottom up; its inverse's
  // zz entry.
  cd flexibility(double k) const {
    Matrix2 below = halfspace_stiffness(halfspace, k);
    for (std::size_t j = layers.size(); j-- > 0;) {
      const Matrix4 K = layer_stiffness(layers[j], thickness[j], k);
      below =
          K.block<2, 2>(0, 0) -
          K.block<2, 2>(0, 2) *
              Eigen::PartialPivLU<Matrix2>(K.block<2, 2>(2, 2) + below).solve(K.block<2, 2>(2, 0));
    }
    return Eigen::PartialPivLU<Matrix2>(below).solve(Eigen::Vector2cd(0, 1))(1);
  }
  // G k at k -> infinity: (1 - nu) / mu of the top material (Boussinesq), with complex moduli.
  cd static_coefficient() const {
    const Medium& top = layers.empty() ? halfspace : layers.front();
    const cd M = top.mu * top.ks2 / top.kp2;
    return M / (2.0 * top.mu * (M - top.mu));
  }
};

// F(1/2, 1/2; 2; x): int_0^inf 2 J1(k a) / (k a) J0(k r) dk = F(a^2 / r^2) / r for r > a.
double hypergeometric_disc(double x) {
  double term = 1, sum = 1;
  for (int n = 0; n < 200 && term > 1e-17; ++n) {
    term *= (n + 0.5) * (n + 0.5) / ((n + 2.0) * (n + 1.0)) * x;
    sum += term;
  }
  return sum;
}

// int P(t) exp(-i omega t) dt at a complex omega (Im omega < 0), by Simpson's rule over the
// pulse (the smoothed step's constant tail in closed form).
cd load_transform(const PulseSpec& load, cd omega) {
  double end = 0;
  switch (load.kind) {
    case PulseShape::hann: end = load.duration; break;
    case PulseShape::ricker: end = 4 / load.frequency; break;
    case PulseShape::smoothed_step: end = load.duration; break;
  }
  const int n = 4000;
  const double h = end / n;
  cd sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * load.resultant(t) * std::exp(-I * omega * t);
  }
  sum *= h / 3;
  if (load.kind == PulseShape::smoothed_step)
    sum += load.amplitude * std::exp(-I * omega * end) / (I * omega);
  return sum;
}

double slowest_shear_speed(const LayeredSite& site) {
  double c = site.halfspace.cs;
  for (const auto& l : site.layers) c = std::min(c, l.cs);
  return c;
}

}  // namespace

double PulseSpec::resultant(double t) const {
  if (t < 0) return 0;
  switch (kind) {
    case PulseShape::hann:
      return t < duration ? amplitude * std::pow(std::sin(pi * t / duration), 2) : 0.0;
    case PulseShape::ricker: {
      const double a = pi * frequency * (t - 1.5 / frequency);
      return amplitude * (1 - 2 * a * a) * std::exp(-a * a);
    }
    case PulseShape::smoothed_step:
      return amplitude * (t < duration ? 0.5 - 0.5 * std::cos(pi * t / duration) : 1.0);
  }
  return 0;
}

std::complex<double> layered_surface_flexibility(const LayeredSite& site, double k,
                                                 std::complex<double> omega) {
  return SiteAtFrequency(site, omega).flexibility(k);
}

SurfaceMotion layered_surface_motion_z(const LayeredSite& site, const PulseSpec& load,
                                       const std::vector<double>& distances,
                                       const std::vector<double>& times,
                                       const ReferenceOptions& options) {
  const double a = load.disc_radius > 0 ? load.disc_radius : 2 * load.half_size / std::sqrt(3.0);
  for (double r : distances)
    if (!(r > a))
      throw std::invalid_argument("layered_surface_motion_z: a receiver within the load");
  double t_last = 0;
  for (double t : times) t_last = std::max(t_last, t);
  const double period = options.period > 0 ? options.period : std::max(1.0, 4 * t_last);
  const double eta = options.eta > 0 ? options.eta : 6 / period;
  const double df = 1 / period, dk = options.dk;
  const int frequencies = static_cast<int>(std::floor(options.f_max * period + 1e-9));
  const double c_min = slowest_shear_speed(site);
  auto intervals = [&](double f) {  // Simpson intervals (even) up to this frequency's k_max
    const double k_max =
        options.k_factor * 2 * pi * std::max(f, options.f_max / 4) / c_min + 20 / std::max(a, 1.0);
    return 2 * static_cast<int>(std::ceil(k_max / dk / 2));
  };
  const int n_k = intervals(options.f_max);
  // Per wavenumber: the load's factor, and k J0(k r) for each distance, with Simpson's weights.
  std::vector<double> weight(n_k + 1);
  for (int j = 0; j <= n_k; ++j) {
    const double k = j * dk;
    weight[j] = (a > 0 && j > 0) ? 2 * std::cyl_bessel_j(1, k * a) / (k * a) : 1.0;
  }
  std::vector<std::vector<double>> bessel(distances.size(), std::vector<double>(n_k + 1));
  for (std::size_t i = 0; i < distances.size(); ++i)
    for (int j = 0; j <= n_k; ++j) bessel[i][j] = std::cyl_bessel_j(0, j * dk * distances[i]);

  // U(omega_n - i eta) at each distance, downward, per unit amplitude of the load's spectrum.
  std::vector<std::vector<cd>> spectrum(distances.size(), std::vector<cd>(frequencies + 1));
  for (int n = 0; n <= frequencies; ++n) {
    const double f = n * df;
    const cd omega{2 * pi * f, -eta};
    const SiteAtFrequency at(site, omega, options);
    const cd C = at.static_coefficient();
    const int m = std::min(intervals(f), n_k);
    std::vector<cd> sum(distances.size(), 0.0);
    for (int j = 0; j <= m; ++j) {
      const double k = j * dk;
      const double w = (j == 0 || j == m) ? 1 : (j % 2 ? 4 : 2);
      const cd g = (j == 0 ? 0.0 : at.flexibility(k) * k) - C;  // G k - its large-k limit
      const cd integrand = w * g * weight[j];
      for (std::size_t i = 0; i < distances.size(); ++i) sum[i] += integrand * bessel[i][j];
    }
    const cd P = load_transform(load, omega);
    for (std::size_t i = 0; i < distances.size(); ++i) {
      const double r = distances[i];
      spectrum[i][n] =
          P / (2 * pi) * (sum[i] * dk / 3.0 + C * hypergeometric_disc(a * a / (r * r)) / r);
    }
  }

  SurfaceMotion out;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    std::vector<double> u(times.size()), v(times.size());
    for (std::size_t j = 0; j < times.size(); ++j) {
      const double t = times[j];
      // omega_0 = -i eta has no sign to give the hysteretic term: its real part is taken.
      double su = spectrum[i][0].real(), sv = eta * spectrum[i][0].real();
      for (int n = 1; n <= frequencies; ++n) {
        const double wn = 2 * pi * n * df;
        const cd e = std::exp(I * wn * t);
        su += 2 * (spectrum[i][n] * e).real();
        sv += 2 * (cd(eta, wn) * spectrum[i][n] * e).real();
      }
      // Up is positive: the opposite of the downward displacement computed.
      u[j] = -std::exp(eta * t) * df * su;
      v[j] = -std::exp(eta * t) * df * sv;
    }
    out.displacement.push_back(std::move(u));
    out.velocity.push_back(std::move(v));
  }
  return out;
}

std::vector<double> layered_surface_velocity_z(const LayeredSite& site, const PulseSpec& load,
                                               double r, const std::vector<double>& times,
                                               const ReferenceOptions& options) {
  return layered_surface_motion_z(site, load, {r}, times, options).velocity.front();
}

}  // namespace soil::testing
