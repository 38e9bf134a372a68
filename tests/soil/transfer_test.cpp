// The ground's transfer functions by reciprocity (transfer/): an off-centre moving load with a
// dynamic part, on a homogeneous damped site (hemisphere), a layered one and one with an open
// trench (box), stepped directly and summed from the receivers' impulse responses, which must
// agree in PPV (vector and |v_z|) to 0.5 % and in traces to 1 % RMS (Betti-Rayleigh: the
// operator is symmetric; the absorbing layer's discrete form is not quite, a few tenths of a
// per cent of the peak);
// the file keeps them, refuses damage, and a set of another site or a load off the strip.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "simulation/simulation.h"
#include "transfer/stored_transfer.h"
#include "transfer/transfer_file.h"
#include "transfer/transfer_receivers.h"
#include "transfer/transfer_run.h"

using namespace soil;

namespace {

// One tyre at y = 0.9 m rolling from x = -3 m at 10 m/s, 20 kN with an 8 Hz part of 8 kN.
std::string write_moving_load(const std::string& name, double y = 0.9) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out << "# bumpwave load file, format 1 (docs/load-format.md)\nt,wheel,x,y,fz,fx,fy,a,b\n";
  for (int i = 0; i <= 700; ++i) {
    const double t = i * 1e-3;
    const double fz = 20000 + 8000 * std::sin(2 * std::numbers::pi * 8 * t);
    out << fmt::format("{:.6f},tyre,{:.6f},{},{:.3f},{:.3f},0,0.15,0.12\n", t, -3 + 10 * t, y, fz,
                       0.1 * fz);
  }
  return path.string();
}

// f_max 15 on the half-space, 20 on the box: at 15 the box's absorbing layer, whose discrete
// form is not quite symmetric, puts a small component 1.1 % off at 5 m.
PreparedRun prepared_run(const std::string& site, const std::string& domain,
                         const std::string& load, const std::string& receivers, int fmax) {
  return prepare(
      parse_run_description(fmt::format(R"({{"site": {}, "domain": {}, "resolution": {{"fmax": {}}},
                      "time": {{"duration": 0.45}}, "load": {{"file": "{}"}},
                      "receivers": {}}})",
                                        site, domain, fmax, load, receivers),
                            "transfer-test.json"));
}

SimulationOptions quiet() {
  SimulationOptions o;
  o.progress = false;
  return o;
}

// Over the window less the band limit's reach (2 / f_max) from either end: there the direct
// run's band-limited record depends on where it stopped (its filter sees a jump to zero), the
// transfer's on its loads' taper beyond (transfer_length.h); PPV is compared over the whole.
double rms_difference(const Receivers& a, const Receivers& b, std::size_t r, int c,
                      double max_frequency) {
  REQUIRE(a.motion(r).size() == b.motion(r).size());
  const double reach = 2 / max_frequency, end = a.times().back() - reach;
  double misfit = 0, norm = 0;
  for (std::size_t i = 0; i < a.motion(r).size(); ++i)
    if (a.times()[i] >= reach && a.times()[i] <= end)
      misfit += std::pow(a.motion(r)[i][c] - b.motion(r)[i][c], 2),
          norm += std::pow(a.motion(r)[i][c], 2);
  return std::sqrt(misfit / norm);
}

void check_reciprocity(const PreparedRun& p) {
  const Receivers direct = simulate(p, quiet()).at(0);
  TransferFunctions t = compute_transfer_functions(p, quiet(), p.run.duration);
  Receivers summed = receivers_from_transfer(p, t).at(0);
  summed.limit_band(p.run.max_frequency);
  REQUIRE(summed.times().size() == direct.times().size());
  for (std::size_t r = 0; r < direct.size(); ++r) {
    const Eigen::Vector4d a = direct.ppv(r), b = summed.ppv(r);
    INFO("receiver " << r << ": PPV " << a.transpose() << " direct, " << b.transpose()
                     << " by transfer");
    CHECK(std::abs(b[3] / a[3] - 1) < 0.005);
    CHECK(std::abs(b[2] / a[2] - 1) < 0.005);
    for (int c = 3; c < 6; ++c) {
      INFO("velocity component " << c - 3);
      CHECK(rms_difference(direct, summed, r, c, p.run.max_frequency) < 0.01);
    }
  }
}

}  // namespace

TEST_CASE("transfer functions: an off-centre moving load on a damped half-space, by reciprocity") {
  const std::string load = write_moving_load("transfer-homogeneous.csv");
  check_reciprocity(prepared_run(
      R"({"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}})",
      R"({"radius": 14})", load, R"({"line": {"x": 0.5, "distances": [2, 5]}})", 15));
}

TEST_CASE("transfer functions: an off-centre moving load on a layered site, by reciprocity") {
  const std::string load = write_moving_load("transfer-layered.csv");
  check_reciprocity(prepared_run(
      R"({"layers": [{"thickness": 3, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.03}],
          "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0.02}})",
      R"({"shape": "box", "radius": 14})", load, R"({"line": {"x": 0.5, "distances": [2, 5]}})",
      20));
}

// The ground's geometry (issue 24) keeps the operator symmetric: an open trench 4 m deep
// between the road and the 9 m receiver, on the box.
TEST_CASE("transfer functions: an off-centre moving load beside an open trench, by reciprocity") {
  const std::string load = write_moving_load("transfer-trench.csv");
  check_reciprocity(prepared_run(
      R"({"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02},
          "features": [{"kind": "trench", "x": [-0.75, 3.25], "y": [4, 8], "depth": 4}]})",
      R"({"shape": "box", "radius": 14})", load, R"({"line": {"x": 0.5, "distances": [2, 9]}})",
      15));
}

TEST_CASE("transfer functions: the file keeps them, and what does not match is refused") {
  const std::string load = write_moving_load("transfer-file.csv");
  const std::string site =
      R"({"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}})";
  const PreparedRun p = prepared_run(site, R"({"radius": 10})", load,
                                     R"({"line": {"x": 0.5, "distances": [3]}})", 15);
  SimulationOptions options = quiet();
  const TransferFunctions t = compute_transfer_functions(p, options, 0.3);
  CHECK(t.recorded <= 0.3 + 0.1 + t.time_step);  // and the cut's taper
  const std::string path = (std::filesystem::temp_directory_path() / "transfer-test.tf").string();
  write_transfer_file(t, path);
  CHECK(transfer_file_key(path) == t.key);
  const TransferFunctions back = read_transfer_file(path);
  CHECK(back.spectra == t.spectra);
  CHECK(back.statics == t.statics);
  CHECK(back.nodes == t.nodes);
  const Receivers a = receivers_from_transfer(p, t).at(0),
                  b = receivers_from_transfer(p, back).at(0);
  CHECK(a.motion(0) == b.motion(0));
  // (One computation for all the refusals: each section would run it again.)
  const PreparedRun other = prepared_run(site, R"({"radius": 10})", load,
                                         R"({"line": {"x": 0.5, "distances": [4]}})", 15);
  CHECK_THROWS_WITH(receivers_from_transfer(other, t), Catch::Contains("another site"));
  PreparedRun longer = p;
  longer.run.duration = 0.5;
  CHECK_THROWS_WITH(receivers_from_transfer(longer, t), Catch::Contains("longer than"));
  PreparedRun moved = p;
  moved.loads.at(0) = read_load_history(write_moving_load("transfer-moved.csv", 2.5));
  CHECK_THROWS_WITH(receivers_from_transfer(moved, t), Catch::Contains("road strip"));
  // The file serves the run it was made for, and says why not for the others (then computed
  // anew): the same key but a longer window, or loads off its strip on the same mesh.
  const StoredTransfer same = stored_transfer(p, path);
  CHECK(same.functions.has_value());
  CHECK(same.why_not.empty());
  CHECK(same.key == t.key);
  for (const auto& [run, why] : {std::pair{&other, "another site"},
                                 {&longer, "shorter window"},
                                 {&moved, "road strip these loads leave"}}) {
    const StoredTransfer s = stored_transfer(*run, path);
    CHECK(!s.functions);
    CHECK_THAT(s.why_not, Catch::Contains(why));
  }
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 9);
  CHECK_THROWS_WITH(read_transfer_file(path), Catch::Contains("cut short"));
}
