// soilfe against Lamb's problem in closed form (Pekeris, nu = 1/4; Mooney, nu = 1/3): the
// vertical surface response to a vertical Hann pulse on a small patch, run through the whole
// soil step (run file, half mesh on the symmetry plane, explicit scheme, receivers). The
// closed-form checks run the trilinear hexahedra (resolution.order 1; the spectral elements
// have their own in spectral_lamb_test.cpp); the border and the layers' damping are checked on
// the spectral elements, soilfe's default.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "lamb_closed_form.h"
#include "soil_simulation.h"

using namespace soil;

namespace {

struct Trace {
  std::vector<double> t, uz, vz;
};

// core_half_width and blend_radius: to give two domains the same mesh inside the smaller one
// (0: the defaults); site: the run file's "site" (default: an undamped half-space of nu).
std::vector<Trace> run_pulse(double nu, double radius, double size, double duration,
                             const std::string& points = "[[5, 0], [8, 0]]",
                             double core_half_width = 0, double blend_radius = 0,
                             double time_step = 0, std::string site = "", int order = 1,
                             const std::string& domain_extra = "", bool band_limited = false) {
  if (site.empty())
    site = R"({"halfspace": {"cs": 100, "nu": )" + std::to_string(nu) +
           R"(, "rho": 2000, "damping": 0}})";
  const std::string json = R"({
    "site": )" + site + R"(,
    "domain": {"radius": )" +
                           std::to_string(radius) + domain_extra + R"(},
    "resolution": {"fmax": 20, "order": )" +
                           std::to_string(order) + R"(, "element_size": )" + std::to_string(size) +
                           R"(},
    "time": {"duration": )" +
                           std::to_string(duration) +
                           (time_step > 0 ? ", \"step\": " + std::to_string(time_step) : "") +
                           R"(, "scheme": "explicit"},
    "load": {"pulse": {"kind": "hann", "amplitude": 1000, "duration": 0.08, "half_size": 0.05}},
    "receivers": {"points": )" +
                           points + R"(}
  })";
  PreparedRun prepared = prepare(parse_run_description(json, "lamb.json"));
  if (core_half_width > 0) {
    prepared.layout.mesh.core_fraction = core_half_width / radius;
    prepared.layout.mesh.blend_radius = blend_radius;
    prepared.mesh = make_hemisphere_mesh(prepared.layout.mesh);
  }
  REQUIRE(prepared.layout.mesh.half);
  const Receivers receivers = simulate(prepared, {.progress = false,
                                                  .output_interval = 0,
                                                  .output_directory = "",
                                                  .limit_band = band_limited})
                                  .at(0);
  std::vector<Trace> traces(receivers.size());
  for (std::size_t r = 0; r < receivers.size(); ++r) {
    traces[r].t = receivers.times();
    for (const auto& m : receivers.motion(r))
      traces[r].uz.push_back(m[2]), traces[r].vz.push_back(m[5]);
  }
  return traces;
}

// Linear interpolation of a sampled trace.
double at(const std::vector<double>& t, const std::vector<double>& u, double time) {
  if (time <= t.front()) return u.front();
  if (time >= t.back()) return u.back();
  const std::size_t k = std::upper_bound(t.begin(), t.end(), time) - t.begin();
  const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - w) * u[k - 1] + w * u[k];
}

// The delay of the computed trace behind the closed form over a time window: the shift that
// maximises their normalised correlation there (to 0.05 ms). A phase's arrival in the computation
// is its exact arrival plus this delay.
double delay(const std::vector<double>& t, const std::vector<double>& computed,
             const std::vector<double>& exact, double from, double to) {
  double best = -1e300, best_shift = 0;
  for (double shift = -0.01; shift <= 0.01; shift += 5e-5) {
    double c = 0, norm = 0;  // normalised, so that no shift wins by bringing in amplitude
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= from && t[i] <= to) {
        const double v = at(t, computed, t[i] + shift);
        c += v * exact[i], norm += v * v;
      }
    if (norm > 0 && c / std::sqrt(norm) > best) best = c / std::sqrt(norm), best_shift = shift;
  }
  return best_shift;
}

double minimum(const std::vector<double>& u) {
  return *std::min_element(u.begin(), u.end());
}

struct Errors {
  double peak, pulse;  // relative: the Rayleigh peak's, and the RMS of the Rayleigh pulse's
};

// Checks the issue's bars (unless only measuring) and returns the errors at each receiver
// (5 and 8 m).
std::array<Errors, 2> check_against_closed_form(double nu, double radius, double size = 0.3,
                                                bool bars = true) {
  const double cs = 100, G = 2000 * cs * cs, T = 0.08;
  const double cp = cs * std::sqrt((2 - 2 * nu) / (1 - 2 * nu)), cr = cs / lamb::rayleigh_tau(nu);
  const auto traces = run_pulse(nu, radius, size, 0.2);
  std::array<Errors, 2> errors{};
  for (std::size_t k = 0; k < traces.size(); ++k) {
    const double r = k == 0 ? 5 : 8;
    const auto& t = traces[k].t;
    const auto exact = lamb::hann_response(nu, cs, G, 1000, T, r, t);
    // The P phase alone arrives before the S wave; the Rayleigh pulse spans [r/c_R, r/c_R + T].
    const double p_arrival = r / cp + delay(t, traces[k].uz, exact, 0, r / cs);
    const double r_arrival = r / cr + delay(t, traces[k].uz, exact, r / cr, r / cr + T);
    const double peak = minimum(traces[k].uz), exact_peak = minimum(exact);
    INFO("r = " << r << " m: P arrival " << p_arrival << " s (exact " << r / cp
                << " s), Rayleigh arrival " << r_arrival << " s (exact " << r / cr
                << " s), Rayleigh peak " << peak << " m (exact " << exact_peak << " m)");
    if (bars) {
      CHECK(p_arrival == Approx(r / cp).epsilon(0.02));
      CHECK(r_arrival == Approx(r / cr).epsilon(0.02));
      CHECK(peak == Approx(exact_peak).epsilon(0.10));
    }
    double misfit = 0, norm = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= r / cp && t[i] <= (2 * radius - r) / cp)
        misfit += std::pow(traces[k].uz[i] - exact[i], 2), norm += exact[i] * exact[i];
    errors[k] = {std::abs(peak / exact_peak - 1), std::sqrt(misfit / norm)};
  }
  return errors;
}

}  // namespace

TEST_CASE("Lamb's problem, nu = 1/4 (Pekeris): arrivals, Rayleigh peak, and convergence") {
  // The bars on 0.3 m cells. Convergence where nothing but the mesh can err: at 5 m, until
  // the border's first echo can arrive ((2 R - r) / c_p, just after the Rayleigh peak there).
  // The trace's RMS error falls steadily (measured 4.1, 3.6, 3.1, 1.4 % for 0.6, 0.5, 0.4,
  // 0.3 m cells; second order would give 0.56 from 0.4 to 0.3 m). The peak's own error is
  // small and changes sign along the way (2.1, 2.9, 0.05, 0.5 %), so it is checked from the
  // coarsest to the finest only.
  const auto fine = check_against_closed_form(0.25, 12, 0.3);
  const auto coarse = check_against_closed_form(0.25, 12, 0.4, false);
  const auto coarsest = check_against_closed_form(0.25, 12, 0.6, false);
  INFO("at 5 m, RMS error until the border's echo "
       << coarsest[0].pulse << " (0.6 m), " << coarse[0].pulse << " (0.4 m), " << fine[0].pulse
       << " (0.3 m); peak error " << coarsest[0].peak << ", " << coarse[0].peak << ", "
       << fine[0].peak);
  CHECK(fine[0].pulse < 0.6 * coarse[0].pulse);
  CHECK(coarse[0].pulse < coarsest[0].pulse);
  CHECK(fine[0].peak < 0.5 * coarsest[0].peak);
}

TEST_CASE("Lamb's problem, nu = 1/3: P and Rayleigh arrivals and the Rayleigh peak (Mooney)") {
  check_against_closed_form(1.0 / 3.0, 12);
}

namespace {

// The largest difference between two runs' vertical velocities at each receiver, over the
// larger's peak there.
std::vector<double> echo(const std::vector<Trace>& small, const std::vector<Trace>& large) {
  std::vector<double> ratio;
  for (std::size_t k = 0; k < small.size(); ++k) {
    REQUIRE(small[k].t == large[k].t);
    double direct = 0, reflected = 0;
    for (std::size_t i = 0; i < small[k].t.size(); ++i) {
      direct = std::max(direct, std::abs(large[k].vz[i]));
      reflected = std::max(reflected, std::abs(small[k].vz[i] - large[k].vz[i]));
    }
    ratio.push_back(reflected / direct);
  }
  return ratio;
}

}  // namespace

TEST_CASE("border: the wave reflected back to the receivers, against a domain twice as large") {
  // The same pulse in a domain twice as large that holds the smaller one's mesh cell for cell
  // (the blend radius), with spherical layers beyond and no absorbing layer: until its own
  // border speaks ((4 R - r) / c_p), the difference is what the smaller one's border sent back.
  // Proportions of the reference case: R = 1.5 Rayleigh wavelengths at the response's dominant
  // frequency (reference: 32 m and 21 m at 8.8 Hz; here 12 m and 8.1 m at 11.5 Hz), receivers
  // within R / 2; traces low-passed at f_max as soilfe writes them. Measured: the perfectly
  // matched layer (default: two elements, 3 m) 0.20, 0.27, 0.31, 0.32, 0.31 % at 2-6 m (one
  // element: up to 1.4 %; without its tangential stretch s_t: up to 10 %); the dashpots and
  // springs alone 3.7, 5.1, 5.8, 5.9, 5.8 % (the trilinear hexahedra's: 3.2-4.8 %).
  const double nu = 1.0 / 3.0, R = 12, cp = 200, duration = (4 * R - 6) / cp;
  const std::string points = "[[2, 0], [3, 0], [4, 0], [5, 0], [6, 0]]";
  // One time step for all (below every limit), so that the traces compare sample by sample.
  const double dt = 3e-4;
  auto run = [&](double radius, double blend, const std::string& domain) {
    return run_pulse(nu, radius, 1.5, duration, points, 4.5, blend, dt, "", 4, domain, true);
  };
  const auto large = run(2 * R, R, R"(, "absorbing_layer": 0)");
  const std::vector<double> layer = echo(run(R, 0, ""), large);
  const std::vector<double> dashpots = echo(run(R, 0, R"(, "absorbing_layer": 0)"), large);
  for (std::size_t k = 0; k < layer.size(); ++k) {
    INFO("receiver at " << k + 2 << " m: echo " << 100 * layer[k] << " % with the layer, "
                        << 100 * dashpots[k] << " % with the dashpots alone");
    CHECK(layer[k] < 0.01);     // the issue's bar
    CHECK(dashpots[k] < 0.07);  // what the dashpots alone achieve
  }
}

TEST_CASE("border: the perfectly matched layer stays at rest once the waves have left") {
  // Classical PMLs can grow at late times; this one, over 2 s (6700 steps, 13 passages of the
  // S wave across the domain) after the pulse: the motion falls to 1e-4 of the peak and on.
  // Measured (low-passed at f_max): 9.9e-5 m/s in the first 0.25 s, 1.5e-8 from 1 to 1.4 s,
  // 4.7e-9 from 1.4 to 1.8 s; 2.3e-9 from 2 to 3 s in a longer run. (Unfiltered, above f_max,
  // about 1e-6 rings on in both this and the dashpots' border: the mesh's, not the layer's.)
  const auto t = run_pulse(1.0 / 3.0, 12, 1.5, 2.0, "[[2, 0], [6, 0]]", 0, 0, 0, "", 4, "", true);
  auto peak_between = [&](double from, double to) {
    double peak = 0;
    for (std::size_t i = 0; i < t[0].t.size(); ++i)
      if (t[0].t[i] >= from && t[0].t[i] < to)
        peak = std::max({peak, std::abs(t[0].vz[i]), std::abs(t[1].vz[i])});
    return peak;
  };
  // (The last 0.2 s are left out: the band limit's filter rings at the record's end.)
  const double first = peak_between(0, 0.25), middle = peak_between(1.0, 1.4),
               last = peak_between(1.4, 1.8);
  INFO("peak speed " << first << " m/s, from 1 s " << middle << ", from 1.4 s " << last);
  CHECK(middle < 3e-4 * first);
  CHECK(last < 1e-4 * first);
  CHECK(last < middle);
}

TEST_CASE("damping layer by layer: a lossier top layer damps the surface wave in between") {
  // The same elastic ground (c_s = 100 m/s, nu = 1/3), the same pulse; only xi differs. With a
  // 3 m top layer of xi = 0.08 over xi = 0.02, the Rayleigh wave (8 m long, so partly in the
  // layer) loses more than with 0.02 throughout and less than with 0.08 throughout; were the
  // layer's xi ignored, it would lose exactly as much as with 0.02. Measured on the spectral
  // elements (constant Q): 4.76, 3.82, 3.71 e-5 m/s (the layer holds most of the wave).
  auto site = [](double top, double below) {
    const std::string m = R"("cs": 100, "nu": 0.3333333333333333, "rho": 2000, "damping": )";
    return R"({"layers": [{"thickness": 3, )" + m + std::to_string(top) + R"(}], "halfspace": {)" +
           m + std::to_string(below) + "}}";
  };
  auto peak_speed = [&](double top, double below) {
    const auto traces =
        run_pulse(1.0 / 3.0, 10, 1.25, 0.15, "[[5, 0]]", 0, 0, 0, site(top, below), 4);
    double peak = 0;
    for (double v : traces[0].vz) peak = std::max(peak, std::abs(v));
    return peak;
  };
  const double low = peak_speed(0.02, 0.02), layered = peak_speed(0.08, 0.02),
               high = peak_speed(0.08, 0.08);
  INFO("peak vertical speed at 5 m: " << low << " (xi 0.02), " << layered << " (0.08 over 0.02), "
                                      << high << " (0.08) m/s");
  CHECK(layered < low * (1 - 0.2 * (1 - high / low)));
  CHECK(layered > high * (1 + 0.05 * (low / high - 1)));
}
