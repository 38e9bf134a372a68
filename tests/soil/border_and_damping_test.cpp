// The border and the layers' damping, each by a vertical Hann pulse on a small patch run
// through the whole soil step (run file, half mesh on the symmetry plane, receivers) and
// compared with another run: a domain twice as large, a layer's damping changed. (Lamb's
// problem in closed form: spectral_lamb_test.cpp.)
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "simulation/simulation.h"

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
                             double time_step = 0, std::string site = "", int order = 4,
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

}  // namespace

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
