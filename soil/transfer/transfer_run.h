#pragma once
// The transfer run: a unit impulse at each receiver in each direction, 3 load cases per
// receiver stepped together from rest on exactly the model, step and stepper the run's own
// load cases would take, the displacement along the road's strip recorded at the receivers'
// sampling and turned into spectra below f_max; and the static displacement there under unit
// forces at the receivers (the static state's share). By reciprocity these are the receivers'
// responses to loads on the strip (transfer_functions.h).
#include "setup/prepared_run.h"
#include "simulation/simulation_options.h"
#include "transfer/transfer_functions.h"

namespace soil {

struct TransferRunSummary {
  long steps = 0;
  double time_step = 0, seconds_setup = 0, seconds_stepping = 0;
  int static_iterations = 0, processes = 1;
};

// The strip and the mesh are those of the run's load cases; the window served is the run's
// duration. Each receiver's impulses step until their response has died away, at most
// `recorded` seconds (capped at the duration) and the cut's taper beyond (0.1 s): the
// response later is taken as zero. On several processes each steps its part and the
// receivers' static solves are shared; the root returns the whole, the others an empty set.
TransferFunctions compute_transfer_functions(const PreparedRun& p, const SimulationOptions& options,
                                             double recorded,
                                             TransferRunSummary* summary = nullptr);

}  // namespace soil
