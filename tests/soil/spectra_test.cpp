// Spectra against signals whose content is known in closed form.
#include "io/spectra.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "io/real_dft.h"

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

// The fast transforms (io/real_dft.h) against the direct sums, on lengths kissfft takes as they
// are (7400 = 2^3 5^2 37, 13) and ones of a large prime factor (2 x 3701, 2 x 101), by
// Bluestein's: the spectrum to 1e-12 of its largest value, and back to the series.
TEST_CASE("real DFTs of any length are the direct Fourier sums, and invert") {
  for (std::size_t n : {7400UL, 7402UL, 13UL, 202UL}) {
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j)
      x[j] = std::sin(0.37 * j) + 0.3 * std::cos(0.011 * j * j) + (j == n / 3 ? 2.0 : 0.0);
    const std::vector<std::complex<double>> X = real_dft(x);
    REQUIRE(X.size() == n / 2 + 1);
    double largest = 0, error = 0;
    for (std::size_t k = 0; k < X.size(); k += 1 + n / 300) {
      std::complex<double> direct = 0;
      for (std::size_t j = 0; j < n; ++j)
        direct += x[j] * std::polar(1.0, -2 * std::numbers::pi * double((j * k) % n) / double(n));
      largest = std::max(largest, std::abs(direct)),
      error = std::max(error, std::abs(X[k] - direct));
    }
    INFO("n = " << n);
    CHECK(error < 1e-12 * largest);
    const std::vector<double> back = inverse_real_dft(X, n);
    double misfit = 0;
    for (std::size_t j = 0; j < n; ++j) misfit = std::max(misfit, std::abs(back[j] - x[j]));
    CHECK(misfit < 1e-12);
  }
}
