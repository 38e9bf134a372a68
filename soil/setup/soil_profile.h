#pragma once
// The ground: layers over a half-space (their interfaces horizontal or dipping planes), each
// linear elastic with hysteretic damping ratio xi, and the blocks and trenches in it. Depth is
// measured downwards from the original ground's surface (z = 0, z up).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mesh/topography.h"
#include "setup/damping_choice.h"

namespace soil {

struct Material {
  double shear_wave_speed;     // c_s [m/s]
  double pressure_wave_speed;  // c_p [m/s]
  double density;              // rho [kg/m^3]
  double damping_ratio;        // xi [-]

  double poisson_ratio() const;
  double shear_modulus() const { return density * shear_wave_speed * shear_wave_speed; }
  double lame_lambda() const;
  // c_p from c_s and nu; throws std::invalid_argument unless 0 <= nu < 0.5.
  static double pressure_speed_from(double shear_wave_speed, double poisson_ratio);
  // Rayleigh wave speed of a half-space of this material (root of the Rayleigh equation).
  double rayleigh_wave_speed() const;
};

struct Layer {
  double thickness;  // [m] (under x = y = 0 where its bottom dips)
  Material material;
  // A dipping bottom interface: its depth grows by these per metre along x and y (the plane
  // through its depth at x = y = 0); zero: horizontal.
  std::array<double, 2> bottom_gradient{0, 0};
  bool dips() const { return bottom_gradient[0] != 0 || bottom_gradient[1] != 0; }
  double dip_deg() const;            // the bottom's dip below the horizontal
  double dip_direction_deg() const;  // towards which it deepens (0: +x, 90: +y)
};

// The ground's geometry beyond its layers, aligned with the axes (x along the road, y across,
// depth down): a block of its own material (a wave barrier, a filled trench, a foundation, a
// pipe's surround), or an open trench (no ground at all: its walls and floor free surfaces).
struct SiteFeature {
  enum class Kind { block, trench };
  Kind kind = Kind::block;
  std::string name;                         // where it was given, e.g. "site.features[0]"
  std::array<double, 2> x{}, y{}, depth{};  // [min, max] [m]; a trench's depth from 0
  bool along_road = false;  // a pavement strip: x unbounded (the whole box's length)
  Material material{};      // a block's
  // Strictly inside (a point on a face belongs to neither side: callers nudge into a cell).
  bool contains(double px, double py, double pdepth) const {
    return px > x[0] && px < x[1] && py > y[0] && py < y[1] && pdepth > depth[0] &&
           pdepth < depth[1];
  }
};

class SoilProfile {
 public:
  SoilProfile(std::vector<Layer> layers, Material half_space);
  // By depth alone, the interfaces where they lie under x = y = 0.
  const Material& at_depth(double depth) const;
  // The depth of the bottom of layer `i` under (x, y) [m]; a dipping one levels off outside
  // `set_level_off`'s box (x0, x1, y0, y1: the mesh's, inside its absorbing layer).
  double interface_depth(std::size_t i, double x, double y) const;
  void set_level_off(const std::array<double, 4>& box) { level_off_ = box; }
  bool dipping() const;  // any interface not horizontal
  // The material at a point: a block's where one holds it, an embankment's fill above the
  // original ground (depth < 0), else its layer's.
  const Material& at(double x, double y, double depth) const;
  void set_features(std::vector<SiteFeature> features) { features_ = std::move(features); }
  const std::vector<SiteFeature>& features() const { return features_; }
  // The surface across the road (flat unless an embankment or a cutting), and an embankment's
  // fill: the layers follow the original ground below either.
  void set_topography(const Topography& t, const Material& fill) { topography_ = t, fill_ = fill; }
  const Topography& topography() const { return topography_; }
  const Material& fill() const { return fill_; }
  const std::vector<Layer>& layers() const { return layers_; }
  const Material& half_space() const { return half_space_; }
  std::vector<const Material*> materials() const;  // every one the site holds
  double slowest_shear_speed() const;
  double fastest_pressure_speed() const;
  double largest_damping_ratio() const;
  bool uniform_damping() const;                  // one xi in every layer and the half-space
  std::vector<double> interface_depths() const;  // tops of layers 2.. and of the half-space
  // Where the given wave speeds hold [Hz] (site.reference_frequency; the viscoelastic ground
  // is dispersive): unset, the damping's own default (operator/viscoelastic_damping.h).
  std::optional<double> reference_frequency() const { return reference_frequency_; }
  void set_reference_frequency(double f) { reference_frequency_ = f; }
  // site.damping_model, and the hysteretic fit's band (set by prepare()).
  DampingModel damping_model() const { return damping_model_; }
  void set_damping_model(DampingModel m) { damping_model_ = m; }
  const DampingBand& damping_band() const { return damping_band_; }
  void set_damping_band(DampingBand b) { damping_band_ = std::move(b); }

 private:
  std::vector<Layer> layers_;
  Material half_space_;
  std::vector<SiteFeature> features_;
  Topography topography_;
  Material fill_{};
  std::array<double, 4> level_off_{-1e300, 1e300, -1e300, 1e300};
  std::optional<double> reference_frequency_;
  DampingModel damping_model_ = DampingModel::constant_q;
  DampingBand damping_band_;
};

}  // namespace soil
