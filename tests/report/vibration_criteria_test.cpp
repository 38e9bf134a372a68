// Guide values against the standards' tables, read by hand at and between their corners.
#include "vibration_criteria.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "vibration_dose.h"

using namespace report;

TEST_CASE("DIN 4150-3: lines 1-3 at and between the corner frequencies") {
  CHECK(din4150_guide_value(2, 1) == Approx(5));
  CHECK(din4150_guide_value(2, 10) == Approx(5));
  CHECK(din4150_guide_value(2, 30) == Approx(10));  // halfway from 5 to 15 mm/s
  CHECK(din4150_guide_value(2, 50) == Approx(15));
  CHECK(din4150_guide_value(2, 75) == Approx(17.5));
  CHECK(din4150_guide_value(2, 100) == Approx(20));
  CHECK(din4150_guide_value(2, 200) == Approx(20));
  CHECK(din4150_guide_value(1, 5) == Approx(20));
  CHECK(din4150_guide_value(1, 30) == Approx(30));
  CHECK(din4150_guide_value(1, 100) == Approx(50));
  CHECK(din4150_guide_value(3, 5) == Approx(3));
  CHECK(din4150_guide_value(3, 30) == Approx(5.5));
  CHECK(din4150_guide_value(3, 100) == Approx(10));
  CHECK_THROWS(din4150_guide_value(4, 10));
}

TEST_CASE("BS 7385-2: line 1 flat, line 2 rising from 15 mm/s at 4 Hz to 50 mm/s at 40 Hz") {
  CHECK(bs7385_guide_value(1, 10) == Approx(50));
  CHECK(bs7385_guide_value(2, 2) == Approx(15));
  CHECK(bs7385_guide_value(2, 4) == Approx(15));
  CHECK(bs7385_guide_value(2, 9.5) == Approx(17.5));
  CHECK(bs7385_guide_value(2, 15) == Approx(20));
  CHECK(bs7385_guide_value(2, 27.5) == Approx(35));
  CHECK(bs7385_guide_value(2, 40) == Approx(50));
  CHECK(bs7385_guide_value(2, 80) == Approx(50));
  CHECK_THROWS(bs7385_guide_value(3, 10));
}

TEST_CASE("BS 5228-2: the perception scale's thresholds 0.14, 0.3, 1 and 10 mm/s") {
  CHECK(bs5228_perception(0.1) == "below perception");
  CHECK(bs5228_perception(0.2) == "just perceptible in the most sensitive situations");
  CHECK(bs5228_perception(0.5) == "just perceptible in residential settings");
  CHECK(bs5228_perception(2) == "likely to cause complaint; tolerable with prior warning");
  CHECK(bs5228_perception(20) == "likely intolerable for more than a brief exposure");
}

TEST_CASE("BS 6472-1 weightings: W_b and W_d have the shapes of BS 6841 / ISO 2631-1") {
  // W_d: flat (1) below its 2 Hz transition, then falling as 1/f.
  CHECK(weighting(Weighting::wd_horizontal, 1.0) == Approx(1.0).epsilon(0.1));
  CHECK(weighting(Weighting::wd_horizontal, 16.0) == Approx(2.0 / 16.0).epsilon(0.1));
  // W_b: the upward step from (2.5/4)^2 = 0.39 at low frequencies to 1 above 4 Hz, flat to
  // 16 Hz, then 1/f; the band limits at 0.4 and 100 Hz.
  CHECK(weighting(Weighting::wb_vertical, 1.0) == Approx(0.39).epsilon(0.15));
  CHECK(weighting(Weighting::wb_vertical, 8.0) == Approx(1.0).epsilon(0.1));
  CHECK(weighting(Weighting::wb_vertical, 64.0) == Approx(16.0 / 64.0).epsilon(0.15));
  CHECK(weighting(Weighting::wb_vertical, 0.1) < 0.1);
}

TEST_CASE("vibration dose of a steady sinusoid: (3 T / 8)^(1/4) times its weighted amplitude") {
  // v = V sin(omega t) over T: a = omega V cos(omega t), a_w = |W(f)| a; for whole periods
  // the integral of cos^4 is 3 T / 8.
  const double f = 8.0, V = 1e-3, T = 2.0, dt = 1e-3;
  std::vector<double> v;
  for (int i = 0; i < static_cast<int>(T / dt); ++i)
    v.push_back(V * std::sin(2 * std::numbers::pi * f * i * dt));
  const double amplitude = 2 * std::numbers::pi * f * V * weighting(Weighting::wb_vertical, f);
  const double expected = amplitude * std::pow(3 * T / 8, 0.25);
  // The record starts and stops abruptly: its ends' transients cost a little.
  CHECK(vibration_dose(v, dt, Weighting::wb_vertical) == Approx(expected).epsilon(0.03));
}
