#pragma once
// What the soil step takes from the vehicle's run: how long to step (from the load file) and
// where the receivers' line crosses the road (from the vehicle solver's record).
#include <optional>
#include <string>

namespace bumpwave::driver {

// The soil's time window: until every tyre's load has settled after the road (within 5 % of
// its start) plus 0.5 s, at least 1.5 s (a long vehicle's rear axle crosses within it too), at
// most the load file's end; as text with two decimals. Reads the columns t, wheel and fz.
std::string settled_window(const std::string& loads_csv);
// The same as a number [s] (before its rounding to text), and the load file's last time.
struct SoilWindow {
  double settled = 0, file_end = 0;
};
SoilWindow soil_window(const std::string& loads_csv);
// A window as the run file gives it: two decimals, as awk's printf wrote it.
std::string window_text(double seconds);
// A soil window's: rounded down instead where rounding would outlast the load file.
std::string window_text(const SoilWindow& w);

// The middle of the road's profile as the vehicle solver placed it (its --record file's
// road.placed_from_m and placed_to_m), or nothing for a road without a profile.
std::optional<double> placed_middle(const std::string& record_json);

}  // namespace bumpwave::driver
