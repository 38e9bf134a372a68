bumpwave_soil_room(mesh SOURCES
  gll_basis.cpp hanging_nodes.cpp hemisphere_mesh.cpp hex8_element.cpp lattice_lines.cpp
  nodal_mesh.cpp)
