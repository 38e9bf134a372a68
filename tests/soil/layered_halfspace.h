#pragma once
// A layered half-space's surface response in the frequency-wavenumber domain, the independent
// reference for soilfe on layered sites: the direct stiffness method (Kausel and Roesset 1981;
// Kausel, Fundamental Solutions in Elastodynamics, 2006; the method of EDT, the ElastoDynamics
// Toolbox, Schevenels et al. 2009). For each frequency the P-SV stiffness matrices of the
// layers (4 x 4, displacements and tractions at their top and bottom) and of the half-space
// (2 x 2) are assembled (condensed from the bottom up), and solved for the surface vertical
// displacement per unit vertical load, G(k, omega); the surface motion at distance r under an
// axisymmetric pressure of resultant P is then the Hankel transform
//   u_z(r, omega) = P(omega) / (2 pi) int_0^inf G(k, omega) L(k) J0(k r) k dk,
// L(k) = 2 J1(k a) / (k a) for a uniform disc of radius a (1 for a point load). The static
// asymptote of G at large k, G_inf = (1 - nu) / (mu k) of the top layer (Boussinesq's), is
// subtracted and integrated in closed form; the rest is integrated by Simpson's rule on a
// uniform k grid up to k_max.
//
// Damping is HYSTERETIC (frequency independent, the soil-dynamics convention): each material's
// moduli are mu* = mu (1 + 2 i xi) and (lambda + 2 mu)* = (lambda + 2 mu)(1 + 2 i xi) for
// omega > 0 (conjugate for omega < 0), mu = rho c_s^2 and lambda + 2 mu = rho c_p^2 from the
// given speeds (the given speeds are those of the real parts of the moduli, at every frequency:
// no dispersion; soilfe's causal constant-Q solid instead holds them at its band's geometric
// centre, 7.1 Hz for 1-50 Hz, and is slightly stiffer above). xi = 0 is allowed.
//
// Poles on the real k axis (the Rayleigh pole, a layered site's modes) are moved off it by a
// COMPLEX FREQUENCY omega - i eta (the exponential window method: the transform of u(t)
// exp(-eta t) is computed, the load's transform taken at the same complex frequency, and the
// result multiplied by exp(eta t)), exact for an undamped (or any causal) ground whatever eta;
// it also attenuates the Fourier series' wrap-around by exp(-eta T_period). No artificial
// damping is added. The time histories are Fourier sums at the requested times (frequencies
// n / T_period up to f_max; content above f_max is dropped, so f_max should lie where the
// pulse's spectrum is negligible or the traces be low-passed below it).
#include <complex>
#include <functional>
#include <vector>

namespace soil::testing {

struct LayeredMaterial {
  double thickness = 0;  // [m]; ignored for the half-space
  double cs = 0;         // shear-wave speed [m/s]
  double cp = 0;         // pressure-wave speed [m/s]; 0: from nu
  double nu = 1.0 / 3.0;
  double rho = 0;  // [kg/m^3]
  double xi = 0;   // hysteretic damping ratio
};

struct LayeredSite {
  std::vector<LayeredMaterial> layers;  // from the surface down
  LayeredMaterial halfspace;
};

enum class PulseShape { hann, ricker, smoothed_step };

// The resultant P(t), pressing down, of soilfe's test pulse (soil/loads/moving_loads.cpp):
// hann P sin^2(pi t / T) on [0, T]; ricker P (1 - 2 a^2) exp(-a^2), a = pi f0 (t - 1.5 / f0);
// smoothed step P (1 - cos(pi t / T)) / 2 on [0, T], then P. Spread uniformly over a disc of
// radius `disc_radius`, or over a square of half-size `half_size` (soilfe's patch), which is
// taken as the disc of the same resultant and the same polar second moment, a = 2 b / sqrt(3)
// (their axisymmetric transforms differ by O((k b)^4): below 1e-5 at k b = 0.2); both 0: a
// point load.
struct PulseSpec {
  PulseShape kind = PulseShape::hann;
  double amplitude = 0;  // P [N]
  double duration = 0;   // hann T; smoothed step rise time [s]
  double frequency = 0;  // ricker f0 [Hz]
  double half_size = 0;  // square patch's half-size b [m]
  double disc_radius = 0;
  double resultant(double t) const;  // P(t) [N]
};

struct ReferenceOptions {
  double f_max = 60;  // highest frequency summed [Hz]
  double period = 0;  // the Fourier series' period [s]; 0: max(1 s, 4 times the last time)
  double eta = 0;     // the window's decay [1/s]; 0: 6 / period
  double dk = 0.01;   // wavenumber step [rad/m]
  // k_max at frequency f: k_factor 2 pi max(f, f_max / 4) / (slowest c_s) + 20 / max(a, 1 m),
  // a the load's radius (the load factor's own decay).
  double k_factor = 8;
  // 0: hysteretic damping (above). > 0: instead Kjartansson's causal constant Q, moduli
  // M (i omega / omega_r)^(2 gamma) cos^2(pi gamma / 2), tan(pi gamma) = 2 xi, so that the
  // given speeds are the phase speeds at this frequency [Hz] (soilfe's convention: its band's
  // geometric centre, 7.07 Hz for 1-50 Hz); for comparing like with like.
  double causal_reference_hz = 0;
  // Set: instead, the moduli M factor(xi, omega) (a causal model's own, at the complex
  // frequency), for the model's error alone against the hysteretic reference.
  std::function<std::complex<double>(double xi, std::complex<double> omega)> modulus_factor = {};
};

// Surface vertical motion (z up, a downward load pushes it down) at each distance and time:
// result[i][j] at distances[i], times[j].
struct SurfaceMotion {
  std::vector<std::vector<double>> displacement, velocity;  // [m], [m/s]
};
SurfaceMotion layered_surface_motion_z(const LayeredSite& site, const PulseSpec& load,
                                       const std::vector<double>& distances,
                                       const std::vector<double>& times,
                                       const ReferenceOptions& options = {});

// The vertical surface velocity at horizontal distance r [m/s], z up.
std::vector<double> layered_surface_velocity_z(const LayeredSite& site, const PulseSpec& load,
                                               double r, const std::vector<double>& times,
                                               const ReferenceOptions& options = {});

// G(k, omega): the surface's vertical displacement per unit vertical surface traction in the
// wavenumber domain (z down, both) [m^3/N], at a complex frequency (omega - i eta, eta > 0, with
// time factor exp(i omega t)); exposed for the tests (the large-k asymptote).
std::complex<double> layered_surface_flexibility(const LayeredSite& site, double k,
                                                 std::complex<double> omega);

}  // namespace soil::testing
