bumpwave_soil_room(transfer SOURCES road_strip.cpp stored_transfer.cpp strip_load_series.cpp
  transfer_file.cpp transfer_key.cpp transfer_receivers.cpp transfer_run.cpp
  DEPENDS soil_simulation nlohmann_json::nlohmann_json)
