#include "parameter_ranges.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace bumpwave {

void check_parameter_ranges(const ModelDefinition& model, const Eigen::VectorXd& parameters,
                            const std::vector<ParameterRange>& ranges) {
  for (const ParameterRange& r : ranges) {
    const int i = model.find_parameter(r.name);
    if (i < 0) throw std::logic_error("parameter range for unknown parameter " + r.name);
    const double value = parameters[i];
    const bool ok = std::isfinite(value) && (r.range == Range::positive ? value > 0 : value >= 0);
    if (!ok)
      throw std::invalid_argument(
          fmt::format("parameter {} = {:g} {}: must be {} ({})", r.name, value,
                      model.parameters[static_cast<std::size_t>(i)].unit,
                      r.range == Range::positive ? "greater than 0" : "0 or more", r.why));
  }
}

}  // namespace bumpwave
