#pragma once
// The ground: horizontal layers over a half-space, each linear elastic with hysteretic
// damping ratio xi. Depth is measured downwards from the surface (z = 0, z up).
#include <optional>
#include <string>
#include <vector>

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
  double thickness;  // [m]
  Material material;
};

class SoilProfile {
 public:
  SoilProfile(std::vector<Layer> layers, Material half_space);
  const Material& at_depth(double depth) const;
  const std::vector<Layer>& layers() const { return layers_; }
  const Material& half_space() const { return half_space_; }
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
  std::optional<double> reference_frequency_;
  DampingModel damping_model_ = DampingModel::constant_q;
  DampingBand damping_band_;
};

}  // namespace soil
