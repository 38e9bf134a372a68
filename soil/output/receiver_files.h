#pragma once
// The receivers' files in DIR (docs/soil-run-format.md): receivers.csv (t, receiver, x, y, ux,
// uy, uz, vx, vy, vz), ppv.csv, spectra.csv (amplitude spectra of the velocity up to f_max)
// and third_octaves.csv; each complete or absent. Throws std::runtime_error, writing nothing,
// when any recorded motion is not finite (the run has failed).
#include <string>

#include "output/receivers.h"

namespace soil {

void write_receiver_files(const Receivers& receivers, const std::string& directory,
                          double max_frequency);

}  // namespace soil
