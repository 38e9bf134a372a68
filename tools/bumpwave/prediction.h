#pragma once
// One prediction, vehicle to ground, in stages: the vehicle solver over the road (its tyre
// loads, axle loads and their plots), soilfe under those loads, then the plots and the report.
// A whole prediction is staged beside OUT and swapped in when complete (io/staged_folder.h):
// interrupted or failed, it leaves the earlier OUT as it was.
#include <filesystem>
#include <string>
#include <vector>

#include "check.h"
#include "processes.h"
#include "programs.h"

namespace bumpwave::driver {

// Runs the checked prediction's --stage: all (staged, then swapped in), vehicle, soil or
// report (each on OUT as it stands), check (nothing) or soil-run (prints the run file).
void predict(const Prediction& p, const Programs& programs);

// The stages' commands on the folder `out`; `log` empty: their output to the terminal, else
// appended to that file (the study's per-scenario logs).
std::vector<Command> vehicle_stage(const Prediction& p, const Programs& programs,
                                   const std::filesystem::path& out, const std::string& log = {});
std::vector<Command> report_stage(const Prediction& p, const Programs& programs,
                                  const std::filesystem::path& out, const std::string& log = {});

}  // namespace bumpwave::driver
