#include "io/spectra.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "io/real_dft.h"

namespace bumpwave {

std::vector<double> amplitude_spectrum(const std::vector<double>& signal, double dt,
                                       const std::vector<double>& frequencies) {
  std::vector<double> amplitude;
  for (double f : frequencies) {
    // A rotating phasor, renormalised now and then, instead of a sine and cosine per sample.
    const std::complex<double> step = std::polar(1.0, -2 * std::numbers::pi * f * dt);
    std::complex<double> phase = 1, sum = 0;
    for (std::size_t i = 0; i < signal.size(); ++i) {
      sum += signal[i] * phase;
      phase *= step;
      if (i % 256 == 255) phase /= std::abs(phase);
    }
    amplitude.push_back(std::abs(sum) * dt);
  }
  return amplitude;
}

std::vector<Band> third_octave_bands(const std::vector<double>& signal, double dt, double f_low,
                                     double f_high) {
  if (signal.size() < 2 || !(dt > 0))
    throw std::invalid_argument("third-octave bands: need a sampled signal");
  const double duration = dt * static_cast<double>(signal.size());
  const double df = 1 / duration;  // DFT bin spacing
  std::vector<Band> bands;
  for (int k = static_cast<int>(std::lround(10 * std::log10(f_low)));
       std::pow(10.0, (k - 0.5) / 10.0) <= f_high; ++k) {
    const double centre = std::pow(10.0, k / 10.0);
    Band b{centre, centre * std::pow(10.0, -0.05), centre * std::pow(10.0, 0.05), 0};
    // Parseval: mean square = (2 / T^2) sum over positive bins of |V(f)|^2, with |V| in m.
    std::vector<double> bins;
    for (double f = std::ceil(b.lower / df) * df; f < b.upper; f += df) bins.push_back(f);
    double energy = 0;
    for (double a : amplitude_spectrum(signal, dt, bins))
      energy += 2 * a * a / (duration * duration);
    b.rms = std::sqrt(energy);
    bands.push_back(b);
  }
  return bands;
}

// The same sums as the direct Fourier series of the padded signal, by fast transforms of any
// length (real_dft.h), where the direct sums were O(n^2) (a population's doses, 12 a run, had
// taken 0.4 s a run).
std::vector<double> filtered(const std::vector<double>& x, double dt,
                             const std::function<std::complex<double>(double)>& response,
                             double f_stop) {
  if (x.empty()) return {};
  const std::size_t n = 2 * x.size();
  std::vector<double> padded(n, 0.0);
  std::copy(x.begin(), x.end(), padded.begin());
  std::vector<std::complex<double>> spectrum = real_dft(padded);
  for (std::size_t m = 0; m < spectrum.size(); ++m) {
    const double f = static_cast<double>(m) / (static_cast<double>(n) * dt);
    spectrum[m] = f >= f_stop ? std::complex<double>(0) : spectrum[m] * response(f);
  }
  std::vector<double> y = inverse_real_dft(spectrum, n);
  y.resize(x.size());
  return y;
}

double low_pass_gain(double f, double cutoff) {
  if (f >= cutoff) return 0;
  return f <= 0.8 * cutoff
             ? 1.0
             : 0.5 + 0.5 * std::cos(std::numbers::pi * (f - 0.8 * cutoff) / (0.2 * cutoff));
}

std::vector<double> low_pass(const std::vector<double>& x, double dt, double cutoff) {
  auto taper = [&](double f) { return std::complex<double>(low_pass_gain(f, cutoff)); };
  return filtered(x, dt, taper, cutoff);
}

}  // namespace bumpwave
