#pragma once
// The contract between generated model code and the runtime. mbsgen writes, per model, a
// ModelDefinition: tables of the model's names and two plain-double functions. Notation as
// in docs/notation.md: every vector is expressed in ground axes, R's columns are the frame's
// axes, and d, th hold the partial contributions of the free coordinates' rates.
#include <Eigen/Dense>
#include <span>
#include <string_view>
#include <vector>

namespace bumpwave {

// Read-only vectors of doubles: an Eigen::VectorXd, or a Map over a solver's storage.
using VectorRef = const Eigen::Ref<const Eigen::VectorXd>&;

enum class CoordinateKind { free, prescribed, locked };

struct ParameterInfo {
  std::string_view name;
  double default_value;
  std::string_view unit;
  std::string_view description;
};

struct CoordinateInfo {
  std::string_view name;
  CoordinateKind kind;
  int free_index;               // position in the free state vector, -1 unless free
  std::string_view expression;  // prescribed motion or locked value, as in the model file
  std::string_view description;
};

struct BodyInfo {
  std::string_view name;
  int parent;  // index of the parent body, -1 for ground
  std::string_view transforms;
  std::string_view mass = {};  // the mass expression, empty when the body is massless
};

struct PointInfo {
  std::string_view name;
  int body;
  std::string_view transforms;  // from the body's G frame
};

// A frame named in the model's force elements and tyres: a body's G frame or a point.
struct FrameIndex {
  bool point;
  int index;  // into bodies or points
};

// One value of element_values(): who owns it, which field, and the model's expression.
struct ValueInfo {
  std::string_view owner, field, expression;
};

enum class ForceLaw { spring_damper, bump_stop };
enum class RoadTrack { left, right };
enum class TyreModel { point_contact, fromm };

// A force element declared in the model file (docs/model-format.md, "Force elements").
// Every number is an index into element_values(), -1 when the field is absent.
struct ForceElementInfo {
  std::string_view name;
  ForceLaw law;
  FrameIndex from, to;
  int axis;  // -1: along the line from `from` to `to`; 0-2: +x, +y, +z, 3-5: -x, -y, -z of from's
             // body
  int stiffness, damping, preload, length, gap;
  bool static_preload;  // preload from the vehicle's static equilibrium
  int deflection_table, deflection_rows, velocity_table, velocity_rows;  // rows of (x, y)
  std::string_view description;
};

struct TyreInfo {
  std::string_view name;
  FrameIndex centre;
  int radius, stiffness, damping, width, longitudinal_brush, lateral_brush, friction;
  RoadTrack track;
  TyreModel model;  // as declared; a run may choose the other where the data allow
  int axle;         // into axles, -1 when on none
  std::string_view description;
};

// A condition on the parameters (`require x_r < 0 "why"`): values[value] = left - (right).
struct RequirementInfo {
  std::string_view condition, why;
  int value;
};

struct AxleInfo {
  std::string_view name, description;
};

// Kinematics of one frame (a body's G frame or a named point) relative to ground.
struct FrameKinematics {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // orientation R0F
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      // origin position
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      // origin velocity
  Eigen::Vector3d a = Eigen::Vector3d::Zero();      // origin acceleration
  Eigen::Vector3d w = Eigen::Vector3d::Zero();      // angular velocity
  Eigen::Vector3d wd = Eigen::Vector3d::Zero();     // its time derivative
  Eigen::Matrix<double, 3, Eigen::Dynamic> d, th;   // column j: dv/dqd_j and dw/dqd_j
};

struct Kinematics {
  std::vector<FrameKinematics> bodies, points;
  Eigen::VectorXd q, qd, qdd;  // every coordinate, free, prescribed and locked
};

struct MassProperties {
  double mass = 0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // at G, in body axes
};

struct ModelDefinition {
  std::string_view name, description, source_file;
  std::span<const ParameterInfo> parameters;
  std::span<const CoordinateInfo> coordinates;
  std::span<const BodyInfo> bodies;
  std::span<const PointInfo> points;
  // q, qd, qdd: free coordinates only (free_index order); param: parameter vector.
  void (*evaluate)(VectorRef q, VectorRef qd, VectorRef qdd, double t, VectorRef param,
                   Kinematics& out);
  void (*mass_properties)(VectorRef param, std::vector<MassProperties>& out);
  // Declared force elements, tyres and axles, and the function that evaluates their values.
  std::span<const ForceElementInfo> forces = {};
  std::span<const TyreInfo> tyres = {};
  std::span<const AxleInfo> axles = {};
  std::span<const ValueInfo> values = {};
  std::span<const RequirementInfo> requirements = {};
  void (*element_values)(VectorRef param, Eigen::VectorXd& out) = nullptr;
  int gravity = -1;          // index into values: acceleration along -z; -1: none declared
  int speed_parameter = -1;  // the parameter that is the forward speed; -1: none declared

  int free_count() const {
    int n = 0;
    for (const auto& c : coordinates) n += c.kind == CoordinateKind::free;
    return n;
  }

  // Index of a parameter by name, -1 if the model has none of that name.
  int find_parameter(std::string_view name) const {
    for (std::size_t i = 0; i < parameters.size(); ++i)
      if (parameters[i].name == name) return static_cast<int>(i);
    return -1;
  }

  Eigen::VectorXd default_parameters() const {
    Eigen::VectorXd p(parameters.size());
    for (std::size_t i = 0; i < parameters.size(); ++i) p[i] = parameters[i].default_value;
    return p;
  }

  // Storage of the right sizes for evaluate(), allocated once per run.
  Kinematics make_kinematics() const {
    FrameKinematics frame;
    frame.d.resize(3, free_count());
    frame.th.resize(3, free_count());
    Kinematics k;
    k.bodies.assign(bodies.size(), frame);
    k.points.assign(points.size(), frame);
    k.q.resize(coordinates.size());
    k.qd.resize(coordinates.size());
    k.qdd.resize(coordinates.size());
    return k;
  }
};

}  // namespace bumpwave
