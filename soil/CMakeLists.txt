# soilfe, the soil step: a separate executable that reads a run file and a vehicle's load
# file, builds the hemisphere of finite elements, steps it in time and writes the receivers.
find_package(nlohmann_json 3 REQUIRED)
# The spectral kernel shares its element batches and nodes among the cores (OpenMP).
find_package(OpenMP REQUIRED)
# Several processes or machines: MPI, METIS to share the elements among them.
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

# SuiteSparse 5 in Debian 12 ships neither CMake nor pkg-config files for CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

# Spectra and frequency-domain filters of a record: soilfe's receivers and the report's
# vibration dose share them, without the rest of the soil model.
add_library(soil_spectra STATIC spectra.cpp)
target_include_directories(soil_spectra PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bumpwave_warnings(soil_spectra)

add_library(soil_core STATIC
  atomic_write.cpp
  coarse_stiffness.cpp
  domain_layout.cpp
  elastic_operator.cpp
  element_partition.cpp
  far_field_boundary.cpp
  gll_basis.cpp
  hanging_nodes.cpp
  hemisphere_mesh.cpp
  hex8_element.cpp
  infinite_element.cpp
  load_history.cpp
  moving_loads.cpp
  parallel.cpp
  perfectly_matched_layer.cpp
  receivers.cpp
  resolution.cpp
  run_description.cpp
  soil_profile.cpp
  output_staging.cpp
  run_estimate.cpp
  soil_simulation.cpp
  spectral_kernel.cpp
  spectral_mesh.cpp
  spectral_model.cpp
  static_preconditioner.cpp
  surface_load.cpp
  surface_snapshots.cpp
  viscoelastic_damping.cpp)
target_include_directories(soil_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soil_core PUBLIC soil_spectra bumpwave_load_format bumpwave_atomic_output bumpwave_csv fmt::fmt Eigen3::Eigen MPI::MPI_CXX PRIVATE OpenMP::OpenMP_CXX
  nlohmann_json::nlohmann_json ${CHOLMOD_LIBRARY} ${METIS_LIBRARY})
target_include_directories(soil_core PRIVATE ${CHOLMOD_INCLUDE_DIR} ${METIS_INCLUDE_DIR})
bumpwave_warnings(soil_core)
# The spectral elements' kernel is compute-bound: the machine's own vector instructions
# (AVX2 / AVX-512, FMA) make it about twice as fast; the binaries are built where they run.
option(BUMPWAVE_NATIVE "Build the soil kernel for this machine's instruction set" ON)
if(BUMPWAVE_NATIVE)
  set_source_files_properties(spectral_kernel.cpp PROPERTIES COMPILE_OPTIONS "-march=native")
endif()

add_executable(soilfe main.cpp)
target_link_libraries(soilfe PRIVATE soil_core CLI11::CLI11 MPI::MPI_CXX OpenMP::OpenMP_CXX)
bumpwave_warnings(soilfe)
bumpwave_install_program(soilfe)
