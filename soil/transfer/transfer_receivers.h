#pragma once
// Each load case's receivers from the transfer functions (transfer_functions.h): the loads'
// change on the strip's nodes, sampled as the functions are, tapered to zero after the window,
// transformed and summed against each receiver's spectra, back in time below f_max; the static
// share added to the displacements. The patches are integrated as a direct run integrates them;
// band-limit the receivers as its are (Receivers::limit_band) and they are its receivers but
// for the content above f_max that its band limit had taken out.
#include <functional>
#include <vector>

#include "output/receivers.h"
#include "setup/prepared_run.h"
#include "transfer/transfer_functions.h"

namespace soil {

// Throws std::invalid_argument when the functions are of another site, mesh or receivers (the
// key), when the run's window is longer than theirs, or when a case's tyres leave the strip.
// `computes(j)` false: load case j is left to another process (its receivers without samples).
std::vector<Receivers> receivers_from_transfer(
    const PreparedRun& p, const TransferFunctions& t,
    const std::function<bool(std::size_t)>& computes = [](std::size_t) { return true; });

}  // namespace soil
