bumpwave_soil_room(output SOURCES receiver_files.cpp receivers.cpp surface_snapshots.cpp DEPENDS
                       soil_loads soil_mesh bumpwave_io)
