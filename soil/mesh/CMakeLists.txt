bumpwave_soil_room(mesh SOURCES
  box_mesh.cpp gll_basis.cpp hanging_nodes.cpp hemisphere_mesh.cpp hex8_element.cpp hex_mesh.cpp
  lattice_lines.cpp topography.cpp
  nodal_mesh.cpp)
