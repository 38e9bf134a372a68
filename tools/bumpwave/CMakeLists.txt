# bumpwave, the prediction driver: one prediction, its checks, a study, a traffic population,
# the report stage
# (tools/predict and tools/study run it). It reads the plot scripts, the vehicles' list and the
# named sites' scenario files from the source tree.
add_executable(bumpwave
  main.cpp
  check.cpp
  gnuplot_png.cpp
  prediction.cpp
  prediction_options.cpp
  processes.cpp
  programs.cpp
  scenario.cpp
  sites.cpp
  soil_run_file.cpp
  study.cpp
  study_summary.cpp
  traffic.cpp
  traffic_population.cpp
  traffic_summary.cpp
  vehicle_run.cpp)
target_compile_definitions(bumpwave PRIVATE BUMPWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bumpwave PRIVATE soil_setup bumpwave_io vibration_criteria fmt::fmt CLI11::CLI11)
bumpwave_warnings(bumpwave)
bumpwave_install_program(bumpwave)
