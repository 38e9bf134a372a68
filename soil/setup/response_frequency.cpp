#include "setup/response_frequency.h"

#include <algorithm>
#include <cmath>

#include "io/spectra.h"
#include "loads/test_pulse.h"

namespace soil {
namespace {

// The total vertical load's change from its start, at a fixed step.
std::vector<double> load_change(const RunDescription& run, const std::vector<LoadHistory>& loads,
                                double dt) {
  const long samples = std::max(2L, std::lround(run.duration / dt) + 1);
  std::vector<double> f(samples, 0.0);
  if (run.pulse)
    for (long i = 0; i < samples; ++i)
      f[i] = run.pulse->amplitude * (pulse_shape(*run.pulse, i * dt) - pulse_shape(*run.pulse, 0));
  for (const LoadHistory& h : loads) {
    std::vector<double> total(h.times.size(), 0.0);
    for (const TyreHistory& t : h.tyres)
      for (std::size_t i = 0; i < t.samples.size(); ++i) total[i] += t.samples[i].fz;
    // Linear between the file's samples, as the loads are applied.
    std::size_t j = 0;
    for (long i = 0; i < samples; ++i) {
      const double t = i * dt;
      while (j + 2 < h.times.size() && h.times[j + 1] <= t) ++j;
      const double w = std::clamp((t - h.times[j]) / (h.times[j + 1] - h.times[j]), 0.0, 1.0);
      f[i] += (1 - w) * total[j] + w * total[j + 1] - total.front();
    }
  }
  return f;
}

// The velocity-like spectrum (2 pi f |F(f)|)^2 (up to a constant) over [1 Hz, f_max].
struct Spectrum {
  std::vector<double> frequencies, energy;
};

Spectrum velocity_spectrum(const RunDescription& run, const std::vector<LoadHistory>& loads) {
  // At least 10 samples per period of f_max and 400 frequencies over the band, at most 2e4
  // samples (a run that long at so high an f_max is refused by its estimate first).
  const double top = std::max(run.max_frequency, 2.0);
  const double dt = std::max(0.1 / top, run.duration / 2e4), df = std::max(0.25, (top - 1) / 400);
  Spectrum s;
  for (double f = 1; f <= top + 1e-9; f += df) s.frequencies.push_back(f);
  const std::vector<double> amplitude =
      bumpwave::amplitude_spectrum(load_change(run, loads, dt), dt, s.frequencies);
  for (std::size_t i = 0; i < s.frequencies.size(); ++i)
    s.energy.push_back(std::pow(s.frequencies[i] * amplitude[i], 2));
  return s;
}

}  // namespace

DampingBand loads_band(const RunDescription& run, const std::vector<LoadHistory>& loads) {
  const double top = std::max(run.max_frequency, 2.0);
  const Spectrum s = velocity_spectrum(run, loads);
  double total = 0;
  for (double e : s.energy) total += e;
  DampingBand b{1, top, {}, {}};
  if (total > 0) {
    double below = 0;
    bool low_found = false;
    for (std::size_t i = 0; i < s.energy.size(); ++i) {
      below += s.energy[i];
      if (!low_found && below >= 0.01 * total) b.low = s.frequencies[i], low_found = true;
      if (below >= 0.99 * total) {
        b.high = s.frequencies[i];
        break;
      }
    }
  }
  // At least a factor 2 wide (a single line's spectrum), within [1 Hz, f_max].
  if (b.high < 2 * b.low) {
    const double centre = std::sqrt(b.low * b.high);
    b.low = std::max(1.0, centre / std::sqrt(2.0));
    b.high = std::min(top, b.low * 2);
    b.low = std::min(b.low, b.high / 2);
  }
  // The weight per log f: the velocity's energy times f^2, for an error in the modulus shifts
  // the phase by omega t (dM / 2M), so the trace's error grows with f at a given distance; times
  // f for log f.
  if (total > 0)
    for (std::size_t i = 0; i < s.frequencies.size(); ++i)
      b.frequencies.push_back(s.frequencies[i]),
          b.weights.push_back(std::pow(s.frequencies[i], 3) * s.energy[i] / total);
  return b;
}

double response_frequency(const RunDescription& run, const std::vector<LoadHistory>& loads) {
  const double top = std::max(run.max_frequency, 2.0);
  const Spectrum s = velocity_spectrum(run, loads);
  double energy = 0, moment = 0;
  for (std::size_t i = 0; i < s.frequencies.size(); ++i)
    energy += s.energy[i], moment += s.energy[i] * s.frequencies[i];
  if (!(energy > 0)) return std::sqrt(top);  // no change: the band's centre
  return std::clamp(moment / energy, 1.0, top);
}

}  // namespace soil
