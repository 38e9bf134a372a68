// The layered half-space reference (direct stiffness method in the frequency-wavenumber
// domain, layered_halfspace.h) checked on its own: a stack of layers of one material is the
// homogeneous half-space; the homogeneous half-space is Lamb's problem (Mooney's closed form,
// the load and low-pass of spectral_lamb_test.cpp); its wavenumber quadrature and complex
// frequency converge.
#include "layered_halfspace.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "io/spectra.h"
#include "lamb_closed_form.h"

using namespace soil::testing;

namespace {

// RMS of a - b over RMS of b, both low-passed at f_max (each trace on its own, as soilfe's are),
// over t <= until.
double rms_error(const std::vector<double>& a, const std::vector<double>& b,
                 const std::vector<double>& t, double fmax, double until) {
  const double dt = t[1] - t[0];
  const auto fa = bumpwave::low_pass(a, dt, fmax), fb = bumpwave::low_pass(b, dt, fmax);
  double misfit = 0, norm = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] <= until) misfit += std::pow(fa[i] - fb[i], 2), norm += fb[i] * fb[i];
  return std::sqrt(misfit / norm);
}

std::vector<double> time_grid(double dt, double end) {
  std::vector<double> t;
  for (int i = 0; i * dt <= end; ++i) t.push_back(i * dt);
  return t;
}

// The benchmark's site (tools/bench/layered_site.cpp): 3 m of c_s 150 over c_s 250.
LayeredSite two_layer_site(double xi_layer, double xi_halfspace) {
  return {{{3, 150, 0, 1.0 / 3.0, 1800, xi_layer}}, {0, 250, 0, 1.0 / 3.0, 1900, xi_halfspace}};
}

const PulseSpec ricker{PulseShape::ricker, 1000, 0, 20, 0.05, 0};

}  // namespace

TEST_CASE("layered reference: layers of the half-space's material are the half-space",
          "[layered]") {
  const LayeredMaterial ground{0, 200, 0, 1.0 / 3.0, 1800, 0.02};
  LayeredMaterial l1 = ground, l2 = ground;
  l1.thickness = 1.7, l2.thickness = 2.9;
  const LayeredSite homogeneous{{}, ground}, stacked{{l1, l2}, ground};
  // The flexibilities, frequency by frequency (a complex frequency, as the reference uses).
  double worst = 0;
  for (double f : {0.0, 1.0, 10.0, 40.0})
    for (double k : {0.01, 0.5, 2.0, 6.0, 30.0}) {
      const std::complex<double> omega{2 * std::numbers::pi * f, -3};
      const auto a = layered_surface_flexibility(homogeneous, k, omega);
      const auto b = layered_surface_flexibility(stacked, k, omega);
      worst = std::max(worst, std::abs(a - b) / std::abs(a));
    }
  INFO("largest relative difference of G(k, omega) " << worst);
  CHECK(worst < 1e-9);
  // The traces.
  const auto t = time_grid(5e-4, 0.2);
  const PulseSpec hann{PulseShape::hann, 1000, 0.03, 0, 0.05, 0};
  const ReferenceOptions options{.f_max = 80};
  const auto a = layered_surface_motion_z(homogeneous, hann, {3, 9}, t, options).velocity;
  const auto b = layered_surface_motion_z(stacked, hann, {3, 9}, t, options).velocity;
  for (int i = 0; i < 2; ++i) {
    const double e = rms_error(b[i], a[i], t, 1e9, t.back());
    INFO("receiver " << i << ": relative RMS difference " << e);
    CHECK(e < 1e-6);
  }
  // A layer split in two is the same layer.
  const LayeredSite one = two_layer_site(0.03, 0.02);
  LayeredSite split = one;
  split.layers = {one.layers[0], one.layers[0]};
  split.layers[0].thickness = 1.1, split.layers[1].thickness = 1.9;
  const auto c = layered_surface_motion_z(one, ricker, {4}, t, options).velocity;
  const auto d = layered_surface_motion_z(split, ricker, {4}, t, options).velocity;
  const double e = rms_error(d[0], c[0], t, 1e9, t.back());
  INFO("a layer split in two: relative RMS difference " << e);
  CHECK(e < 1e-6);
}

// Measured: 0.20, 0.35, 0.53 % at 5, 10, 20 m (with the closed form sampled 5 times finer in
// tau, 8 times in its angle and 4 times in the convolution: 0.05, 0.08, 0.13 %; the difference
// is the closed form's own discretisation; the reference's own parameters move it by < 0.002 %).
TEST_CASE("layered reference: the homogeneous half-space is Lamb's problem at 5, 10, 20 m",
          "[layered]") {
  // spectral_lamb_test.cpp's case: nu = 1/3, c_s 100, rho 2000, Hann 1 kN over 0.08 s on a
  // patch of half-size 0.05 m, vertical displacement low-passed at 20 Hz.
  constexpr double cs = 100, rho = 2000, nu = 1.0 / 3.0, T = 0.08, P = 1000, fmax = 20;
  const LayeredSite site{{}, {0, cs, 0, nu, rho, 0}};
  const PulseSpec hann{PulseShape::hann, P, T, 0, 0.05, 0};
  const std::vector<double> distances = {5, 10, 20};
  const double cr = cs / lamb::rayleigh_tau(nu);
  const auto t = time_grid(5e-4, distances.back() / cr + 1.5 * T);
  const auto u = layered_surface_motion_z(site, hann, distances, t, {.f_max = 60}).displacement;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const double r = distances[i];
    const auto exact = lamb::hann_response(nu, cs, rho * cs * cs, P, T, r, t);
    const double e = rms_error(u[i], exact, t, fmax, r / cr + 1.5 * T);
    INFO("r = " << r << " m: RMS error " << e);
    CHECK(e < 0.01);
  }
}

// The quadrature and the complex frequency, on the benchmark's site (Ricker 20 Hz, 2-16 m,
// low-passed at 50 Hz; base: dk 0.01 rad/m, k_factor 8, eta 6 /s, period 1 s, f_max 80 Hz).
// Measured, undamped / damped (xi 0.03 over 0.02), largest change over the four receivers: dk
// halved 3.3e-6 / 1.3e-6, k_max doubled 4.9e-5 / 5.4e-5, eta doubled 4.3e-5 / 4.8e-5 (the
// complex frequency changes nothing beyond 0.005 %, hysteretic damping included), f_max 120 Hz
// 3.5e-5 / 3.9e-5 (f_max 50 Hz, the low-pass's own cut-off, would cost 0.1-0.3 %: the trace's
// window leaks the band above it into the band kept).
TEST_CASE("layered reference: wavenumber step, k_max and the complex frequency converge",
          "[layered]") {
  const auto t = time_grid(5e-4, 0.25);
  const std::vector<double> distances = {2, 4, 8, 16};
  const ReferenceOptions base{.f_max = 80};
  for (const LayeredSite& site : {two_layer_site(0, 0), two_layer_site(0.03, 0.02)}) {
    const auto ref = layered_surface_motion_z(site, ricker, distances, t, base).velocity;
    struct Variant {
      const char* name;
      ReferenceOptions options;
    };
    const Variant variants[] = {
        {"dk halved", {.f_max = 80, .dk = base.dk / 2}},
        {"k_max doubled", {.f_max = 80, .k_factor = 2 * base.k_factor}},
        {"eta doubled", {.f_max = 80, .eta = 12}},
        {"f_max 120 Hz", {.f_max = 120}},
    };
    for (const auto& v : variants) {
      const auto other = layered_surface_motion_z(site, ricker, distances, t, v.options).velocity;
      for (std::size_t i = 0; i < distances.size(); ++i) {
        const double e = rms_error(other[i], ref[i], t, 50, t.back());
        INFO((site.layers[0].xi > 0 ? "damped" : "undamped")
             << ", " << v.name << ", r = " << distances[i] << " m: change " << e);
        CHECK(e < 1e-3);
      }
    }
  }
}

// Kjartansson's causal constant Q (the option that holds the speeds at a reference frequency,
// soilfe's convention) is causal: the complex frequency changes nothing. Measured: 4.5e-5 at 2
// m, 1.9e-5 at 16 m.
TEST_CASE("layered reference: the causal constant-Q option is independent of the complex frequency",
          "[layered]") {
  const auto t = time_grid(5e-4, 0.25);
  const std::vector<double> distances = {2, 16};
  const LayeredSite site = two_layer_site(0.03, 0.02);
  const double f_ref = std::sqrt(50.0);
  const auto a = layered_surface_motion_z(site, ricker, distances, t,
                                          {.f_max = 80, .causal_reference_hz = f_ref})
                     .velocity;
  const auto b = layered_surface_motion_z(site, ricker, distances, t,
                                          {.f_max = 80, .eta = 12, .causal_reference_hz = f_ref})
                     .velocity;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const double e = rms_error(b[i], a[i], t, 50, t.back());
    INFO("r = " << distances[i] << " m: change " << e);
    CHECK(e < 1e-3);
  }
}
