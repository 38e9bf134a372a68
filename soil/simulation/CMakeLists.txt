bumpwave_soil_room(simulation SOURCES case_outputs.cpp run_model.cpp run_record.cpp simulation.cpp
  DEPENDS soil_output soil_stepping soil_parallel soil_setup soil_loads bumpwave_io)
