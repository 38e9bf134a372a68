#include "population_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace report {

double percentile(std::vector<double> samples, double p) {
  if (samples.empty()) throw std::invalid_argument("percentile: no samples");
  if (!(p >= 0 && p <= 1)) throw std::invalid_argument("percentile: the share must be in [0, 1]");
  std::sort(samples.begin(), samples.end());
  const double h = p * static_cast<double>(samples.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= samples.size()) return samples.back();
  return samples[below] + (h - static_cast<double>(below)) * (samples[below + 1] - samples[below]);
}

double period_dose(const std::vector<double>& sampled_vdv, double passages) {
  if (sampled_vdv.empty()) return 0;
  double sum = 0;
  for (const double v : sampled_vdv) sum += v * v * v * v;
  return std::pow(passages / static_cast<double>(sampled_vdv.size()) * sum, 0.25);
}

}  // namespace report
