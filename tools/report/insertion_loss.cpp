#include "insertion_loss.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include "io/csv_file.h"

namespace report {
namespace {

struct ReceiverPpv {
  double x, y, distance, largest;  // largest component [m/s]
};

std::vector<ReceiverPpv> read_ppv(const std::string& folder) {
  const bumpwave::CsvTable t = bumpwave::read_csv_table(folder + "/ppv.csv");
  const auto x = t.numbers("x_m"), y = t.numbers("y_m"), d = t.numbers("distance_m"),
             px = t.numbers("ppv_x_m_s"), py = t.numbers("ppv_y_m_s"), pz = t.numbers("ppv_z_m_s");
  std::vector<ReceiverPpv> ppv;
  for (std::size_t i = 0; i < x.size(); ++i)
    ppv.push_back({x[i], y[i], d[i], std::max({px[i], py[i], pz[i]})});
  return ppv;
}

// Per (band centre, receiver): the RMS velocity's magnitude in the band.
std::map<double, std::vector<double>> read_bands(const std::string& folder, std::size_t receivers) {
  const bumpwave::CsvTable t = bumpwave::read_csv_table(folder + "/third_octaves.csv");
  const auto id = t.numbers("receiver"), f = t.numbers("centre_Hz"), x = t.numbers("rms_x_m_s"),
             y = t.numbers("rms_y_m_s"), z = t.numbers("rms_z_m_s");
  std::map<double, std::vector<double>> bands;
  for (std::size_t i = 0; i < id.size(); ++i) {
    auto& band = bands.try_emplace(f[i], receivers, 0.0).first->second;
    if (id[i] >= 0 && id[i] < static_cast<double>(receivers))
      band[static_cast<std::size_t>(id[i])] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  }
  return bands;
}

}  // namespace

double insertion_loss_db(double with, double without) {
  if (with <= 0 && without <= 0) return 0;
  return 20 * std::log10(std::max(without, 1e-300) / std::max(with, 1e-300));
}

void write_insertion_loss(std::ostream& out, const std::string& with_features,
                          const std::string& without_features) {
  const auto with = read_ppv(with_features), without = read_ppv(without_features);
  if (with.size() != without.size())
    throw std::invalid_argument(fmt::format("{} and {}: the runs have different receivers",
                                            with_features, without_features));
  for (std::size_t i = 0; i < with.size(); ++i)
    if (std::abs(with[i].x - without[i].x) > 1e-6 || std::abs(with[i].y - without[i].y) > 1e-6)
      throw std::invalid_argument(fmt::format(
          "{} and {}: receiver {} lies at ({}, {}) in one, ({}, {}) in the other", with_features,
          without_features, i, with[i].x, with[i].y, without[i].x, without[i].y));
  out << "## With and without the ground's features\n\n"
         "The same loads on the same site without its features (`soil-without/`, the same box "
         "and resolution): the insertion loss IL = 20 log10(without / with), positive where the "
         "features reduce the vibration.\n\n"
         "| from the centre line [m] | largest component with [mm/s] | without [mm/s] | IL [dB] "
         "|\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < with.size(); ++i)
    out << fmt::format("| {:.1f} | {:.3f} | {:.3f} | {:+.1f} |\n", with[i].distance,
                       1e3 * with[i].largest, 1e3 * without[i].largest,
                       insertion_loss_db(with[i].largest, without[i].largest));
  // The bands that carry the motion: within 40 dB of the strongest band without the features.
  const auto bands_with = read_bands(with_features, with.size()),
             bands_without = read_bands(without_features, with.size());
  double strongest = 0;
  for (const auto& [f, values] : bands_without)
    for (double v : values) strongest = std::max(strongest, v);
  out << "\nInsertion loss per one-third octave band [dB] (the RMS velocity's magnitude), in "
         "the bands within 40 dB of the strongest:\n\n| band [Hz] |";
  std::string separator = "|---|";
  for (const auto& r : with) out << fmt::format(" {:.1f} m |", r.distance), separator += "---|";
  out << "\n" << separator << "\n";
  for (const auto& [f, values] : bands_without) {
    if (*std::max_element(values.begin(), values.end()) < 1e-2 * strongest) continue;
    const auto w = bands_with.find(f);
    if (w == bands_with.end()) continue;
    out << fmt::format("| {:.1f} |", f);
    for (std::size_t i = 0; i < values.size(); ++i)
      out << fmt::format(" {:+.1f} |", insertion_loss_db(w->second[i], values[i]));
    out << "\n";
  }
  out << "\n";
}

}  // namespace report
