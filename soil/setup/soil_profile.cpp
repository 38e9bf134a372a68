#include "setup/soil_profile.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {

double Material::poisson_ratio() const {
  const double r =
      (pressure_wave_speed / shear_wave_speed) * (pressure_wave_speed / shear_wave_speed);
  return (r - 2) / (2 * (r - 1));
}

double Material::lame_lambda() const {
  return density *
         (pressure_wave_speed * pressure_wave_speed - 2 * shear_wave_speed * shear_wave_speed);
}

double Material::pressure_speed_from(double cs, double nu) {
  if (!(nu >= 0 && nu < 0.5)) throw std::invalid_argument("Poisson's ratio must be in [0, 0.5)");
  return cs * std::sqrt((2 - 2 * nu) / (1 - 2 * nu));
}

double Material::rayleigh_wave_speed() const {
  // (2 - x)^2 = 4 sqrt(1 - x) sqrt(1 - x k), x = (c_R / c_s)^2, k = (c_s / c_p)^2: bisection
  // on (0, 1), where the Rayleigh root is the only one.
  const double k = std::pow(shear_wave_speed / pressure_wave_speed, 2);
  auto f = [&](double x) {
    return std::pow(2 - x, 2) - 4 * std::sqrt(1 - x) * std::sqrt(1 - x * k);
  };
  double lo = 1e-6, hi = 1 - 1e-12;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return shear_wave_speed * std::sqrt(0.5 * (lo + hi));
}

SoilProfile::SoilProfile(std::vector<Layer> layers, Material half_space)
    : layers_(std::move(layers)), half_space_(half_space) {}

const Material& SoilProfile::at_depth(double depth) const {
  double top = 0;
  for (const Layer& l : layers_) {
    if (depth < top + l.thickness) return l.material;
    top += l.thickness;
  }
  return half_space_;
}

double Layer::dip_deg() const {
  return std::atan(std::hypot(bottom_gradient[0], bottom_gradient[1])) * 180 / std::numbers::pi;
}

double Layer::dip_direction_deg() const {
  return std::atan2(bottom_gradient[1], bottom_gradient[0]) * 180 / std::numbers::pi;
}

double SoilProfile::interface_depth(std::size_t i, double x, double y) const {
  double depth = 0;
  for (std::size_t k = 0; k <= i; ++k) depth += layers_[k].thickness;
  return depth + layers_[i].bottom_gradient[0] * std::clamp(x, level_off_[0], level_off_[1]) +
         layers_[i].bottom_gradient[1] * std::clamp(y, level_off_[2], level_off_[3]);
}

bool SoilProfile::dipping() const {
  return std::any_of(layers_.begin(), layers_.end(), [](const Layer& l) { return l.dips(); });
}

const Material& SoilProfile::at(double x, double y, double depth) const {
  for (const SiteFeature& f : features_)
    if (f.kind == SiteFeature::Kind::block && f.contains(x, y, depth)) return f.material;
  if (depth < 0 && topography_.kind == Topography::Kind::embankment) return fill_;
  if (!dipping()) return at_depth(depth);
  for (std::size_t i = 0; i < layers_.size(); ++i)
    if (depth < interface_depth(i, x, y)) return layers_[i].material;
  return half_space_;
}

// Every material of the site: the layers', the half-space's, the blocks', an embankment's fill.
std::vector<const Material*> SoilProfile::materials() const {
  std::vector<const Material*> all{&half_space_};
  for (const Layer& l : layers_) all.push_back(&l.material);
  for (const SiteFeature& f : features_)
    if (f.kind == SiteFeature::Kind::block) all.push_back(&f.material);
  if (topography_.kind == Topography::Kind::embankment) all.push_back(&fill_);
  return all;
}

double SoilProfile::slowest_shear_speed() const {
  double c = half_space_.shear_wave_speed;
  for (const Material* m : materials()) c = std::min(c, m->shear_wave_speed);
  return c;
}

double SoilProfile::largest_damping_ratio() const {
  double xi = half_space_.damping_ratio;
  for (const Material* m : materials()) xi = std::max(xi, m->damping_ratio);
  return xi;
}

bool SoilProfile::uniform_damping() const {
  const auto all = materials();
  return std::all_of(all.begin(), all.end(), [&](const Material* m) {
    return m->damping_ratio == half_space_.damping_ratio;
  });
}

double SoilProfile::fastest_pressure_speed() const {
  double c = half_space_.pressure_wave_speed;
  for (const Material* m : materials()) c = std::max(c, m->pressure_wave_speed);
  return c;
}

std::vector<double> SoilProfile::interface_depths() const {
  std::vector<double> depths;
  double top = 0;
  for (const Layer& l : layers_) depths.push_back(top += l.thickness);
  return depths;
}

}  // namespace soil
