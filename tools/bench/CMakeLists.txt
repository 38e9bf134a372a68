# Benchmarks: built with the project, run by tools/bench/run (never by the tests).
add_executable(bench_residual_speed residual_speed.cpp)
target_link_libraries(bench_residual_speed PRIVATE vehicle_fl6)
bumpwave_warnings(bench_residual_speed)

add_executable(bench_stream_triad stream_triad.cpp)
bumpwave_warnings(bench_stream_triad)

find_package(OpenMP REQUIRED)
add_executable(bench_spectral_kernel spectral_kernel.cpp)
target_link_libraries(bench_spectral_kernel PRIVATE soil_simulation OpenMP::OpenMP_CXX)
bumpwave_warnings(bench_spectral_kernel)

# soilfe on a layered site against the layered half-space reference of the tests (a
# measurement, not in tools/bench/run).
add_executable(bench_layered_site layered_site.cpp
  ${PROJECT_SOURCE_DIR}/tests/soil/layered_halfspace.cpp)
target_include_directories(bench_layered_site PRIVATE ${PROJECT_SOURCE_DIR}/tests/soil)
target_link_libraries(bench_layered_site PRIVATE soil_simulation)
bumpwave_warnings(bench_layered_site)
