#pragma once
// A mitigation's effect (a trench, a barrier: site.features) as the report shows it: the same
// loads on the same site with and without the features, two soil runs side by side; the
// insertion loss IL = 20 log10(without / with) of each receiver's PPV and of each one-third
// octave band's RMS velocity (positive: the feature reduces the vibration).
#include <ostream>
#include <string>

namespace report {

// Throws std::invalid_argument when the runs' receivers differ (they must be the same points).
void write_insertion_loss(std::ostream& out, const std::string& with_features,
                          const std::string& without_features);

// 20 log10(without / with) [dB]; 0 where both vanish.
double insertion_loss_db(double with, double without);

}  // namespace report
