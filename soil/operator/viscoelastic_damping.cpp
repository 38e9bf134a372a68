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
    // The least-squares a of a (M / M_U) against 1 + 2 i s xi at the fit's frequencies: the
    // fit's own a at scale 1 (it is optimal along its own direction), its first-order
    // continuation for the other layers.
    const std::complex<double> target(1, 2 * scale * damping_ratio);
    double num = 0, den = 0;
    for (std::size_t k = 0; k < fit_frequencies.size(); ++k) {
      const std::complex<double> g = modulus_ratio(fit_frequencies[k], scale);
      num += fit_weights[k] * std::real(std::conj(g) * target);
      den += fit_weights[k] * std::norm(g);
    }
    return num / den;
  }
  // The phase speed is sqrt(M_U / rho) / Re(r^(-1/2)): the given speed at the reference
  // frequency asks M_U = rho c^2 Re(r^(-1/2))^2.
  const double re = std::real(std::pow(modulus_ratio(reference_frequency, scale), -0.5));
  return re * re;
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
