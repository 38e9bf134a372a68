#include "kinematics_derivation.h"

#include <fmt/format.h>

#include <array>

#include "element_values.h"
#include "model_validation.h"

namespace mbsgen {
namespace {

using GiNaC::ex;
using Vec = std::array<ex, 3>;
using Mat = std::array<Vec, 3>;  // Mat[row][column]

Vec operator+(const Vec& a, const Vec& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec operator*(const Vec& a, const ex& s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec operator*(const Mat& m, const Vec& v) {
  Vec r;
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}
Mat operator*(const Mat& a, const Mat& b) {
  Mat r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
Vec column(const Mat& m, int j) {
  return {m[0][j], m[1][j], m[2][j]};
}
Vec zero_vec() {
  return {0, 0, 0};
}
Mat identity() {
  return {Vec{1, 0, 0}, Vec{0, 1, 0}, Vec{0, 0, 1}};
}

// Rotation by `angle` about local axis 0 (x), 1 (y) or 2 (z): the frame after the rotation
// expressed in the frame before it.
Mat elementary_rotation(int axis, const ex& angle) {
  const ex c = cos(angle), s = sin(angle);
  switch (axis) {
    case 0: return {Vec{1, 0, 0}, Vec{0, c, -s}, Vec{0, s, c}};
    case 1: return {Vec{c, 0, s}, Vec{0, 1, 0}, Vec{-s, 0, c}};
    default: return {Vec{c, -s, 0}, Vec{s, c, 0}, Vec{0, 0, 1}};
  }
}

// Everything known about one frame, in ground axes. R = R_base * rotation(last_axis,
// last_angle): the last group of same-axis rotations is kept apart so that it can merge.
struct Frame {
  Mat R = identity(), R_base = identity();
  int last_axis = -1;
  ex last_angle = 0;
  Vec p = zero_vec(), v = zero_vec(), a = zero_vec(), w = zero_vec(), wd = zero_vec();
  std::vector<Vec> d, th;  // one per free coordinate
};

class Derivation {
 public:
  explicit Derivation(const SymbolicModel& model)
      : model_(model), free_(model.free_coordinates()) {}

  Program kinematics() {
    Program program;
    program.inputs = inputs();
    program.sections.push_back(coordinate_section());
    Frame ground;
    ground.d.assign(free_.size(), zero_vec());
    ground.th.assign(free_.size(), zero_vec());
    std::map<std::string, Frame> frames{{"ground", ground}};
    const auto& bodies = model_.model().bodies;
    std::map<const Point*, int> point_index;  // file order, as in the model's point table
    for (const Body& b : bodies)
      for (const Point& p : b.points) point_index.emplace(&p, static_cast<int>(point_index.size()));
    for (const Body* body : bodies_parent_first(model_.model())) {
      const int index = static_cast<int>(body - bodies.data());
      Frame frame = walk(frames.at(body->parent), body->chain);
      Section section = frame_section(
          fmt::format("body {} (parent {}): {}", body->name, body->parent, chain_text(body->chain)),
          fmt::format("bumpwave::FrameKinematics& {} = out_.bodies[{}];", body->name, index));
      materialize(frame, body->name, section);
      program.sections.push_back(std::move(section));
      for (const Point& point : body->points) {
        Frame at = walk(frame, point.chain);
        Section s = frame_section(
            fmt::format("point {} on {}: {}", point.name, body->name, chain_text(point.chain)),
            fmt::format("bumpwave::FrameKinematics& {} = out_.points[{}];", point.name,
                        point_index.at(&point)));
        materialize(at, point.name, s);
        program.sections.push_back(std::move(s));
      }
      frames[body->name] = std::move(frame);
    }
    return program;
  }

  Program mass_properties() {
    Program program;
    program.inputs = parameter_inputs();
    const auto& bodies = model_.model().bodies;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Body& b = bodies[i];
      Section s;
      s.comment.push_back(fmt::format(" body {}", b.name));
      s.prelude.push_back(fmt::format("bumpwave::MassProperties& {} = out_[{}];", b.name, i));
      s.statements.push_back(
          {b.name + ".mass", b.mass.text.empty() ? ex(0) : model_.parse(b.mass)});
      std::array<ex, 6> I{0, 0, 0, 0, 0, 0};  // Ixx Iyy Izz Ixy Ixz Iyz
      for (std::size_t k = 0; k < b.inertia.size(); ++k) I[k] = model_.parse(b.inertia[k]);
      const int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
      for (int k = 0; k < 6; ++k) {
        s.statements.push_back({fmt::format("{}.inertia({},{})", b.name, row[k], col[k]), I[k]});
        if (row[k] != col[k])
          s.statements.push_back({fmt::format("{}.inertia({},{})", b.name, col[k], row[k]), I[k]});
      }
      program.sections.push_back(std::move(s));
    }
    return program;
  }

  // The force elements', tyres' and gravity's values, one slot each (element_values.h).
  Program element_values() {
    Program program;
    program.inputs = parameter_inputs();
    const ValueLayout layout = value_layout(model_.model());
    Section* section = nullptr;
    std::string owner = "?";
    for (std::size_t i = 0; i < layout.slots.size(); ++i) {
      const ValueSlot& slot = layout.slots[i];
      if (!section || slot.owner != owner) {
        owner = slot.owner;
        program.sections.emplace_back();
        section = &program.sections.back();
        section->comment.push_back(owner.empty() ? " gravity" : " " + owner);
      }
      section->statements.push_back({fmt::format("out_[{}]", i), model_.parse(slot.expression)});
    }
    return program;
  }

 private:
  const SymbolicModel& model_;
  std::vector<const CoordinateSymbols*> free_;

  std::vector<Input> parameter_inputs() const {
    std::vector<Input> in;
    const auto& params = model_.model().parameters;
    for (std::size_t i = 0; i < params.size(); ++i) {
      std::string comment = params[i].unit.empty() ? "" : "[" + params[i].unit + "]";
      if (!params[i].description.empty())
        comment += (comment.empty() ? "" : " ") + params[i].description;
      in.push_back({params[i].name, fmt::format("param_[{}]", i), comment});
    }
    return in;
  }

  std::vector<Input> inputs() const {
    std::vector<Input> in = parameter_inputs();
    for (const auto* c : free_) {
      const std::string comment = c->source->description;
      in.push_back({c->source->name, fmt::format("q_[{}]", c->free_index), comment});
      in.push_back({c->source->name + "_d", fmt::format("qd_[{}]", c->free_index), ""});
      in.push_back({c->source->name + "_dd", fmt::format("qdd_[{}]", c->free_index), ""});
    }
    return in;
  }

  // Prescribed coordinates as locals, then every coordinate's value, rate and acceleration.
  Section coordinate_section() const {
    Section s;
    s.comment.push_back(
        " coordinates: free ones are inputs, prescribed ones follow t, locked ones are fixed");
    for (const auto& c : model_.coordinates()) {
      if (c.source->kind != CoordinateKind::prescribed) continue;
      const ex rate = model_.time_derivative(c.value);
      s.statements.push_back({c.q.get_name(), c.value, true});
      s.statements.push_back({c.qd.get_name(), rate, true});
      s.statements.push_back({c.qdd.get_name(), model_.time_derivative(rate), true});
    }
    const auto& all = model_.coordinates();
    for (std::size_t i = 0; i < all.size(); ++i) {
      const bool locked = all[i].source->kind == CoordinateKind::locked;
      s.statements.push_back({fmt::format("out_.q({})", i), locked ? all[i].value : ex(all[i].q)});
      s.statements.push_back({fmt::format("out_.qd({})", i), locked ? ex(0) : ex(all[i].qd)});
      s.statements.push_back({fmt::format("out_.qdd({})", i), locked ? ex(0) : ex(all[i].qdd)});
    }
    return s;
  }

  Section frame_section(const std::string& title, const std::string& prelude) const {
    Section s;
    s.comment.push_back(" " + title);
    if (!free_.empty()) {
      std::string columns = " columns of d, th:";
      for (const auto* c : free_) columns += fmt::format(" {} {}", c->free_index, c->source->name);
      s.comment.push_back(columns);
    }
    s.prelude.push_back(prelude);
    return s;
  }

  Frame walk(Frame frame, const std::vector<Transform>& chain) const {
    for (const Transform& t : chain) {
      if (t.kind == TransformKind::disp)
        displace(frame,
                 {model_.parse(t.args[0]), model_.parse(t.args[1]), model_.parse(t.args[2])});
      else
        rotate(frame, static_cast<int>(t.kind) - static_cast<int>(TransformKind::rotx),
               model_.parse(t.args[0]));
    }
    return frame;
  }

  Vec rate(const Vec& r) const {
    return {model_.time_derivative(r[0]), model_.time_derivative(r[1]),
            model_.time_derivative(r[2])};
  }

  // Tdisp(r): p += R r; the offset turns with the frame (w x R r) and changes (R rdot).
  void displace(Frame& f, const Vec& r) const {
    const Vec rd = rate(r), rdd = rate(rd);
    const Vec rg = f.R * r, rgd = f.R * rd;
    f.p = f.p + rg;
    f.v = f.v + cross(f.w, rg) + rgd;
    f.a = f.a + cross(f.wd, rg) + cross(f.w, cross(f.w, rg)) + cross(f.w, rgd) * 2 + f.R * rdd;
    for (std::size_t j = 0; j < free_.size(); ++j) {
      const auto& q = free_[j]->q;
      const Vec dr{r[0].diff(q), r[1].diff(q), r[2].diff(q)};
      f.d[j] = f.d[j] + cross(f.th[j], rg) + f.R * dr;
    }
  }

  // Trot about local axis `axis` by `angle`: w += u * rate with u that axis in ground.
  void rotate(Frame& f, int axis, const ex& angle) const {
    const Vec u = column(f.R, axis);  // the same before and after the rotation
    const ex rate = model_.time_derivative(angle);
    f.wd = f.wd + cross(f.w, u) * rate + u * model_.time_derivative(rate);
    f.w = f.w + u * rate;
    for (std::size_t j = 0; j < free_.size(); ++j) f.th[j] = f.th[j] + u * angle.diff(free_[j]->q);
    if (axis == f.last_axis) {
      f.last_angle += angle;
    } else {
      f.R_base = f.R;
      f.last_axis = axis;
      f.last_angle = angle;
    }
    f.R = f.R_base * elementary_rotation(axis, f.last_angle);
  }

  // Emits the frame's outputs; each non-trivial value becomes a named symbol that later
  // frames refer to, which keeps expressions short and the generated code readable.
  static void materialize(Frame& f, const std::string& name, Section& s) {
    auto emit = [&](ex& value, const std::string& target) {
      s.statements.push_back({target, value});
      if (!GiNaC::is_a<GiNaC::numeric>(value) && !GiNaC::is_a<GiNaC::symbol>(value))
        value = GiNaC::symbol(target);
    };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) emit(f.R[i][j], fmt::format("{}.R({},{})", name, i, j));
    const std::pair<Vec*, const char*> vectors[] = {
        {&f.p, "p"}, {&f.v, "v"}, {&f.a, "a"}, {&f.w, "w"}, {&f.wd, "wd"}};
    for (auto [vec, label] : vectors)
      for (int i = 0; i < 3; ++i) emit((*vec)[i], fmt::format("{}.{}({})", name, label, i));
    for (std::size_t j = 0; j < f.d.size(); ++j)
      for (int i = 0; i < 3; ++i) emit(f.d[j][i], fmt::format("{}.d({},{})", name, i, j));
    for (std::size_t j = 0; j < f.th.size(); ++j)
      for (int i = 0; i < 3; ++i) emit(f.th[j][i], fmt::format("{}.th({},{})", name, i, j));
  }
};

}  // namespace

std::string chain_text(const std::vector<Transform>& chain) {
  static const char* names[] = {"Tdisp", "Trotx", "Troty", "Trotz"};
  std::string text;
  for (const Transform& t : chain) {
    if (!text.empty()) text += ' ';
    text += names[static_cast<int>(t.kind)];
    text += '(';
    for (std::size_t i = 0; i < t.args.size(); ++i) text += (i ? ", " : "") + t.args[i].text;
    text += ')';
  }
  return text.empty() ? "(coincides with its parent)" : text;
}

DerivedModel derive_model(const SymbolicModel& model) {
  Derivation derivation(model);
  return {derivation.kinematics(), derivation.mass_properties(), derivation.element_values()};
}

}  // namespace mbsgen
