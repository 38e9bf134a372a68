# Helpers that turn results into pictures.
add_executable(axle_loads axle_loads.cpp)
target_link_libraries(axle_loads PRIVATE bumpwave_io fmt::fmt)
bumpwave_warnings(axle_loads)
