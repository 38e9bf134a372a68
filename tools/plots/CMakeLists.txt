# Helpers that turn results into pictures.
add_executable(axle_loads axle_loads.cpp)
target_link_libraries(axle_loads PRIVATE bumpwave_io fmt::fmt)
bumpwave_warnings(axle_loads)
find_package(nlohmann_json 3 REQUIRED)
add_executable(site_section site_section.cpp)
target_link_libraries(site_section PRIVATE bumpwave_io fmt::fmt nlohmann_json::nlohmann_json)
bumpwave_warnings(site_section)
