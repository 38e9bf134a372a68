#include "operator/viscoelastic_damping.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soil {

std::complex<double> ViscoelasticDamping::ratio_at_angular(std::complex<double> w,
                                                           double scale) const {
  std::complex<double> r = 1;
  for (std::size_t l = 0; l < weights.size(); ++l) {
    const double wl = relaxation_frequencies[l];
    r -= scale * weights[l] * wl / (wl + std::complex<double>(0, 1) * w);
  }
  return r;
}

std::complex<double> ViscoelasticDamping::modulus_ratio(double f, double scale) const {
  return ratio_at_angular(2 * std::numbers::pi * f, scale);
}

double ViscoelasticDamping::ratio_at(double f, double scale) const {
  const std::complex<double> r = modulus_ratio(f, scale);
  return 0.5 * r.imag() / r.real();
}

double ViscoelasticDamping::unrelaxed_factor(double scale) const {
  if (model == DampingModel::hysteretic) {
    const double a = fitted_unrelaxed, ratio = scale / (a - scale * (a - 1));
    return 1 + ratio * (a - 1);
  }
  // The phase speed is sqrt(M_U / rho) / Re(r^(-1/2)): the given speed at the reference
  // frequency asks M_U = rho c^2 Re(r^(-1/2))^2.
  const double re = std::real(std::pow(modulus_ratio(reference_frequency, scale), -0.5));
  return re * re;
}

double ViscoelasticDamping::layer_scale(double ratio) const {
  if (model != DampingModel::hysteretic) return ratio;
  return ratio * fitted_unrelaxed / (1 + ratio * (fitted_unrelaxed - 1));
}

double ViscoelasticDamping::speed_ratio(double frequency, double scale) const {
  return std::sqrt(unrelaxed_factor(scale)) /
         std::real(std::pow(modulus_ratio(frequency, scale), -0.5));
}

double ViscoelasticDamping::weight_sum() const {
  double s = 0;
  for (double y : weights) s += y;
  return s;
}

ViscoelasticDamping fit_constant_q(double xi, double f1, double f2, int mechanisms) {
  if (!(xi >= 0 && xi < 0.5)) throw std::invalid_argument("damping: xi must be in [0, 0.5)");
  if (!(f1 > 0 && f2 > f1)) throw std::invalid_argument("damping: the band must be 0 < f1 < f2");
  if (mechanisms < 1) throw std::invalid_argument("damping: at least one mechanism");
  ViscoelasticDamping d;
  d.damping_ratio = xi;
  d.reference_frequency = std::sqrt(f1 * f2);
  d.band_low = f1, d.band_high = f2;
  if (xi == 0) return d;
  const double two_pi = 2 * std::numbers::pi;
  for (int l = 0; l < mechanisms; ++l)
    d.relaxation_frequencies.push_back(
        two_pi * f1 * std::pow(f2 / f1, mechanisms == 1 ? 0.5 : double(l) / (mechanisms - 1)));
  // Im M = Q^-1 Re M at each fitting frequency, linear in Y:
  //   sum_l Y_l (w_l w + Q^-1 w_l^2) / (w_l^2 + w^2) = Q^-1.
  const double q_inverse = 2 * xi;
  const int rows = 8 * mechanisms;
  Eigen::MatrixXd A(rows, mechanisms);
  Eigen::VectorXd b = Eigen::VectorXd::Constant(rows, q_inverse);
  for (int r = 0; r < rows; ++r) {
    const double w = two_pi * f1 * std::pow(f2 / f1, double(r) / (rows - 1));
    for (int l = 0; l < mechanisms; ++l) {
      const double wl = d.relaxation_frequencies[l];
      A(r, l) = (wl * w + q_inverse * wl * wl) / (wl * wl + w * w);
    }
  }
  const Eigen::VectorXd y = A.colPivHouseholderQr().solve(b);
  d.weights.assign(y.data(), y.data() + y.size());
  return d;
}

}  // namespace soil
