# Vehicle solvers, each from its model file alone (the force elements and tyres it declares).
bumpwave_add_vehicle(NAME quarter_car MODEL quarter_car)
bumpwave_add_vehicle(NAME fl6 MODEL fl6_planar)
bumpwave_add_vehicle(NAME truck3d MODEL truck3d)
bumpwave_add_vehicle(NAME tandem_truck MODEL tandem_truck)
bumpwave_add_vehicle(NAME city_bus MODEL city_bus)
bumpwave_add_vehicle(NAME passenger_car MODEL passenger_car)
