#include "output/receiver_files.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_write.h"
#include "io/spectra.h"

namespace soil {

using bumpwave::amplitude_spectrum;
using bumpwave::Band;
using bumpwave::third_octave_bands;
using bumpwave::write_atomically;

void write_receiver_files(const Receivers& receivers, const std::string& directory,
                          double max_frequency) {
  const std::vector<double>& times = receivers.times();
  // Nothing non-finite is written: a run that produced it has failed.
  for (std::size_t r = 0; r < receivers.size(); ++r)
    for (std::size_t i = 0; i < times.size(); ++i)
      if (!receivers.motion(r)[i].allFinite())
        throw std::runtime_error(fmt::format(
            "receiver {} at ({}, {}): non-finite motion at t = {:.4g} s; nothing written", r,
            receivers.point(r)[0], receivers.point(r)[1], times[i]));
  std::filesystem::create_directories(directory);
  std::string history = "t_s,receiver,x_m,y_m,ux_m,uy_m,uz_m,vx_m_s,vy_m_s,vz_m_s\n";
  for (std::size_t i = 0; i < times.size(); ++i)
    for (std::size_t r = 0; r < receivers.size(); ++r) {
      const auto& m = receivers.motion(r)[i];
      history += fmt::format("{:.6f},{},{:.4f},{:.4f},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n",
                             times[i], r, receivers.point(r)[0], receivers.point(r)[1], m[0], m[1],
                             m[2], m[3], m[4], m[5]);
    }
  std::string table = "receiver,x_m,y_m,distance_m,ppv_x_m_s,ppv_y_m_s,ppv_z_m_s,ppv_m_s\n";
  for (std::size_t r = 0; r < receivers.size(); ++r) {
    const Eigen::Vector4d p = receivers.ppv(r);
    table += fmt::format("{},{:.4f},{:.4f},{:.4f},{:.6e},{:.6e},{:.6e},{:.6e}\n", r,
                         receivers.point(r)[0], receivers.point(r)[1],
                         std::abs(receivers.point(r)[1]), p[0], p[1], p[2], p[3]);
  }
  // Spectra of each velocity component.
  const double dt = times.size() > 1 ? times[1] - times[0] : 1.0;
  std::vector<double> frequencies;
  for (double f = 0; f <= max_frequency + 1e-9; f += 0.25) frequencies.push_back(f);
  std::string spectra = "receiver,f_Hz,vx_m_s_per_Hz,vy_m_s_per_Hz,vz_m_s_per_Hz\n",
              octaves = "receiver,centre_Hz,lower_Hz,upper_Hz,rms_x_m_s,rms_y_m_s,rms_z_m_s\n";
  for (std::size_t r = 0; r < receivers.size(); ++r) {
    std::vector<std::vector<double>> amplitude, bands_rms;
    std::vector<Band> bands;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> signal;
      for (const auto& m : receivers.motion(r)) signal.push_back(m[3 + c]);
      amplitude.push_back(amplitude_spectrum(signal, dt, frequencies));
      bands = third_octave_bands(signal, dt, 1.0, max_frequency);
      bands_rms.emplace_back();
      for (const Band& b : bands) bands_rms.back().push_back(b.rms);
    }
    for (std::size_t i = 0; i < frequencies.size(); ++i)
      spectra += fmt::format("{},{:.2f},{:.6e},{:.6e},{:.6e}\n", r, frequencies[i], amplitude[0][i],
                             amplitude[1][i], amplitude[2][i]);
    for (std::size_t i = 0; i < bands.size(); ++i)
      octaves += fmt::format("{},{:.3f},{:.3f},{:.3f},{:.6e},{:.6e},{:.6e}\n", r, bands[i].centre,
                             bands[i].lower, bands[i].upper, bands_rms[0][i], bands_rms[1][i],
                             bands_rms[2][i]);
  }
  write_atomically(std::filesystem::path(directory) / "spectra.csv", spectra);
  write_atomically(std::filesystem::path(directory) / "third_octaves.csv", octaves);
  write_atomically(std::filesystem::path(directory) / "receivers.csv", history);
  write_atomically(std::filesystem::path(directory) / "ppv.csv", table);
}

}  // namespace soil
