#include "lamb_closed_form.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace lamb {
namespace {

constexpr double pi = std::numbers::pi;

double eta_of(double nu) {
  return std::sqrt((1 - 2 * nu) / (2 * (1 - nu)));
}

double rayleigh_function(double s, double eta) {
  return 1 - 8 * s + 8 * (3 - 2 * eta * eta) * s * s - 16 * (1 - eta * eta) * s * s * s;
}

// Composite Simpson on [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(a + i * h);
  return sum * h / 3;
}

// int_0^(pi/2) numerator(t) / R(y^2(t)) dt with y^2 = a + b sin^2 t, as a principal value when
// R vanishes inside: the pole c / (t - t_r) is subtracted and integrated exactly.
double pole_integral(const std::function<double(double)>& numerator, double a, double b, double eta,
                     double s_rayleigh) {
  auto y2 = [&](double t) { return a + b * std::sin(t) * std::sin(t); };
  auto f = [&](double t) { return numerator(t) / rayleigh_function(y2(t), eta); };
  const int n = 1000;
  if (!(s_rayleigh > a && s_rayleigh < a + b)) return simpson(f, 0, pi / 2, n);
  const double tr = std::asin(std::sqrt((s_rayleigh - a) / b));
  const double ds = 1e-7;
  const double dR_dt =
      (rayleigh_function(s_rayleigh + ds, eta) - rayleigh_function(s_rayleigh - ds, eta)) /
      (2 * ds) * 2 * b * std::sin(tr) * std::cos(tr);
  const double c = numerator(tr) / dR_dt;
  auto smooth = [&](double t) { return std::abs(t - tr) < 1e-9 ? 0.0 : f(t) - c / (t - tr); };
  return simpson(smooth, 0, tr, n) + simpson(smooth, tr, pi / 2, n) +
         c * std::log((pi / 2 - tr) / tr);
}

}  // namespace

double rayleigh_tau(double nu) {
  // The root s = tau_R^2 > 1 of the Rayleigh function, by bisection.
  const double eta = eta_of(nu);
  double lo = 1, hi = 4;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rayleigh_function(mid, eta) > 0) == (rayleigh_function(lo, eta) > 0) ? lo = mid : hi = mid;
  }
  return std::sqrt(0.5 * (lo + hi));
}

double step_response(double nu, double tau) {
  const double eta = eta_of(nu);
  if (tau <= eta) return 0;
  const double sr = rayleigh_tau(nu) * rayleigh_tau(nu);
  const double a1 = eta * eta, b1 = tau * tau - eta * eta;
  const double g1 = b1 * pole_integral(
                             [&](double t) {
                               const double s = std::sin(t), y2 = a1 + b1 * s * s;
                               return (1 - 2 * y2) * (1 - 2 * y2) * s * s;
                             },
                             a1, b1, eta, sr);
  double g2 = 0;
  if (tau > 1) {
    const double b2 = tau * tau - 1;
    g2 = 4 * b2 *
         pole_integral(
             [&](double t) {
               const double s = std::sin(t), y2 = 1 + b2 * s * s;
               return y2 * (y2 - eta * eta) * s * s;
             },
             1, b2, eta, sr);
  }
  return -(g1 + g2) / (pi * pi);
}

std::vector<double> hann_response(double nu, double cs, double G, double P, double T, double r,
                                  const std::vector<double>& t) {
  // u(t) = -P / (G r) int_0^min(t,T) p'(s) w(c_s (t - s) / r) ds, p = sin^2(pi s / T). w has
  // an inverse square-root singularity at the Rayleigh arrival, which a sampled w turns into an
  // error of order sqrt(sampling step) (measured: 2-4 % of the trace at 5-20 m). So by parts,
  // since p' vanishes at 0 and T: u = -P / (G c_s) int p''(s) W(c_s (t - s) / r) ds with
  // W = int_0^tau w, continuous, tabled on a grid graded geometrically towards tau_R.
  double t_max = 0;
  for (double ti : t) t_max = std::max(t_max, ti);
  const double tau_r = rayleigh_tau(nu), step = 5e-4, tau_max = cs * t_max / r + step;
  std::vector<double> grid;
  for (double tau = 0; tau < tau_max + step; tau += step)
    if (std::abs(tau - tau_r) > step) grid.push_back(tau);
  for (double d = step; d > 1e-11; d *= 0.7) grid.push_back(tau_r - d), grid.push_back(tau_r + d);
  std::sort(grid.begin(), grid.end());
  std::vector<double> W(grid.size(), 0.0);
  double previous = step_response(nu, grid[0]);
  for (std::size_t k = 1; k < grid.size(); ++k) {
    const double current = step_response(nu, grid[k]);
    W[k] = W[k - 1] + 0.5 * (previous + current) * (grid[k] - grid[k - 1]);
    previous = current;
  }
  auto ramp = [&](double tau) {  // W(tau), linear between the grid's points
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(grid.begin(), grid.end(), tau) - grid.begin(), grid.size() - 1);
    if (k == 0) return 0.0;
    const double w = (tau - grid[k - 1]) / (grid[k] - grid[k - 1]);
    return (1 - w) * W[k - 1] + w * W[k];
  };
  std::vector<double> u(t.size(), 0.0);
  const int n = 4000;
  const double ds = T / n;
  for (std::size_t i = 0; i < t.size(); ++i) {
    double sum = 0;
    for (int k = 0; k < n && (k + 0.5) * ds < t[i]; ++k) {
      const double s = (k + 0.5) * ds;
      sum += 2 * pi * pi / (T * T) * std::cos(2 * pi * s / T) * ramp(cs * (t[i] - s) / r) * ds;
    }
    u[i] = -P / (G * cs) * sum;
  }
  return u;
}

}  // namespace lamb
