bumpwave_soil_room(stepping SOURCES explicit_stepper.cpp ground_model.cpp implicit_elements.cpp layer_growth_watch.cpp local_time_stepper.cpp stable_time_step.cpp static_solve.cpp time_levels.cpp DEPENDS soil_operator soil_boundary soil_mesh)
target_link_libraries(soil_stepping PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(soil_stepping PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(soil_stepping PRIVATE ${CHOLMOD_LIBRARY})
