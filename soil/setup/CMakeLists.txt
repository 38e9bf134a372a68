bumpwave_soil_room(setup SOURCES
  domain_layout.cpp prepared_run.cpp resolution.cpp run_description.cpp run_estimate.cpp
  response_frequency.cpp run_report.cpp soil_profile.cpp
  DEPENDS soil_loads soil_mesh bumpwave_io)
target_link_libraries(soil_setup PRIVATE nlohmann_json::nlohmann_json)
