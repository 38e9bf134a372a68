bumpwave_soil_room(loads SOURCES load_history.cpp moving_loads.cpp surface_load.cpp test_pulse.cpp
  DEPENDS soil_mesh bumpwave_io)
