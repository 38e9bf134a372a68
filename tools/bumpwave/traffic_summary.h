#pragma once
// A traffic population's results from its runs' soil outputs (OUT/soil/RUN/ppv.csv and
// receivers.csv): OUT/passage_ppv.csv (each passage at each receiver: PPV, the vertical
// component and the vibration dose of that passage), OUT/percentiles.csv (per receiver the PPV
// that 50, 90, 95 and 99 % of the passages do not exceed), OUT/report.md (those, the dose per
// day and night after BS 6472-1, the passages and vehicles that govern) and
// OUT/ppv_exceedance.png (the share of passages above each PPV, per receiver).
#include <filesystem>
#include <vector>

#include "traffic_population.h"

namespace bumpwave::driver {

void write_traffic_summary(const std::vector<Passage>& passages, const Population& population,
                           const std::filesystem::path& out, long seconds);

}  // namespace bumpwave::driver
