bumpwave_soil_room(boundary SOURCES
  far_field_boundary.cpp infinite_element.cpp perfectly_matched_layer.cpp
  DEPENDS soil_setup soil_mesh)
