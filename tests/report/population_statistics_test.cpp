#include "population_statistics.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using report::percentile;
using report::period_dose;

TEST_CASE("percentiles: linear between the sorted samples, as R's and NumPy's default") {
  const std::vector<double> five = {5, 1, 4, 2, 3};  // unsorted on purpose
  CHECK(percentile(five, 0) == 1);
  CHECK(percentile(five, 0.5) == 3);
  CHECK(percentile(five, 0.9) == Approx(4.6));  // h = 0.9 * 4 = 3.6: 4 + 0.6 (5 - 4)
  CHECK(percentile(five, 1) == 5);
  CHECK(percentile({7}, 0.95) == 7);
  CHECK_THROWS_AS(percentile({}, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(percentile(five, 1.5), std::invalid_argument);
  // A large sample of a known distribution: the exponential's quantile -ln(1 - p).
  std::mt19937_64 random(3);
  std::vector<double> samples;
  for (int i = 0; i < 200000; ++i)
    samples.push_back(-std::log(1 - static_cast<double>(random() >> 11) * 0x1.0p-53));
  for (const double p : {0.5, 0.9, 0.95, 0.99})
    CHECK(percentile(samples, p) == Approx(-std::log(1 - p)).epsilon(0.02));
}

TEST_CASE("a period's dose: N equal events give N^(1/4) times one's (BS 6472-1)") {
  CHECK(period_dose({0.1}, 16) == Approx(0.2));
  // Four sampled passages stand for a period of 64: 16 of each.
  const std::vector<double> four = {0.1, 0.1, 0.2, 0.05};
  const double expected = std::pow(16 * (2 * 1e-4 + 16e-4 + 6.25e-6), 0.25);
  CHECK(period_dose(four, 64) == Approx(expected));
  CHECK(period_dose(four, 0) == 0);
  CHECK(period_dose({}, 10) == 0);
}
