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
