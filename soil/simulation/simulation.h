#pragma once
// One soilfe run stepped: the ground model of the prepared run (setup/prepared_run.h), its
// static state, its stable step, the time stepping of every load case together with their
// receivers, shared among the processes.
#include <vector>

#include "operator/viscoelastic_damping.h"
#include "output/receivers.h"
#include "setup/prepared_run.h"
#include "simulation/simulation_options.h"

namespace soil {

struct SimulationSummary {
  long steps = 0;
  double time_step = 0, stable_time_step = 0, seconds_setup = 0, seconds_stepping = 0;
  int dofs = 0, static_iterations = 0, processes = 1;
  ViscoelasticDamping damping;  // as fitted to the site (inactive: undamped)
  double absorbing_layer = 0;   // the border's perfectly matched layer [m] (0: none)
  // Local time stepping (stepping/time_levels.h): substeps per step of time_step (1: none),
  // the elements that set them, those evaluated at each substep.
  int substeps = 1, fine_elements = 0, substepped_elements = 0, elements = 0;
  // Stepped implicitly (stepping/implicit_elements.h), and their system's unknowns.
  int implicit_elements = 0, implicit_unknowns = 0;
};

// Steps the prepared run's load cases together and returns their receivers, one per case
// (write them with write_receiver_files, output/receiver_files.h).
std::vector<Receivers> simulate(const PreparedRun& prepared, const SimulationOptions& options,
                                SimulationSummary* summary = nullptr);

double peak_memory_mb();  // of this process so far

}  // namespace soil
