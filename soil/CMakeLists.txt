# soilfe, the soil step: a separate executable that reads a run file and a vehicle's load
# file. So far: input, checks and the resolution report; the solver is under construction.
find_package(nlohmann_json 3 REQUIRED)

add_library(soil_core STATIC
  hex8_element.cpp
  load_history.cpp
  rayleigh_damping.cpp
  resolution.cpp
  run_description.cpp
  soil_profile.cpp
  surface_load.cpp)
target_include_directories(soil_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soil_core PUBLIC fmt::fmt Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
bumpwave_warnings(soil_core)

add_executable(soilfe main.cpp)
target_link_libraries(soilfe PRIVATE soil_core CLI11::CLI11)
bumpwave_warnings(soilfe)
