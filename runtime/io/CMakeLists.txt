# The I/O every program shares, and nothing of the vehicle's or the ground's models: CSV with
# units in the headers (columns by name), the load file's format, checksums, spectra and
# filters of records, outputs committed whole (files, sets of files, folders merged or swapped
# in) with one signal handler, and JSON objects checked field by field. Included as "io/NAME.h".
find_package(nlohmann_json 3 REQUIRED)

add_library(bumpwave_io STATIC
  atomic_output_file.cpp
  atomic_write.cpp
  csv_file.cpp
  interruption.cpp
  json_object.cpp
  killed_runs.cpp
  output_paths.cpp
  output_staging.cpp
  real_dft.cpp
  spectra.cpp
  staged_folder.cpp)
target_include_directories(bumpwave_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/bumpwave>)
target_link_libraries(bumpwave_io PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
# Eigen's FFT (header only) for the filters: its headers alone, no link dependency to export.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_include_directories(bumpwave_io PRIVATE
  $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
set_target_properties(bumpwave_io PROPERTIES EXPORT_NAME io)
bumpwave_warnings(bumpwave_io)
