// The ground's features in an undamped closed domain (the box's border faces free: no
// dashpots, springs or absorbing layer) keep the energy of central differences, whatever the
// geometry: an open trench's free walls, blocks of other material, a stiff wall whose
// elements are implicit, a dipping interface, an embankment's and a cutting's slopes, and the
// refined cells' hanging nodes. Leapfrog with the mass M* (M + dt^2/4 K_I with implicit
// elements) keeps E_n = 1/2 v+' M* v- + 1/2 u_n' K u_n exactly (v+- the half steps' velocities)
// when K and M* are symmetric: a non-conforming face, a hanging node's share sent to the wrong
// master, or the implicit system's matrix unlike the stiffness it replaces would make it drift.
// The body starts at rest from a smooth displacement that strains every feature. Measured:
// within 1.4e-14 (72 implicit elements, 7360 hanging nodes), 3.3e-15 and 5.3e-15 (the slopes);
// the implicit case taken with M instead of M*: 19 % off.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "mesh/nodal_mesh.h"
#include "simulation/run_model.h"
#include "stepping/explicit_stepper.h"
#include "stepping/ground_model.h"
#include "stepping/implicit_elements.h"
#include "stepping/stable_time_step.h"

using namespace soil;

namespace {

struct EnergyHistory {
  double largest_drift = 0;    // max |E_n - E_1| / E_1
  double largest_kinetic = 0;  // the kinetic part's largest share of E_1
  int implicit_elements = 0;
  long hanging_nodes = 0;
  long steps = 0;
};

// `site` and `domain` are a run file's blocks; the body is stepped for `duration` seconds.
EnergyHistory closed_domain_energy(const std::string& site, const std::string& domain,
                                   double duration) {
  PreparedRun p = prepare(parse_run_description(fmt::format(R"({{"site": {}, "domain": {},
          "resolution": {{"fmax": 12, "order": 3, "element_size": 1.5}}, "time": {{"duration": 1}},
          "load": {{"pulse": {{"kind": "ricker", "frequency": 5, "amplitude": 1000, "half_size": 0.3}}}},
          "receivers": {{"points": [[6, 0]]}}}})",
                                                            site, domain),
                                                "closed.json"));
  REQUIRE(p.mesh.shape == DomainShape::box);
  p.mesh.border.clear();  // every face free: a closed, undamped body
  const GroundModel model(make_nodal_mesh(p.mesh, p.run.order), p.run.site, p.run.max_frequency);
  REQUIRE(model.border().empty());
  REQUIRE_FALSE(model.damping().active());
  const double limit = stable_time_step(model);
  const ImplicitChoice choice = implicit_elements(model, p.run, limit);
  const double dt = choice.active() ? choice.step : limit;
  std::optional<ImplicitSystem> system;
  if (choice.active()) system.emplace(model, choice.element, dt);
  std::vector<char> none(model.mesh().elements(), 0);
  const ElasticOperator implicit_stiffness =
      model.part_stiffness(choice.active() ? choice.element : none, true);
  const Eigen::VectorXd& mass = model.stiffness().lumped_mass();

  // A smooth displacement centred under the features, every component (rigid motion left in).
  const NodalMesh& mesh = model.mesh();
  CaseMatrix initial(model.dofs(), 1);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const Eigen::Vector3d& x = mesh.nodes[i];
    const double g = 1e-4 * std::exp(-((x - Eigen::Vector3d(1, 3, -1.5)).squaredNorm()) / 8);
    initial(3 * i, 0) = g, initial(3 * i + 1, 0) = -0.5 * g, initial(3 * i + 2, 0) = 0.8 * g;
  }
  model.fill_hanging(initial);
  model.constrain(initial);

  // E_n from u_{n-1}, u_n, u_{n+1}: the half steps' velocities are their differences over dt.
  auto strain = [&](const Eigen::VectorXd& u) {
    Eigen::VectorXd y;
    model.stiffness().apply(u, y);
    return 0.5 * u.dot(y);
  };
  auto mass_product = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    Eigen::VectorXd y;
    implicit_stiffness.apply(b, y);
    return a.dot(mass.cwiseProduct(b)) + (choice.active() ? dt * dt / 4 * a.dot(y) : 0.0);
  };
  EnergyHistory h;
  h.implicit_elements = choice.elements;
  h.hanging_nodes = static_cast<long>(mesh.hanging.size());
  Eigen::VectorXd before, now;
  double first = 0;
  step_central_differences(
      model, dt, duration, [](double, CaseMatrix&) {},
      [&](const SteppingState& s) {
        const Eigen::VectorXd after = s.u.col(0);
        if (before.size() > 0 && h.steps % 4 == 0) {  // (every 4th step: the products cost)
          const Eigen::VectorXd ahead = (after - now) / dt, behind = (now - before) / dt;
          const double kinetic = 0.5 * mass_product(ahead, behind), energy = kinetic + strain(now);
          if (first == 0) first = energy;
          h.largest_drift = std::max(h.largest_drift, std::abs(energy / first - 1));
          // (The invariant's kinetic part is negative in stiff implicit modes, whose velocity
          // turns each step: the motion is measured by the mean velocity's.)
          const Eigen::VectorXd mean = 0.5 * (ahead + behind);
          h.largest_kinetic =
              std::max(h.largest_kinetic, 0.5 * mean.dot(mass.cwiseProduct(mean)) / first);
        }
        before = std::move(now), now = after;
        ++h.steps;
      },
      initial, {}, system ? &*system : nullptr);
  return h;
}

void check_kept(const EnergyHistory& h) {
  INFO(h.steps << " steps, " << h.implicit_elements << " implicit elements, " << h.hanging_nodes
               << " hanging nodes: energy within " << h.largest_drift << ", kinetic up to "
               << h.largest_kinetic << " of it");
  CHECK(h.largest_kinetic > 0.05);  // the body moves (a stiff slab holds most as strain)
  CHECK(h.largest_drift < 1e-9);
}

}  // namespace

// An open trench, a soft infill, a concrete wall (implicit) and a dipping interface in a half
// box, the cells near the load point halved (hanging nodes).
TEST_CASE(
    "closed domain: trench, blocks, a stiff wall implicit and a dipping layer keep the energy") {
  const EnergyHistory h = closed_domain_energy(
      R"({"layers": [{"thickness": 3, "cs": 150, "nu": 0.3333333333333333, "rho": 1800, "damping": 0,
                      "dip_deg": 4, "dip_direction_deg": 0}],
          "halfspace": {"cs": 250, "nu": 0.3, "rho": 1900, "damping": 0},
          "features": [{"kind": "trench", "x": [-2, 2], "y": [2, 3], "depth": 1.5},
                       {"kind": "block", "x": [-2, 2], "y": [4, 4.5], "depth": [0, 2],
                        "cs": 2200, "nu": 0.2, "rho": 2400, "damping": 0},
                       {"kind": "block", "x": [3, 5], "y": [1, 3], "depth": [0.5, 1.5],
                        "cs": 100, "nu": 0.3, "rho": 1600, "damping": 0}]})",
      R"({"shape": "box", "radius": 8, "absorbing_layer": 0})", 0.2);
  CHECK(h.implicit_elements > 0);
  CHECK(h.hanging_nodes > 0);
  check_kept(h);
}

// A concrete slab 0.3 m thick (implicit) whose bottom plane ends beside it (box_mesh.h: the
// cells under it cut, their nodes hanging on the neighbours' faces), and an open trench.
TEST_CASE("closed domain: a thin slab whose plane ends beside it keeps the energy") {
  const EnergyHistory h = closed_domain_energy(
      R"({"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0},
          "features": [{"kind": "block", "x": [-1.5, 3], "y": [1.5, 4.5], "depth": [0, 0.3],
                        "cs": 2200, "nu": 0.2, "rho": 2400, "damping": 0},
                       {"kind": "trench", "x": [-3, 3], "y": [-3.5, -2.5], "depth": 1.5}]})",
      R"({"shape": "box", "radius": 8, "absorbing_layer": 0, "symmetry": false})", 0.15);
  CHECK(h.implicit_elements > 0);
  check_kept(h);
}

TEST_CASE("closed domain: an embankment's and a cutting's slopes keep the energy") {
  const std::string ground =
      R"("halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0})";
  for (
      const char* shape :
      {R"("topography": {"kind": "embankment", "height": 1, "crest_width": 2, "slope": 1.5, "cs": 250, "nu": 0.3, "rho": 1900, "damping": 0})",
       R"("topography": {"kind": "cutting", "depth": 1, "bottom_width": 2, "slope": 1.5})"}) {
    INFO(shape);
    const EnergyHistory h =
        closed_domain_energy(fmt::format("{{{}, {}}}", ground, shape),
                             R"({"shape": "box", "radius": 8, "absorbing_layer": 0})", 0.12);
    CHECK(h.hanging_nodes > 0);
    check_kept(h);
  }
}
