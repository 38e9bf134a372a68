// Spectra against signals whose content is known in closed form.
#include "io/spectra.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace bumpwave;

TEST_CASE("a sinusoid's spectrum peaks at its frequency with amplitude A T / 2") {
  const double dt = 1e-3, A = 2e-4, f0 = 12.5;
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) v.push_back(A * std::sin(2 * std::numbers::pi * f0 * i * dt));
  const auto s = amplitude_spectrum(v, dt, {5.0, 12.5, 20.0});
  CHECK(s[1] == Approx(A * 2.0 / 2).epsilon(1e-3));  // T = 2 s
  CHECK(s[0] < 1e-3 * s[1]);
  CHECK(s[2] < 1e-3 * s[1]);
}

TEST_CASE("third-octave bands hold the signal's RMS in the band of its frequency") {
  const double dt = 1e-3, A = 1e-3, f0 = 16.0;  // 16 Hz is a band centre (10^1.2 = 15.85)
  std::vector<double> v;
  for (int i = 0; i < 4000; ++i) v.push_back(A * std::sin(2 * std::numbers::pi * f0 * i * dt));
  const auto bands = third_octave_bands(v, dt, 1.0, 50.0);
  REQUIRE(bands.size() == 18);  // 1.0 ... 50.1 Hz
  double total = 0;
  for (const Band& b : bands) {
    total += b.rms * b.rms;
    if (b.lower <= f0 && f0 < b.upper) CHECK(b.rms == Approx(A / std::sqrt(2.0)).epsilon(0.01));
  }
  CHECK(std::sqrt(total) == Approx(A / std::sqrt(2.0)).epsilon(0.01));  // Parseval
  CHECK(bands[10].centre == Approx(10.0));
}
