// The viscoelastic ground fitted to the hysteretic modulus (operator/hysteretic_damping_fit.h),
// checked by hand from the generalised Maxwell body's modulus, and the run file's refusals.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "operator/hysteretic_damping_fit.h"
#include "setup/response_frequency.h"
#include "setup/run_description.h"

using namespace soil;

namespace {

using cd = std::complex<double>;
constexpr double two_pi = 2 * std::numbers::pi;

// M(f) / M_h by hand: a - sum_l b_l w_l / (w_l + i w), b_l = a scale Y_l, a the layer's M_U / M_h
// (for a layer of xi `ratio` times the fitted one).
cd by_hand(const ViscoelasticDamping& d, double f, double ratio = 1) {
  const double scale = d.layer_scale(ratio), a = d.unrelaxed_factor(scale), w = two_pi * f;
  cd m = a;
  for (std::size_t l = 0; l < d.weights.size(); ++l) {
    const double wl = d.relaxation_frequencies[l];
    m -= a * scale * d.weights[l] * wl / cd(wl, w);
  }
  return m;
}

}  // namespace

TEST_CASE("hysteretic fit: M / M_h close to 1 + 2 i xi over the band, passive, by hand") {
  // A 20 Hz Ricker's band (11-43 Hz), uniform in log f: Re within 1.3 %, Im within 0.014 of
  // 0.06 (measured: 1.2 % and 0.0125: the losses A / f + B f of mechanisms outside the band,
  // which keep the dispersion small; the loads' weight narrows both where their energy is).
  const double xi = 0.03, f1 = 11, f2 = 43;
  const ViscoelasticDamping d = fit_hysteretic(xi, f1, f2);
  REQUIRE(d.active());
  CHECK(d.model == DampingModel::hysteretic);
  for (double y : d.weights) CHECK(y > 0);  // b_l >= 0, unused mechanisms dropped
  for (double f = f1; f <= f2 * 1.0001; f *= std::pow(f2 / f1, 0.1)) {
    INFO("f = " << f << " Hz");
    const cd m = by_hand(d, f);
    CHECK(std::abs(m.real() - 1) < 0.013);
    CHECK(std::abs(m.imag() - 2 * xi) < 0.014);
    // The printed xi(f) and c(f) / c against the modulus by hand: xi = Im / (2 Re), and the
    // phase speed over sqrt(M_h / rho) is 1 / Re((M / M_h)^(-1/2)).
    CHECK(d.ratio_at(f) == Approx(0.5 * m.imag() / m.real()).epsilon(1e-12));
    CHECK(d.speed_ratio(f) == Approx(1 / std::real(std::pow(m, -0.5))).epsilon(1e-12));
    CHECK(std::abs(d.speed_ratio(f) - 1) < 0.008);
  }
  // Far less dispersive across the band than constant Q (Kjartansson: (f2 / f1)^gamma - 1,
  // 2.6 % at xi 0.03): measured 1.2 %.
  const double gamma = std::atan(2 * xi) / std::numbers::pi;
  CHECK(d.speed_ratio(f2) / d.speed_ratio(f1) - 1 < 0.5 * (std::pow(f2 / f1, gamma) - 1));
  // Stiffer unrelaxed (the explicit step falls as 1 / sqrt(a)), not by much.
  CHECK(d.unrelaxed_factor() > 1);
  CHECK(d.unrelaxed_factor() < 1.3);
  CHECK_FALSE(fit_hysteretic(0, f1, f2).active());
}

TEST_CASE("hysteretic fit: a layer's scaled weights are the fit to its own xi") {
  // xi 0.02 from the 0.03 fit (each layer's scale and M_U) against a fit to 0.02 itself: the
  // problem is linear in xi (a - 1 and b with it), so they agree to rounding. (Scaling Y = b / a
  // by the ratio alone was 0.003 off: a - 1 is about 6 xi.)
  const ViscoelasticDamping d = fit_hysteretic(0.03, 11, 43), own = fit_hysteretic(0.02, 11, 43);
  for (double f : {11.0, 20.0, 43.0}) {
    INFO("f = " << f << " Hz");
    CHECK(std::abs(by_hand(d, f, 2.0 / 3.0) - by_hand(own, f)) < 1e-9);
  }
}

TEST_CASE("hysteretic fit: weighted by the spectrum, closer where the weight is") {
  // All the weight near 20 Hz: the fit is nearly exact there (a two-parameter family at one
  // frequency), while a uniform weight spreads its error over the band.
  const auto narrow = [](double f) { return std::exp(-std::pow(std::log(f / 20) / 0.05, 2)); };
  const ViscoelasticDamping d = fit_hysteretic(0.03, 11, 43, {.weight = narrow});
  const cd m = by_hand(d, 20);
  CHECK(std::abs(m - cd(1, 0.06)) < 1e-3);
  CHECK_THROWS_AS(fit_hysteretic(0.03, 43, 11), std::invalid_argument);
  CHECK_THROWS_AS(fit_hysteretic(0.03, 11, 43, {.mechanisms = 9}), std::invalid_argument);
}

TEST_CASE("hysteretic damping: the band of the loads' energy for a Ricker pulse") {
  // A 20 Hz Ricker's velocity energy f^6 exp(-2 f^2 / f0^2): 1 % below 11.1 Hz, 1 % above
  // 42.8 Hz (its quantiles integrated apart, on a 0.01 Hz grid).
  const RunDescription run = parse_run_description(
      R"({"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02},
                   "damping_model": "hysteretic"},
          "domain": {"radius": 20}, "resolution": {"fmax": 50}, "time": {"duration": 0.25},
          "load": {"pulse": {"kind": "ricker", "frequency": 20, "amplitude": 1000}},
          "receivers": {"line": {"distances": [2, 4]}}})",
      "run.json");
  CHECK(run.site.damping_model() == DampingModel::hysteretic);
  const DampingBand b = loads_band(run, {});
  CHECK(b.low == Approx(11.1).margin(0.4));
  CHECK(b.high == Approx(42.8).margin(0.4));
}

namespace {

std::string error_of(const std::string& site_extra, const std::string& fmax = "50") {
  try {
    parse_run_description(
        R"({"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02})" +
            site_extra + R"(}, "domain": {"radius": 20}, "resolution": {"fmax": )" + fmax +
            R"(}, "time": {"duration": 0.25},
            "load": {"pulse": {"kind": "ricker", "frequency": 20, "amplitude": 1000}},
            "receivers": {"line": {"distances": [2, 4]}}})",
        "run.json");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("site.damping_model and site.damping_band: bad values refused by field") {
  CHECK(error_of(R"(, "damping_model": "constant_q")") == "no error");
  CHECK(error_of(R"(, "damping_model": "hysteretic", "damping_band": [5, 40])") == "no error");
  CHECK_THAT(error_of(R"(, "damping_model": "rayleigh")"),
             Catch::Contains("run.json: site.damping_model: must be \"constant_q\" or "
                             "\"hysteretic\" (got \"rayleigh\")"));
  CHECK_THAT(error_of(R"(, "damping_model": "hysteretic", "reference_frequency": 10)"),
             Catch::Contains("run.json: site.reference_frequency: is the constant-Q model's"));
  CHECK_THAT(error_of(R"(, "damping_band": [5, 40])"),
             Catch::Contains("run.json: site.damping_band: is the hysteretic model's"));
  CHECK_THAT(error_of(R"(, "damping_model": "hysteretic", "damping_band": [5, 80])"),
             Catch::Contains("run.json: site.damping_band: must be [f1, f2] with 0.1 Hz <= f1, "
                             "f2 >= 1.5 f1 and f2 <= 50 Hz (resolution.fmax) (got [5, 80])"));
  CHECK_THAT(error_of(R"(, "damping_model": "hysteretic", "damping_band": [20, 25])"),
             Catch::Contains("site.damping_band: must be [f1, f2]"));
  CHECK_THAT(error_of(R"(, "damping_model": "hysteretic", "damping_band": 20)"),
             Catch::Contains("run.json: site.damping_band: must be [f1, f2] in Hz"));
}
