# The runtime: what turns generated kinematics into a vehicle solver. For now the interface
# that generated code implements (model_interface.h).
add_library(bumpwave_model_interface INTERFACE)
target_include_directories(bumpwave_model_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bumpwave_model_interface INTERFACE Eigen3::Eigen)
