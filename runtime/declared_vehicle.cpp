#include "declared_vehicle.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "elements/axial_element.h"
#include "elements/fromm_tyre.h"
#include "elements/point_contact_tyre.h"
#include "road/profile_shapes.h"
#include "static_preloads.h"

namespace bumpwave {
namespace {

// The physical range of each field; fields not named here take any finite value.
enum class Sign { positive, non_negative, any };
Sign sign_of(std::string_view field) {
  if (field == "stiffness" || field == "radius" || field == "width" || field == "brush" ||
      field == "length")
    return Sign::positive;
  if (field == "damping" || field == "friction" || field == "gravity") return Sign::non_negative;
  return Sign::any;
}

bool holds(std::string_view comparison, double difference) {
  if (comparison == "require >") return difference > 0;
  if (comparison == "require >=") return difference >= 0;
  if (comparison == "require <") return difference < 0;
  if (comparison == "require <=") return difference <= 0;
  return difference != 0;
}

void check_requirement(const ModelDefinition& model, const RequirementInfo& r,
                       const Eigen::VectorXd& values, const Eigen::VectorXd& parameters) {
  if (holds(model.values[r.value].field, values[r.value])) return;
  // Name the parameters of the condition with their values.
  std::string given;
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    const std::string_view name = model.parameters[i].name;
    const auto at = r.condition.find(name);
    const auto end = at + name.size();
    auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    if (at == std::string_view::npos || (at > 0 && word(r.condition[at - 1])) ||
        (end < r.condition.size() && word(r.condition[end])))
      continue;
    given += fmt::format("{}{} = {:g} {}", given.empty() ? "" : ", ", name,
                         parameters[static_cast<Eigen::Index>(i)], model.parameters[i].unit);
  }
  const bool several = given.find(',') != std::string::npos;
  throw std::invalid_argument(fmt::format("parameter{} {}: must meet {}{}", several ? "s" : "",
                                          given, r.condition,
                                          r.why.empty() ? "" : fmt::format(" ({})", r.why)));
}

void check_value(const ValueInfo& info, double value) {
  if (info.field.starts_with("require")) return;
  const Sign sign = sign_of(info.field);
  const bool ok = std::isfinite(value) &&
                  (sign == Sign::any || value > 0 || (sign == Sign::non_negative && value == 0));
  if (ok) return;
  const std::string owner = info.owner.empty() ? "" : fmt::format("{}: ", info.owner);
  throw std::invalid_argument(fmt::format("{}{} {} = {:g}: must be {}", owner, info.field,
                                          info.expression, value,
                                          sign == Sign::positive       ? "greater than 0"
                                          : sign == Sign::non_negative ? "0 or more"
                                                                       : "finite"));
}

FrameRef frame(const ModelDefinition& def, FrameIndex f) {
  return f.point ? FrameRef::of_point(def, f.index) : FrameRef::of_body(f.index);
}

Eigen::Vector3d axis_vector(int axis) {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  u[axis % 3] = axis < 3 ? 1.0 : -1.0;
  return u;
}

// A tabulated curve from `rows` (x, y) pairs starting at values[first]. Its force must rise
// with each row (`strictly`: a spring's stiffness is positive) or not fall (a damper's).
ResponseCurve curve(const Eigen::VectorXd& values, int first, int rows, const std::string& what,
                    bool strictly) {
  std::vector<double> x, y;
  for (int r = 0; r < rows; ++r) {
    x.push_back(values[first + 2 * r]);
    y.push_back(values[first + 2 * r + 1]);
    if (r > 0 && !(strictly ? y[r] > y[r - 1] : y[r] >= y[r - 1]))
      throw std::invalid_argument(fmt::format(
          "{}: the force must {} from row to row ({}), rows {} and {} give {:g} N then {:g} N",
          what, strictly ? "rise" : "not fall",
          strictly ? "a spring's stiffness is positive" : "a damper takes energy", r, r + 1,
          y[r - 1], y[r]));
  }
  return ResponseCurve::table(std::move(x), std::move(y), what);
}

struct Context {
  const ModelDefinition& def;
  const Eigen::VectorXd& values;
  const Kinematics& nominal;  // at q = 0, t = 0: the reference lengths
};

std::unique_ptr<AxialLaw> law_of(const Context& c, const ForceElementInfo& f, double preload) {
  const Eigen::VectorXd& v = c.values;
  auto value = [&](int i) { return i < 0 ? 0.0 : v[i]; };
  if (f.law == ForceLaw::bump_stop)
    return std::make_unique<BumpStop>(v[f.gap], v[f.stiffness], value(f.damping));
  const std::string name(f.name);
  ResponseCurve spring = f.deflection_table >= 0 ? curve(v, f.deflection_table, f.deflection_rows,
                                                         name + ": force_deflection", true)
                                                 : ResponseCurve::linear(value(f.stiffness));
  ResponseCurve damper = f.velocity_table >= 0 ? curve(v, f.velocity_table, f.velocity_rows,
                                                       name + ": force_velocity", false)
                                               : ResponseCurve::linear(value(f.damping));
  return std::make_unique<SpringDamper>(std::move(spring), std::move(damper), preload);
}

std::unique_ptr<AxialElement> force_element(const Context& c, const ForceElementInfo& f,
                                            std::unique_ptr<AxialLaw> law) {
  const FrameRef a = frame(c.def, f.from), b = frame(c.def, f.to);
  const Eigen::Vector3d r = b.in(c.nominal).p - a.in(c.nominal).p;
  const std::string name(f.name);
  if (f.axis < 0) {
    const double length = f.length >= 0 ? c.values[f.length] : r.norm();
    if (!(length > 0))
      throw std::invalid_argument(name +
                                  ": its two frames coincide at the nominal geometry; give it "
                                  "an axis (along z) or a length");
    return AxialElement::between_points(name, a, b, length, std::move(law));
  }
  const Eigen::Vector3d u = axis_vector(f.axis);
  const double length =
      f.length >= 0 ? c.values[f.length] : (c.nominal.bodies[a.body].R * u).dot(r);
  return AxialElement::along_axis(name, a, b, u, length, std::move(law));
}

// The road under a tyre: its track's profile plus each lateral shape by its share under the
// tyre's contact width, at the tyre's lateral position in the nominal geometry.
std::shared_ptr<const RoadProfile> road_under(const Context& c, const TyreInfo& t,
                                              const VehicleSetup& setup, double width) {
  const auto& track = t.track == RoadTrack::left ? setup.left_track : setup.right_track;
  if (setup.lateral_shapes.empty()) return track;
  const double y = frame(c.def, t.centre).in(c.nominal).p.y();
  auto sum = std::make_shared<ProfileSum>();
  sum->add(track ? track : std::make_shared<FlatRoad>());
  for (const LateralShape& s : setup.lateral_shapes)
    if (const double share = s.coverage(y, width); share > 0)
      sum->add(std::make_shared<ScaledProfile>(s.profile, share));
  return sum;
}

std::unique_ptr<ForceElement> tyre_element(const Context& c, const TyreInfo& t,
                                           const VehicleSetup& setup, double speed) {
  const Eigen::VectorXd& v = c.values;
  const double damping = t.damping < 0 ? 0.0 : v[t.damping];
  const FrameRef centre = frame(c.def, t.centre);
  const TyreModel model = setup.tyre.value_or(t.model);
  if (model == TyreModel::fromm && (t.width < 0 || t.longitudinal_brush < 0 || t.friction < 0))
    throw std::invalid_argument(fmt::format(
        "tyre '{}' is declared for the point contact only (no width, brush, friction): use "
        "--tyre point",
        t.name));
  const auto road = road_under(c, t, setup, model == TyreModel::fromm ? v[t.width] : 0.0);
  if (model == TyreModel::point_contact)
    return std::make_unique<PointContactTyre>(
        std::string(t.name), centre, PointContactTyreData{v[t.radius], v[t.stiffness], damping},
        road);
  const FrommTyreData data{
      v[t.radius],        v[t.stiffness], damping, v[t.width], v[t.longitudinal_brush],
      v[t.lateral_brush], v[t.friction],  speed};
  return std::make_unique<FrommTyre>(std::string(t.name), centre, data, road);
}

// Every declared element, the static ones with `preloads` (in declaration order).
ForceElements build_elements(const Context& c, const VehicleSetup& setup,
                             const Eigen::VectorXd& preloads) {
  ForceElements elements;
  int next_static = 0;
  for (const ForceElementInfo& f : c.def.forces) {
    const double preload =
        f.static_preload ? preloads[next_static++] : (f.preload >= 0 ? c.values[f.preload] : 0.0);
    elements.push_back(force_element(c, f, law_of(c, f, preload)));
  }
  const double speed = c.def.speed_parameter >= 0 ? setup.parameters[c.def.speed_parameter] : 0.0;
  for (const TyreInfo& t : c.def.tyres) elements.push_back(tyre_element(c, t, setup, speed));
  return elements;
}

// The static elements' preloads, from equilibrium on a flat road.
Eigen::VectorXd static_preloads(const Context& c, const VehicleSetup& setup, int count) {
  VehicleSetup flat = setup;
  flat.left_track = flat.right_track = std::make_shared<FlatRoad>();
  flat.lateral_shapes.clear();
  StaticPreloadProblem problem;
  problem.base = build_vehicle(VehicleDescription{c.def, nullptr}, flat);  // masses, gravity
  problem.base.elements = build_elements(c, flat, Eigen::VectorXd::Zero(count));
  for (std::size_t i = 0; i < c.def.forces.size(); ++i) {
    if (!c.def.forces[i].static_preload) continue;
    problem.elements.push_back(static_cast<const AxialElement*>(problem.base.elements[i].get()));
    problem.unit.push_back(force_element(c, c.def.forces[i], linear_spring_damper(0, 0, 1.0)));
  }
  return solve_static_preloads(problem);
}

ForceElements declared_elements(const ModelDefinition& def, const VehicleSetup& setup) {
  const Eigen::VectorXd values = declared_values(def, setup.parameters);
  Kinematics nominal = def.make_kinematics();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(def.free_count());
  def.evaluate(zero, zero, zero, 0.0, setup.parameters, nominal);
  const Context c{def, values, nominal};
  int count = 0;
  for (const auto& f : def.forces) count += f.static_preload;
  const Eigen::VectorXd preloads =
      count > 0 ? static_preloads(c, setup, count) : Eigen::VectorXd::Zero(0);
  return build_elements(c, setup, preloads);
}

}  // namespace

Eigen::VectorXd declared_values(const ModelDefinition& model, const Eigen::VectorXd& parameters) {
  Eigen::VectorXd values;
  if (!model.element_values) return values;
  model.element_values(parameters, values);
  for (std::size_t i = 0; i < model.values.size(); ++i)
    check_value(model.values[i], values[static_cast<Eigen::Index>(i)]);
  for (const auto& r : model.requirements) check_requirement(model, r, values, parameters);
  return values;
}

double declared_gravity(const ModelDefinition& model, const Eigen::VectorXd& parameters) {
  if (model.gravity < 0) return 0.0;
  return declared_values(model, parameters)[model.gravity];
}

VehicleDescription declared_vehicle(const ModelDefinition& model) {
  return {model, declared_elements};
}

}  // namespace bumpwave
