// The spatial truck against the planar one (the same data on a road the same under both
// tracks) and its roll against an independent linear model: a vehicle built from its model
// file alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>

#include "declared_vehicle.h"
#include "fl6_planar_model.h"
#include "modes.h"
#include "statics.h"
#include "truck3d_model.h"
#include "vehicles.h"

using namespace bumpwave;

namespace {

// Per-axle tyre load histories [N] over the reference plateau at 30 km/h, Fromm tyres.
std::map<std::string, std::vector<double>> axle_loads(const ModelDefinition& def) {
  std::map<std::string, std::vector<double>> loads;
  testing::run_over(def, "trapezoid:height=0.054,length=1.7,ramp=0.4,at=3",
                    {.duration = 2.0, .relative_tolerance = 1e-7},
                    [&](double, auto&, auto&, auto&, const Workspace& w) {
                      std::map<std::string, double> sum;
                      for (std::size_t i = 0; i < def.tyres.size(); ++i)
                        sum[std::string(def.axles[def.tyres[i].axle].name)] +=
                            w.outputs[testing::tyre_output(def, i)].force;
                      for (const auto& [axle, load] : sum) loads[axle].push_back(load);
                    });
  return loads;
}

double parameter(const ModelDefinition& def, const char* name) {
  return def.default_parameters()[def.find_parameter(name)];
}

// Roll of truck3d's data in x = (chassis roll, cab roll, front axle roll, rear axle roll; the
// last three relative to the chassis), about the chassis centre of gravity (its lateral
// position is locked), with point tyres (vertical springs at the wheel centres): energies
// written out by hand, with gravity's and the preloads' second-order terms.
Linearisation independent_roll(const ModelDefinition& def) {
  auto p = [&](const char* name) { return parameter(def, name); };
  const double g = p("g"), ha = p("z_a0") - p("z_s0"), hc = p("z_c0") - p("z_s0");
  const double d = p("z_m0") - p("z_c0"), b = p("b_s"), bm = p("b_m"), t2 = p("track") / 2;
  // Static tyre loads per axle by the lever rule about the rear axle.
  const double axle_f = p("m_fa") + 2 * p("m_w"), axle_r = p("m_ra") + 2 * p("m_wr");
  const double weight = (p("m_s") + p("m_c") + axle_f + axle_r) * g, xr = p("x_r");
  const double front =
      (p("m_s") * (p("x_s") - xr) + p("m_c") * (p("x_c") - xr) + axle_f * (0 - xr)) * g / -xr;
  const double rear = weight - front;
  Linearisation L{Eigen::MatrixXd::Zero(4, 4), Eigen::MatrixXd::Zero(4, 4),
                  Eigen::MatrixXd::Zero(4, 4)};
  // An angle combination a^T x with stiffness, damping or inertia s: s a a^T.
  auto add = [](Eigen::MatrixXd& A, double s, std::array<double, 4> a) {
    const Eigen::Map<const Eigen::Vector4d> v(a.data());
    A += s * v * v.transpose();
  };
  // Inertia: each body's roll about its own axis, and the lateral swing of centres below or
  // above the chassis centre of gravity.
  add(L.M, p("Ixx_s") + p("m_c") * hc * hc + (axle_f + axle_r) * ha * ha, {1, 0, 0, 0});
  add(L.M, p("Ixx_c"), {1, 1, 0, 0});
  add(L.M, p("Ixx_a") + 2 * p("Ixx_w") + 2 * p("m_w") * t2 * t2, {1, 0, 1, 0});
  add(L.M, p("Ixx_a") + 2 * p("Ixx_wr") + 2 * p("m_wr") * t2 * t2, {1, 0, 0, 1});
  // Springs at +-b, +-bm and tyres at +-t2, each side half of the axle's value.
  add(L.K, p("k_sf") * b * b, {0, 0, 1, 0});
  add(L.K, p("k_sr") * b * b, {0, 0, 0, 1});
  add(L.K, (p("k_mf") + p("k_mr")) * bm * bm, {0, 1, 0, 0});
  add(L.K, p("k_tf") * t2 * t2, {1, 0, 1, 0});
  add(L.K, p("k_tr") * t2 * t2, {1, 0, 0, 1});
  add(L.C, p("c_sf") * b * b, {0, 0, 1, 0});
  add(L.C, p("c_sr") * b * b, {0, 0, 0, 1});
  add(L.C, (p("c_mf") + p("c_mr")) * bm * bm, {0, 1, 0, 0});
  add(L.C, p("c_tf") * t2 * t2, {1, 0, 1, 0});
  add(L.C, p("c_tr") * t2 * t2, {1, 0, 0, 1});
  // Second-order terms: the cab's weight above the roll centre and the tyre loads below it
  // (less the axles' own weight); the cab on preloaded mounts a distance d below its
  // centre of gravity, an inverted pendulum.
  add(L.K, (front - axle_f * g + rear - axle_r * g) * ha - p("m_c") * g * hc, {1, 0, 0, 0});
  add(L.K, p("m_c") * g * d, {0, 1, 0, 0});
  return L;
}

}  // namespace

TEST_CASE("truck3d on a road the same under both tracks carries the planar FL6's axle loads") {
  auto planar = axle_loads(generated::fl6_planar::definition());
  auto spatial = axle_loads(generated::truck3d::definition());
  for (const char* axle : {"front", "rear"}) {
    INFO(axle);
    REQUIRE(planar[axle].size() == spatial[axle].size());
    double peak = 0, difference = 0;
    for (std::size_t i = 0; i < planar[axle].size(); ++i) {
      peak = std::max(peak, planar[axle][i]);
      difference = std::max(difference, std::abs(planar[axle][i] - spatial[axle][i]));
    }
    CHECK(peak > 1.2 * planar[axle][0]);  // the bump acts
    CHECK(difference < 0.01 * peak);      // the bar
    CHECK(difference < 1e-3 * peak);      // what the data allow: the same in-plane inertia
  }
}

TEST_CASE("truck3d: the roll modes equal an independent linear model") {
  const ModelDefinition& def = generated::truck3d::definition();
  VehicleSetup setup{def.default_parameters(), nullptr, nullptr, TyreModel::point_contact};
  const VehicleModel model = build_vehicle(declared_vehicle(def), setup);
  Workspace ws(model);
  const Eigen::VectorXd q =
      solve_statics(model, ws, 0.0, Eigen::VectorXd::Zero(model.free_count())).q;
  const Linearisation full = linearise(model, ws, 0.0, q);
  namespace F = generated::truck3d::free_index;
  const int roll[] = {F::ph, F::ph_c, F::ph_f, F::ph_r};
  // The roll block of the multibody linearisation, then its modes against the hand model's.
  Linearisation block{Eigen::MatrixXd(4, 4), Eigen::MatrixXd(4, 4), Eigen::MatrixXd(4, 4)};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      block.M(i, j) = full.M(roll[i], roll[j]);
      block.C(i, j) = full.C(roll[i], roll[j]);
      block.K(i, j) = full.K(roll[i], roll[j]);
    }
  // Roll decouples from bounce, pitch and spin on a symmetric vehicle.
  for (int i : roll)
    for (int j = 0; j < model.free_count(); ++j)
      if (std::find(std::begin(roll), std::end(roll), j) == std::end(roll))
        CHECK(std::abs(full.K(i, j)) < 1e-6 * full.K(i, i));
  const auto expected = modes(independent_roll(def));
  const auto actual = modes(block);
  REQUIRE(actual.size() == 4);
  for (int i = 0; i < 4; ++i) {
    INFO("roll mode " << i + 1);
    CHECK(actual[i].frequency_hz == Approx(expected[i].frequency_hz).epsilon(1e-3));
    CHECK(actual[i].damping_ratio == Approx(expected[i].damping_ratio).epsilon(1e-3));
  }
}

TEST_CASE("truck3d: static preloads from the whole vehicle's equilibrium, four mounts even") {
  const ModelDefinition& def = generated::truck3d::definition();
  const VehicleModel model = build_vehicle(declared_vehicle(def), def.default_parameters());
  Workspace ws(model);
  const int n = model.free_count();
  const StaticsResult s = solve_statics(model, ws, 0.0, Eigen::VectorXd::Zero(n));
  std::map<std::string, double> force;
  for (std::size_t e = 0; e < model.elements.size(); ++e)
    force[model.elements[e]->name()] = ws.outputs[e].force;
  // The cab on four mounts is a wobbly table: the even split is the stress-free one.
  const double cab = parameter(def, "m_c") * parameter(def, "g");
  for (const char* mount :
       {"front_left_mount", "front_right_mount", "rear_left_mount", "rear_right_mount"})
    CHECK(force[mount] == Approx(cab / 4).epsilon(1e-6));
  // Every static element at its length in equilibrium: the axles and the cab where drawn.
  namespace F = generated::truck3d::free_index;
  for (int i : {F::z_c, F::ph_c, F::z_f, F::ph_f, F::z_r, F::ph_r}) CHECK(std::abs(s.q[i]) < 1e-9);
}
