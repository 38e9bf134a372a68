// The fleet built from model files alone, against independent solutions: the three-axle
// truck's statically indeterminate axle loads, the bus and the car over a speed cushion.
#include <catch2/catch.hpp>
#include <map>

#include "city_bus_model.h"
#include "declared_vehicle.h"
#include "passenger_car_model.h"
#include "statics.h"
#include "tandem_truck_model.h"
#include "vehicles.h"

using namespace bumpwave;

namespace {

// Per-axle static tyre loads [N], by the model's axle names.
std::map<std::string, double> static_axle_loads(const ModelDefinition& def,
                                                const Eigen::VectorXd& parameters) {
  const VehicleModel model = build_vehicle(declared_vehicle(def), parameters);
  Workspace ws(model);
  solve_statics(model, ws, 0.0, Eigen::VectorXd::Zero(model.free_count()));
  std::map<std::string, double> loads;
  const std::size_t first_tyre = def.forces.size();
  for (std::size_t i = 0; i < def.tyres.size(); ++i)
    loads[std::string(def.axles[def.tyres[i].axle].name)] += ws.outputs[first_tyre + i].force;
  return loads;
}

// Per tyre: the static load and the largest rise above it [N] over `road` at 20 km/h.
struct TyreLoads {
  std::map<std::string, double> at_rest, rise;
};

TyreLoads over(const ModelDefinition& def, const std::string& road_text) {
  TyreLoads loads;
  testing::run_over(def, road_text, {.speed_kmh = 20},  // the solvers' run policy
                    [&](double t, auto&, auto&, auto&, const Workspace& w) {
                      for (std::size_t i = 0; i < def.tyres.size(); ++i) {
                        const std::string name(def.tyres[i].name);
                        const double f = w.outputs[testing::tyre_output(def, i)].force;
                        if (t == 0) loads.at_rest[name] = f;
                        loads.rise[name] = std::max(loads.rise[name], f - loads.at_rest[name]);
                      }
                    });
  return loads;
}

// The suspensions stand at their drawn lengths, so the loaded truck is one rigid body on
// three tyre springs: deflections linear along x, F_i = k_i (a + b x_i), with the forces and
// their moments about the front axle those of the weights. The body pitches by b, which moves
// each centre of gravity at height Z above the axles forward by Z b: a few fixed-point passes.
std::map<std::string, double> tandem_by_hand(const ModelDefinition& def, const Eigen::VectorXd& p) {
  auto P = [&](const char* name) { return p[def.find_parameter(name)]; };
  const double g = P("g"), z_a = P("z_a0");
  const struct {
    double mass, x, z;
  } masses[] = {{P("m_s"), P("x_s"), P("z_s0")},
                {P("m_c"), P("x_c"), P("z_c0")},
                {P("m_f"), 0.0, z_a},
                {P("m_r1"), P("x_r1"), z_a},
                {P("m_r2"), P("x_r2"), z_a}};
  const double k[] = {P("k_tf"), P("k_tr"), P("k_tr")}, x[] = {0.0, P("x_r1"), P("x_r2")};
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 3; ++i) {
    A(0, 0) += k[i], A(0, 1) += k[i] * x[i];
    A(1, 0) += k[i] * x[i], A(1, 1) += k[i] * x[i] * x[i];
  }
  Eigen::Vector2d ab = Eigen::Vector2d::Zero();
  for (int pass = 0; pass < 5; ++pass) {
    double weight = 0, moment = 0;
    for (const auto& m : masses)
      weight += m.mass * g, moment += m.mass * g * (m.x + (m.z - z_a) * ab[1]);
    ab = A.lu().solve(Eigen::Vector2d(weight, moment));
  }
  const char* axles[] = {"front", "rear1", "rear2"};
  std::map<std::string, double> loads;
  for (int i = 0; i < 3; ++i) loads[axles[i]] = k[i] * (ab[0] + ab[1] * x[i]);
  return loads;
}

}  // namespace

TEST_CASE("three-axle truck: static axle loads of the indeterminate tandem, solved by hand") {
  const ModelDefinition& def = generated::tandem_truck::definition();
  Eigen::VectorXd stiff_rear = def.default_parameters();
  stiff_rear[def.find_parameter("k_tr")] *= 2;
  for (const Eigen::VectorXd& p : {def.default_parameters(), stiff_rear}) {
    const auto loads = static_axle_loads(def, p), expected = tandem_by_hand(def, p);
    for (const auto& [axle, load] : expected) {
      INFO(axle);
      CHECK(loads.at(axle) == Approx(load).epsilon(0.01));  // the bar
      CHECK(loads.at(axle) == Approx(load).epsilon(2e-4));  // what the model gives
    }
    // Indeterminate indeed: the tandem's first axle, nearer the centre of gravity, takes more.
    CHECK(loads.at("rear1") > 1.1 * loads.at("rear2"));
  }
}

TEST_CASE("a bus straddles a speed cushion that a car rides over; a full-width hump lifts all") {
  // A 1.9 m wide, 65 mm cushion with 0.52 m ramps (1:8) and 0.26 m side slopes (1:4); the
  // hump: the same profile across the whole road.
  const std::string profile = "trapezoid:height=0.065,length=3.0,ramp=0.52,at=3";
  const std::string cushion = profile + ",width=1.9,side=0.26";
  const ModelDefinition& bus = generated::city_bus::definition();
  const ModelDefinition& car = generated::passenger_car::definition();
  const TyreLoads bus_hump = over(bus, profile), bus_cushion = over(bus, cushion);
  const TyreLoads car_hump = over(car, profile), car_cushion = over(car, cushion);
  for (const char* tyre :
       {"front_left_tyre", "front_right_tyre", "rear_left_tyre", "rear_right_tyre"}) {
    INFO(tyre);
    // The hump lifts every tyre's load by a good part of its static load.
    CHECK(bus_hump.rise.at(tyre) > 0.2 * bus_hump.at_rest.at(tyre));
    CHECK(car_hump.rise.at(tyre) > 0.3 * car_hump.at_rest.at(tyre));
    // The car's wheels, 1.55 m apart, run mostly on the cushion's top.
    CHECK(car_cushion.rise.at(tyre) > 0.5 * car_hump.rise.at(tyre));
  }
  // The bus's front wheels, 2.1 m apart, pass beside it: only the body's pitch from the rear
  // reaches them. Its rear twin tyres, 1.85 m apart and 0.6 m wide, clip the side slopes.
  for (const char* tyre : {"front_left_tyre", "front_right_tyre"})
    CHECK(bus_cushion.rise.at(tyre) < 0.25 * bus_hump.rise.at(tyre));
  for (const char* tyre : {"rear_left_tyre", "rear_right_tyre"}) {
    CHECK(bus_cushion.rise.at(tyre) < 0.5 * bus_hump.rise.at(tyre));
    CHECK(bus_cushion.rise.at(tyre) > 0.02 * bus_hump.rise.at(tyre));
  }
  // Centred under a symmetric vehicle, the cushion loads left and right alike; off-centre
  // under the left wheels it loads them, not the right ones.
  CHECK(bus_cushion.rise.at("rear_left_tyre") ==
        Approx(bus_cushion.rise.at("rear_right_tyre")).epsilon(1e-6));
  const TyreLoads offset = over(bus, profile + ",width=1.9,side=0.26,y=1.0");
  CHECK(offset.rise.at("front_left_tyre") > 0.5 * bus_hump.rise.at("front_left_tyre"));
  CHECK(offset.rise.at("front_left_tyre") > 1.5 * offset.rise.at("front_right_tyre"));
  CHECK(offset.rise.at("rear_left_tyre") > 1.3 * offset.rise.at("rear_right_tyre"));
}

TEST_CASE("tabulated springs and dampers refuse curves that no spring or damper has") {
  const ModelDefinition& bus = generated::city_bus::definition();
  auto error = [&](const char* name, double value) {
    Eigen::VectorXd p = bus.default_parameters();
    p[bus.find_parameter(name)] = value;
    try {
      build_vehicle(declared_vehicle(bus), p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(error("k_af", -1), Catch::Contains("front_left_air_spring: force_deflection: the "
                                                "force must rise from row to row"));
  CHECK_THAT(error("k_af", 0), Catch::Contains("must rise"));
  CHECK_THAT(error("c_ar", -5), Catch::Contains("rear_left_air_spring: force_velocity: the force "
                                                "must not fall"));
  CHECK(error("c_ar", 0) == "accepted");  // no damping is a damper's limit, not an error
}

namespace {

// The largest force of the bus's front-left bump stop over `road` at `speed_kmh`.
double front_stop_peak(const std::string& road, double speed_kmh) {
  const ModelDefinition& bus = generated::city_bus::definition();
  std::size_t stop = 0;
  while (bus.forces[stop].name != "front_left_bump_stop") ++stop;
  double peak = 0;
  testing::run_over(bus, road, {.speed_kmh = speed_kmh, .output_rate = 1000},
                    [&](double, auto&, auto&, auto&, const Workspace& w) {
                      peak = std::max(peak, w.outputs[stop].force);
                    });
  return peak;
}

}  // namespace

TEST_CASE(
    "the bus's bump stops: clear at rest and over the cushion study's hump, hit by a harsh one") {
  CHECK(front_stop_peak("trapezoid:height=0.065,length=3.0,ramp=0.52,at=3", 20) == 0.0);
  // 120 mm at 30 km/h: the air spring's 70 mm are used up and the buffer takes over.
  CHECK(front_stop_peak("trapezoid:height=0.12,length=3.0,ramp=0.52,at=3", 30) > 10e3);
}
