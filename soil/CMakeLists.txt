# soilfe, the soil step: reads a run file and a vehicle's load file, builds the hemisphere or
# the box of spectral elements, steps it in time and writes the receivers. Each room is a library, each
# depending only on the rooms listed before it (includes are "room/file.h"):
#   mesh       hexahedra (hemisphere or box), GLL nodes, hanging nodes where sizes meet
#   loads      load files, tyre patches on the surface, test pulses
#   setup      the run description, the site, the resolution, the layout, the estimate
#   boundary   infinite elements, dashpots and springs, the perfectly matched layer
#   parallel   processes (MPI) and the elements' partition (METIS)
#   operator   the matrix-free stiffness, damping, the static preconditioner
#   stepping   the ground model, its static solve, stable step and explicit stepper
#   output     receivers and their products, surface snapshots
#   simulation one run from its description to its receivers and record
#   transfer   the ground's transfer functions by reciprocity, their file, load cases from them
# The spectral kernel shares its element batches and nodes among the cores (OpenMP).
find_package(OpenMP REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

# bumpwave_soil_room(NAME SOURCES... [DEPENDS targets...]): the library soil_NAME.
function(bumpwave_soil_room name)
  cmake_parse_arguments(R "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(soil_${name} STATIC ${R_SOURCES})
  target_include_directories(soil_${name} PUBLIC ${PROJECT_SOURCE_DIR}/soil)
  target_link_libraries(soil_${name} PUBLIC ${R_DEPENDS} fmt::fmt Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
  bumpwave_warnings(soil_${name})
endfunction()

add_subdirectory(mesh)
add_subdirectory(loads)
add_subdirectory(setup)
add_subdirectory(boundary)
add_subdirectory(parallel)
add_subdirectory(operator)
add_subdirectory(stepping)
add_subdirectory(output)
add_subdirectory(simulation)
add_subdirectory(transfer)

add_executable(soilfe main.cpp)
target_link_libraries(soilfe PRIVATE soil_transfer CLI11::CLI11 MPI::MPI_CXX OpenMP::OpenMP_CXX)
bumpwave_warnings(soilfe)
bumpwave_install_program(soilfe)
