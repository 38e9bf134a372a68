# Vehicle solvers: a model file, its generated code, and its force definitions.
bumpwave_add_vehicle(NAME quarter_car MODEL quarter_car SOURCES quarter_car_forces.cpp)
bumpwave_add_vehicle(NAME fl6 MODEL fl6_planar SOURCES fl6_planar_forces.cpp)
