#include "elements/fromm_tyre.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace bumpwave {

struct FrommTyre::Solution {
  std::vector<int> index;                    // spokes in contact, in angle order
  std::vector<double> delta, delta_rate, x;  // their deflection, its rate, road contact x
  double front_edge = 0, rear_edge = 0;      // contact edges along x
  // Signed deflection and its rate of every spoke from one before the first in contact to
  // one after the last (negative: by how much a spoke misses the road).
  int first = 0;
  std::vector<double> signed_delta, signed_rate;
};

namespace {

// Integral over one spoke interval of max(0, f), f linear between fa and fb, per unit angle,
// and its derivatives with respect to fa and fb. Continuous with its derivatives as a contact
// edge crosses the interval, so the tyre's force has no jumps when a spoke touches down.
struct Clipped {
  double value, d_fa, d_fb;
};
Clipped clipped_integral(double fa, double fb) {
  if (fa >= 0 && fb >= 0) return {0.5 * (fa + fb), 0.5, 0.5};
  if (fa <= 0 && fb <= 0) return {0, 0, 0};
  if (fb < 0) {
    const double d = fa - fb;
    return {fa * fa / (2 * d), fa * (fa - 2 * fb) / (2 * d * d), fa * fa / (2 * d * d)};
  }
  const Clipped c = clipped_integral(fb, fa);
  return {c.value, c.d_fb, c.d_fa};
}

}  // namespace

// Deflected area of spokes with signed deflections p, and dA/dp_i: the area between the
// undeformed circle and the road, sum of delta (r0 - delta/2) over the spokes' sectors.
double FrommTyre::area_of(const std::vector<double>& p, std::vector<double>* gradient) const {
  const double r0 = data_.radius;
  double area = 0;
  if (gradient) gradient->assign(p.size(), 0.0);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double fa = p[i] * (r0 - p[i] / 2), fb = p[i + 1] * (r0 - p[i + 1] / 2);
    const Clipped c = clipped_integral(fa, fb);
    area += c.value * dphi_;
    if (gradient) {
      (*gradient)[i] += c.d_fa * (r0 - p[i]) * dphi_;
      (*gradient)[i + 1] += c.d_fb * (r0 - p[i + 1]) * dphi_;
    }
  }
  return area;
}

FrommTyre::FrommTyre(std::string name, FrameRef wheel_centre, FrommTyreData data,
                     std::shared_ptr<const RoadProfile> road)
    : name_(std::move(name)), centre_(wheel_centre), data_(data), road_(std::move(road)) {
  if (!(data.radius > 0) || !(data.stiffness > 0) || data.damping < 0 || !(data.width > 0) ||
      data.friction < 0 || data.spokes < 11 || !(data.sector > 0 && data.sector < 1.5))
    throw std::invalid_argument(name_ +
                                ": tyre data must be positive (radius, stiffness, width, spokes)");
  dphi_ = 2 * data.sector / (data.spokes - 1);
  for (int i = 0; i < data.spokes; ++i) {
    const double a = -data.sector + i * dphi_;
    spokes_.push_back({a, std::sin(a), std::cos(a)});
  }
  build_flat_road_table();
}

// The flat-road deflection as a function of the area, with the same spokes (so d_eq = d on a
// flat road), tabulated on a uniform grid of areas with its derivative for cubic Hermite
// interpolation: cheap, and smooth enough that the integrator sees no kinks. Tyres of one
// geometry share one table.
void FrommTyre::build_flat_road_table() {
  using Key = std::tuple<double, int, double>;
  static std::mutex mutex;
  static std::map<Key, std::tuple<double, std::vector<double>, std::vector<double>>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const Key key{data_.radius, data_.spokes, data_.sector};
  if (auto it = cache.find(key); it != cache.end()) {
    std::tie(area_step_, table_d_, table_slope_) = it->second;
    return;
  }
  const int nodes = 801;
  const double d_max = data_.radius * (1 - std::cos(data_.sector));
  area_step_ = flat_area(d_max) / (nodes - 1);
  double d = 0;
  for (int i = 0; i < nodes; ++i) {
    const double area = area_step_ * i;
    double lo = 0, hi = d_max;  // the area grows with d: Newton kept inside a bracket
    for (int k = 0; k < 100 && i > 0; ++k) {
      const auto [a, slope] = flat_area_and_slope(d);
      (a < area ? lo : hi) = d;
      double next = slope > 0 ? d - (a - area) / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - d) < 1e-15 || hi - lo < 1e-15) break;
      d = next;
    }
    table_d_.push_back(d);
    table_slope_.push_back(i == 0 ? 0.0 : flat_area_and_slope(d).second);
  }
  cache[key] = {area_step_, table_d_, table_slope_};
}

double FrommTyre::flat_area(double d) const {
  return flat_area_and_slope(d).first;
}

std::pair<double, double> FrommTyre::flat_area_and_slope(double d) const {
  std::vector<double> p, gradient;
  p.reserve(spokes_.size());
  for (const Spoke& s : spokes_) p.push_back(data_.radius - (data_.radius - d) / s.cos);
  const double area = area_of(p, &gradient);
  double slope = 0;
  for (std::size_t i = 0; i < p.size(); ++i) slope += gradient[i] / spokes_[i].cos;
  return {area, slope};
}

std::pair<double, double> FrommTyre::equivalent_deflection(double area) const {
  if (area <= 0) return {0, 0};
  const double u = area / area_step_;
  const std::size_t i = std::min(static_cast<std::size_t>(u), table_d_.size() - 2);
  if (i == 0) {  // near zero, d grows like area^(2/3): interpolate from the exact slope
    const double d = table_d_[1] * std::pow(u, 2.0 / 3.0);
    return {d, flat_area_and_slope(std::max(d, 1e-12)).second};
  }
  // Cubic Hermite in the area, with derivatives dd/dA = 1 / (dA/dd) at the nodes.
  const double s = u - static_cast<double>(i), h = area_step_;
  const double d0 = table_d_[i], d1 = table_d_[i + 1], m0 = h / table_slope_[i],
               m1 = h / table_slope_[i + 1];
  const double s2 = s * s, s3 = s2 * s;
  const double d = (2 * s3 - 3 * s2 + 1) * d0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * d1 +
                   (s3 - s2) * m1;
  const double dd_du = (6 * s2 - 6 * s) * d0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * d1 +
                       (3 * s2 - 2 * s) * m1;
  return {d, h / dd_du};
}

// Distance from the centre along the spoke to the road, r0 if the spoke's end stays above it;
// Newton starts where the spoke would meet the road at `guess_height` (the previous spoke's
// contact: a step or two fewer than from the free end), or from the free end without one.
double FrommTyre::spoke_length_to_road(const Spoke& s, const Eigen::Vector3d& c,
                                       std::optional<double> guess_height) const {
  const double r0 = data_.radius;
  auto gap = [&](double rho) { return c.z() - rho * s.cos - road_->height(c.x() + rho * s.sin); };
  const double g_end = gap(r0);
  if (g_end > 0) return r0;
  // Newton from the guess or the free end; the bracket [0, r0] guards against kinks and steps
  // (and a centre under the road, where the spoke is fully compressed: rho -> 0).
  double lo = 0, hi = r0, rho = r0;
  if (guess_height) rho = std::clamp((c.z() - *guess_height) / s.cos, 0.5 * r0, r0);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double g = rho == r0 ? g_end : gap(rho);  // (the free end's, already known)
    (g > 0 ? lo : hi) = rho;
    // Newton on the gap, kept inside the bracket (profiles may have kinks and steps).
    const double dg = -s.cos - road_->slope(c.x() + rho * s.sin) * s.sin;
    const double step = dg != 0 ? -g / dg : 0;
    // Newton's error after a step is of the step's square: 1e-9 m leaves ~1e-18 m.
    if (std::abs(step) < 1e-9) return rho + step;
    double next = rho + step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo < 1e-11) return next;
    rho = next;
  }
  return rho;
}

FrommTyre::Solution FrommTyre::solve(const FrameKinematics& c) const {
  Solution s;
  const double r0 = data_.radius;
  for (auto* v : {&s.delta, &s.delta_rate, &s.x, &s.signed_delta, &s.signed_rate})
    v->reserve(spokes_.size());
  s.index.reserve(spokes_.size());
  int first = -1, last = -1;
  std::optional<double> contact_height;  // the last touching spoke's road height
  for (int i = 0; i < static_cast<int>(spokes_.size()); ++i) {
    const Spoke& spoke = spokes_[static_cast<std::size_t>(i)];
    const double rho = spoke_length_to_road(spoke, c.p, contact_height);
    const double delta = r0 - rho;
    if (delta <= 0) continue;
    const double x = c.p.x() + rho * spoke.sin;
    contact_height = c.p.z() - rho * spoke.cos;
    const double h_slope = road_->slope(x);
    // d(rho)/dt from the gap staying zero as the centre moves.
    const double rho_rate = (c.v.z() - h_slope * c.v.x()) / (spoke.cos + h_slope * spoke.sin);
    s.index.push_back(i), s.delta.push_back(delta), s.delta_rate.push_back(-rho_rate),
        s.x.push_back(x);
    if (first < 0) first = i;
    last = i;
  }
  if (first < 0) return s;
  // Edges: where the spoke deflection, continued linearly by the gap of the next spoke out,
  // reaches zero.
  auto edge = [&](int inside, int outside, double delta_inside) {
    const Spoke& a = spokes_[static_cast<std::size_t>(inside)];
    if (outside < 0 || outside >= static_cast<int>(spokes_.size())) return c.p.x() + r0 * a.sin;
    const Spoke& b = spokes_[static_cast<std::size_t>(outside)];
    const double free_end_gap = c.p.z() - r0 * b.cos - road_->height(c.p.x() + r0 * b.sin);
    const double delta_outside = -free_end_gap / b.cos;  // negative: how far the spoke misses
    const double f = delta_inside / (delta_inside - delta_outside);
    return c.p.x() + r0 * std::sin(a.angle + f * (b.angle - a.angle));
  };
  s.rear_edge = edge(first, first - 1, s.delta.front());
  s.front_edge = edge(last, last + 1, s.delta.back());
  // Signed deflections from one spoke before the contact to one after it.
  s.first = std::max(0, first - 1);
  const int end = std::min(static_cast<int>(spokes_.size()) - 1, last + 1);
  std::size_t j = 0;
  for (int i = s.first; i <= end; ++i) {
    const Spoke& b = spokes_[static_cast<std::size_t>(i)];
    if (j < s.index.size() && s.index[j] == i) {
      s.signed_delta.push_back(s.delta[j]), s.signed_rate.push_back(s.delta_rate[j]);
      ++j;
      continue;
    }
    // A spoke that misses the road: how far its ray, extended past r0, runs on to the road,
    // with the same rate formula as a touching spoke, so both join smoothly at touch-down.
    double rho = r0;
    for (int k = 0; k < 8; ++k) {
      const double x = c.p.x() + rho * b.sin, slope = road_->slope(x);
      const double gap = c.p.z() - rho * b.cos - road_->height(x);
      const double step = gap / (b.cos + slope * b.sin);
      rho += step;
      if (std::abs(step) < 1e-9) break;  // converged (the error now of the step's square)
    }
    const double slope = road_->slope(c.p.x() + rho * b.sin);
    s.signed_delta.push_back(r0 - rho);
    s.signed_rate.push_back(-(c.v.z() - slope * c.v.x()) / (b.cos + slope * b.sin));
  }
  return s;
}

namespace {

// Fromm's saturating brush force for a parabolic contact pressure.
double brush_force(double slip, double stiffness, double limit) {
  if (limit <= 0 || stiffness <= 0) return 0;
  const double theta = stiffness * std::abs(slip) / (3 * limit);
  const double magnitude = theta >= 1 ? limit : limit * (1 - std::pow(1 - theta, 3));
  return -std::copysign(magnitude, slip);
}

}  // namespace

ContactPatch FrommTyre::contact(const Kinematics& k, double) const {
  return evaluate(k, true);
}

ContactPatch FrommTyre::evaluate(const Kinematics& k, bool with_profile) const {
  const FrameKinematics& c = centre_.in(k);
  const Solution s = solve(c);
  ContactPatch patch;
  if (s.index.empty()) return patch;
  std::vector<double> gradient;
  const double area = area_of(s.signed_delta, &gradient);
  double area_rate = 0;
  for (std::size_t i = 0; i < gradient.size(); ++i) area_rate += gradient[i] * s.signed_rate[i];
  const auto [d_eq, area_slope] = equivalent_deflection(area);
  const double W = std::max(0.0, data_.stiffness * d_eq + data_.damping * area_rate / area_slope);
  if (W <= 0) return patch;
  // Spoke loads in proportion to deflection times the spoke's share of the road, so that the
  // pressure along the road follows the deflection (parabolic on a flat road), scaled so
  // that on a flat road their vertical sum is W; each pushes the wheel along its spoke.
  const std::size_t m = s.index.size();
  std::vector<double> weight(m);
  double vertical_share = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const double spacing = m == 1 ? 1.0
                                  : 0.5 * (s.x[std::min(j + 1, m - 1)] - s.x[j > 0 ? j - 1 : 0]) *
                                        ((j == 0 || j == m - 1) ? 2.0 : 1.0);
    weight[j] = s.delta[j] * spacing;
    vertical_share += weight[j] * spokes_[static_cast<std::size_t>(s.index[j])].cos;
  }
  Eigen::Vector3d on_wheel = Eigen::Vector3d::Zero();
  double moment_x = 0, total = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const Spoke& spoke = spokes_[static_cast<std::size_t>(s.index[j])];
    const double f = W * weight[j] / vertical_share;
    on_wheel += f * Eigen::Vector3d(-spoke.sin, 0, spoke.cos);
    if (with_profile) patch.x.push_back(s.x[j]), patch.load.push_back(f);
    moment_x += f * s.x[j], total += f;
  }
  const double xc = moment_x / total, slope = road_->slope(xc);
  const Eigen::Vector3d tangent = Eigen::Vector3d(1, 0, slope).normalized();
  const Eigen::Vector3d normal = Eigen::Vector3d(-slope, 0, 1).normalized();
  patch.half_length = 0.5 * (s.front_edge - s.rear_edge);
  patch.half_width = 0.5 * data_.width;
  patch.centre = {xc, c.p.y(), road_->height(xc)};
  // Brush forces against the slip of free rolling at the reference speed.
  const double N = std::max(0.0, on_wheel.dot(normal));
  const double v = data_.reference_speed;
  if (v > 0.1) {
    const double contact_area_factor = 2 * patch.half_length * patch.half_length;
    const double Fx =
        brush_force((c.v.dot(tangent) - v) / v, data_.longitudinal_brush * contact_area_factor,
                    data_.friction * N);
    const double Fy =
        brush_force(c.v.y() / v, data_.lateral_brush * contact_area_factor, data_.friction * N);
    on_wheel += Fx * tangent + Fy * Eigen::Vector3d::UnitY();
  }
  patch.in_contact = true;
  patch.force_on_road = -on_wheel;
  patch.normal = on_wheel.dot(normal);
  patch.longitudinal = on_wheel.dot(tangent);
  patch.lateral = on_wheel.y();
  return patch;
}

ElementOutput FrommTyre::apply(const Kinematics& k, double, BodyEfforts& efforts) const {
  const ContactPatch patch = evaluate(k, false);
  if (!patch.in_contact) return {0, 0};
  // Radial loads pass through the centre. The brush forces act in the contact, and their
  // moment about the centre turns the freely rolling wheel on its bearing, not the axle:
  // with the wheel's spin not modelled, the whole force acts on the axle at the centre.
  const Eigen::Vector3d F = -patch.force_on_road;
  const FrameKinematics& c = centre_.in(k);
  efforts.add_force_at(k, centre_.body, c.p, F);
  return {-patch.force_on_road.z(), F.dot(c.v)};
}

}  // namespace bumpwave
