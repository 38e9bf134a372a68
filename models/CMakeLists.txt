# Vehicle solvers, each from its model file alone (the force elements and tyres it declares).
bumpwave_add_vehicle(NAME quarter_car MODEL quarter_car)
bumpwave_add_vehicle(NAME fl6 MODEL fl6_planar)
bumpwave_add_vehicle(NAME truck3d MODEL truck3d)
