# Helpers that turn results into pictures.
add_executable(axle_loads axle_loads.cpp)
target_link_libraries(axle_loads PRIVATE soil_spectra bumpwave_csv bumpwave_load_format fmt::fmt)
bumpwave_warnings(axle_loads)
