// Road profiles: exact heights and slopes, seeded roughness, files and specs with errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "road/iso8608_roughness.h"
#include "road/profile_shapes.h"
#include "road/road_spec.h"

using namespace bumpwave;
namespace fs = std::filesystem;

namespace {

// The slope must be the derivative of the height wherever the profile is smooth.
void check_slope(const RoadProfile& road, double from, double to) {
  for (double s = from; s <= to; s += 0.0137) {
    const double h = 1e-6, fd = (road.height(s + h) - road.height(s - h)) / (2 * h);
    if (std::abs(road.slope(s + 2 * h) - road.slope(s - 2 * h)) > 1e-9) continue;  // a kink
    INFO("s = " << s);
    CHECK(road.slope(s) == Approx(fd).margin(1e-6));
  }
}

std::string error_of(const std::string& spec) {
  try {
    parse_road(spec, 5.0);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("closed-form bumps have their heights and exact slopes") {
  const TrapezoidBump plateau(2.0, 0.054, 0.4, 0.9, 0.4);
  CHECK(plateau.height(1.99) == 0);
  CHECK(plateau.height(2.2) == Approx(0.027));
  CHECK(plateau.height(3.0) == Approx(0.054));
  CHECK(plateau.height(3.5) == Approx(0.027));
  CHECK(plateau.end() == Approx(3.7));
  check_slope(plateau, 1.5, 4.2);
  const HalfSineBump sine(2.0, 0.054, 1.7);
  CHECK(sine.height(2.85) == Approx(0.054));
  check_slope(sine, 1.5, 4.2);
  const CircularHump arc(0.0, 0.1, 4.0);
  CHECK(arc.height(2.0) == Approx(0.1));
  CHECK(arc.height(0.0) == Approx(0).margin(1e-12));
  check_slope(arc, 0.01, 3.99);
  const StepOrCleat cleat(1.0, 0.02, 0.05);
  CHECK(cleat.height(1.01) == 0.02);
  CHECK(cleat.height(1.06) == 0);
}

TEST_CASE("ISO 8608 roughness: the class's spectral level and a reproducible seed") {
  const Iso8608Roughness b('B', 7, 0, 2000), again('B', 7, 0, 2000), other('B', 8, 0, 2000);
  CHECK(b.height(123.4) == again.height(123.4));
  CHECK(b.height(123.4) != other.height(123.4));
  check_slope(b, 10, 12);
  // Variance = integral of Gd over 0.011..2.83 cycle/m = Gd(n0) n0^2 (1/0.011 - 1/2.83).
  const double expected = 64e-6 * 0.01 * (1 / 0.011 - 1 / 2.83);
  double sum = 0, count = 0;
  for (double s = 2; s < 1998; s += 0.05) sum += b.height(s) * b.height(s), ++count;
  CHECK(sum / count == Approx(expected).epsilon(0.25));
  CHECK(Iso8608Roughness::spectral_density_n0('E') == Approx(4096e-6));
  // The interpolated grid against the cosines' sum itself, far along the road too.
  double worst = 0;
  for (double s = 2.003; s < 1998; s += 0.7771)
    worst = std::max(worst, std::abs(b.height(s) - b.exact_height(s)));
  CHECK(worst < 1e-5 * std::sqrt(expected));
}

TEST_CASE("road specs: shapes, sums and their errors") {
  const RoadSpec r = parse_road("trapezoid:height=0.054,length=1.7,ramp=0.4", 5.0);
  CHECK(r.start == 5.0);
  CHECK(r.end == Approx(6.7));
  CHECK(r.profile->height(5.85) == Approx(0.054));
  const RoadSpec sum =
      parse_road("halfsine:height=0.05,length=1,at=2+cleat:height=0.01,length=0.1,at=2.4", 0);
  CHECK(sum.profile->height(2.45) == Approx(0.05 * std::sin(std::numbers::pi * 0.45) + 0.01));
  CHECK_THAT(error_of("bumpy:height=1"), Catch::Contains("unknown profile kind 'bumpy'"));
  CHECK_THAT(error_of("halfsine:height=0.05,length=-1"),
             Catch::Contains("length must be positive"));
  CHECK_THAT(error_of("halfsine:height=0.05"), Catch::Contains("missing field 'length'"));
  CHECK_THAT(error_of("trapezoid:height=0.05,length=0.5,ramp=0.4"),
             Catch::Contains("ramps (0.8 m) are longer"));
  CHECK_THAT(error_of("halfsine:hieght=0.05,length=1"), Catch::Contains("unknown field 'hieght'"));
  CHECK_THAT(error_of("halfsine:height=abc,length=1"),
             Catch::Contains("'abc' is not a finite number"));
  CHECK_THAT(error_of("iso8608:class=F"), Catch::Contains("class must be one of A, B, C, D, E"));
}

TEST_CASE("measured profiles: linear between points; bad files are reported by line") {
  const fs::path dir = fs::temp_directory_path() / ("bumpwave-road-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "good.csv") << "distance,height\n0,0\n1,0.02\n2,0\n";
  const RoadSpec r = parse_road("profile:file=" + (dir / "good.csv").string() + ",at=10", 0);
  CHECK(r.profile->height(10.5) == Approx(0.01));
  CHECK(r.profile->slope(11.5) == Approx(-0.02));
  std::ofstream(dir / "back.csv") << "0,0\n1,0.02\n0.5,0\n";
  CHECK_THAT(error_of("profile:file=" + (dir / "back.csv").string()),
             Catch::Contains("back.csv:3: distance 0.5 does not increase"));
  std::ofstream(dir / "nan.csv") << "0,0\n1,nan\n";
  CHECK_THAT(error_of("profile:file=" + (dir / "nan.csv").string()), Catch::Contains("nan.csv:2:"));
  fs::remove_all(dir);
}

TEST_CASE("shapes limited across the road: a cushion's share under a tyre by its width") {
  const RoadSpec r =
      parse_road("trapezoid:height=0.065,length=3,ramp=0.6,width=1.7,side=0.2,y=0.5,at=4", 0);
  REQUIRE(r.lateral.size() == 1);
  CHECK(r.profile->height(5) == 0);  // nothing left on the tracks' full width
  CHECK(r.start == 4);
  CHECK(r.end == Approx(7));
  const LateralShape& s = r.lateral[0];
  CHECK(s.profile->height(5) == Approx(0.065));
  // Top from y = -0.15 to 1.15, side ramps to -0.35 and 1.35.
  CHECK(s.coverage(0.5, 0.3) == Approx(1.0));
  CHECK(s.coverage(2.0, 0.3) == 0.0);
  CHECK(s.coverage(1.25, 0.0) == Approx(0.5));  // a point half way down the side ramp
  // A 0.6 m wide tyre centred on the outer edge of the top: half on the top, then the ramp
  // (mean share 0.5 over 0.2 m) and 0.1 m beyond: (0.3 + 0.2 * 0.5) / 0.6.
  CHECK(s.coverage(1.15, 0.6) == Approx((0.3 + 0.1) / 0.6).epsilon(1e-5));
  // Mirror symmetry about the shape's middle.
  CHECK(s.coverage(0.5 - 0.9, 0.4) == Approx(s.coverage(0.5 + 0.9, 0.4)).epsilon(1e-12));
  CHECK_THROWS_WITH(parse_road("trapezoid:height=0.06,length=3,ramp=0.6,y=1", 0),
                    Catch::Contains("give its width"));
  CHECK_THROWS_WITH(parse_road("halfsine:height=0.06,length=3,width=1,side=0.6", 0),
                    Catch::Contains("side must lie within 0 to half the width"));
  // A pothole under one wheel: a negative cleat 0.5 m wide.
  const RoadSpec pothole = parse_road("cleat:height=-0.04,length=0.6,width=0.5,y=-1,at=6", 0);
  CHECK(pothole.lateral[0].coverage(-1, 0.3) == Approx(1.0));
  CHECK(pothole.lateral[0].coverage(1, 0.3) == 0.0);
}
