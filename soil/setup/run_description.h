#pragma once
// A soilfe run, read from a JSON run file (docs/soil-run-format.md). Every problem names the
// file and the offending field, e.g. "run.json: site.layers[1].thickness: must be positive".
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "loads/test_pulse.h"
#include "mesh/hex_mesh.h"
#include "setup/soil_profile.h"

namespace soil {

struct LoadCase {
  std::string name;  // the output subdirectory
  std::string file;
  // Its own window, at most the run's (time.duration): its receivers stop there, as they would
  // in a run of its own (a study's scenarios of several windows on one model).
  std::optional<double> duration;
};

struct RunDescription {
  std::string file;  // where it was read from
  SoilProfile site{{}, {}};
  double domain_radius = 0;
  // A hemisphere of that radius (an O-grid), or a box (a lattice honouring every interface) of
  // half-length, half-width and depth `box_extent` (each the radius unless given).
  DomainShape domain_shape = DomainShape::hemisphere;
  std::array<double, 3> box_extent{};
  // A box's surface cells within this distance of the loads' footprint (and as deep) halved
  // every way (0: none). Default (unset): one element size.
  std::optional<double> near_load_refinement;
  std::optional<std::array<double, 2>> domain_centre;  // default: the middle of the load path
  bool use_symmetry = true;             // the vehicle's centre line y = 0 as a plane of symmetry
  std::optional<double> core_fraction;  // the core box's half-width over R (mesh default)
  // A perfectly matched layer of this thickness [m] in the outer shell,
  // ending on the dashpots (perfectly_matched_layer.h); 0: the dashpots and springs alone.
  // Default (unset): a fraction of the radius (domain_layout.h).
  std::optional<double> absorbing_layer;
  double layer_reflection = 0.01;  // its design reflection (no credit for the dashpots)
  double max_frequency = 0;
  // Spectral elements of this order, 2 to 8 (GLL nodes, matrix-free).
  int order = 4;
  // GLL intervals per shortest wavelength (element size p c_s,min / (n f_max)).
  double points_per_wavelength = 5;
  // Finer cells along the load path: the columns of core cells under the tyres' lateral
  // bands split path_split times across (1: none).
  int path_split = 2;
  // Cells twice as large again below each of these depths [m] (empty: none). Default (unset):
  // below each first interface under which the ground is 2, 4, ... times as fast as the
  // slowest, a wavelength deeper (resolution.h).
  std::optional<std::vector<double>> coarsening_depths;
  // Or, when given: elements per shortest wavelength.
  double elements_per_wavelength = 8;
  bool elements_per_wavelength_given = false;
  std::optional<double> element_size;
  double duration = 0;
  std::optional<double> time_step;
  // site.pavement as given: its layers' count and its strip's width (none: the full width).
  struct Pavement {
    int layers = 0;
    std::optional<double> width;
  };
  std::optional<Pavement> pavement;
  // time.stiff_elements: how elements whose own stable step lies far below the rest's are
  // stepped: implicitly (stepping/implicit_elements.h), by substeps (stepping/time_levels.h)
  // or with one explicit step for all; unset: implicitly where that gains. (time.local_steps
  // true or false, as earlier run files say it: substeps or explicit.)
  enum class StiffElements { implicit, substeps, explicit_step };
  std::optional<StiffElements> stiff_elements;
  // time.implicit_solve: on several processes, the implicit elements' system solved by one of
  // them (its part lighter) or by each alike; unset: whichever the solve's timing says is
  // faster (simulation/run_model.h).
  enum class ImplicitSolve { one_process, every_process };
  std::optional<ImplicitSolve> implicit_solve;
  // Vehicles' load files (resolved against the run file), stepped together on one mesh; a
  // single `load.file` is one case with an empty name (its outputs go straight into DIR).
  std::vector<LoadCase> load_cases;
  std::optional<TestPulse> pulse;                // or a test load
  std::vector<std::array<double, 2>> receivers;  // surface points (x, y)
  std::optional<double> snapshot_interval;       // surface VTU snapshots every so often [s]
  // site.reference_frequency "loads": where the loads' response has its energy.
  bool reference_frequency_from_loads = false;
  // site.damping_band of the hysteretic model [Hz]; unset: the loads' band.
  std::optional<std::array<double, 2>> damping_band;

  // Load case i's window: its own, else the run's.
  double case_duration(std::size_t i) const {
    return i < load_cases.size() && load_cases[i].duration ? *load_cases[i].duration : duration;
  }
};

// Throws std::invalid_argument with "file: field: message".
RunDescription read_run_description(const std::string& path);
RunDescription parse_run_description(const std::string& json_text, const std::string& file);

}  // namespace soil
