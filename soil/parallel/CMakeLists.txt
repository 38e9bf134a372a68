# Several processes or machines: MPI, METIS to share the elements among them.
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
bumpwave_soil_room(parallel SOURCES element_partition.cpp parallel.cpp DEPENDS soil_mesh MPI::MPI_CXX)
target_include_directories(soil_parallel PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(soil_parallel PRIVATE ${METIS_LIBRARY})
