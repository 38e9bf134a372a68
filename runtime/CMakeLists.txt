# The runtime: turns generated kinematics into a vehicle solver. model_interface.h is the
# contract that generated code implements; the rest assembles and integrates Eq. (1).
add_library(bumpwave_model_interface INTERFACE)
target_include_directories(bumpwave_model_interface INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/bumpwave>)
set_target_properties(bumpwave_model_interface PROPERTIES EXPORT_NAME model_interface)
target_link_libraries(bumpwave_model_interface INTERFACE Eigen3::Eigen)

add_subdirectory(io)

find_package(SUNDIALS 6 REQUIRED)

add_library(bumpwave_runtime STATIC
  elements/axial_element.cpp
  elements/axial_law.cpp
  elements/fromm_tyre.cpp
  elements/point_contact_tyre.cpp
  contact_load_file.cpp
  declared_vehicle.cpp
  equations_of_motion.cpp
  integrator.cpp
  mass_properties_check.cpp
  modes.cpp
  parameter_overrides.cpp
  road/iso8608_roughness.cpp
  road/lateral_shape.cpp
  road/measured_profile.cpp
  road/profile_shapes.cpp
  road/road_spec.cpp
  run_plan.cpp
  static_preloads.cpp
  statics.cpp
  time_history_file.cpp
  vehicle_model.cpp)
target_include_directories(bumpwave_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/bumpwave>)
set_target_properties(bumpwave_runtime PROPERTIES EXPORT_NAME runtime)
target_link_libraries(bumpwave_runtime
  PUBLIC bumpwave_model_interface bumpwave_io fmt::fmt
  PRIVATE SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
bumpwave_warnings(bumpwave_runtime)

# The vehicle solvers' command line, apart from the runtime so that the library itself does
# not carry CLI11 (tests and tools link the runtime alone).
add_library(bumpwave_vehicle_cli STATIC vehicle_cli.cpp)
target_link_libraries(bumpwave_vehicle_cli PUBLIC bumpwave_runtime PRIVATE CLI11::CLI11)
set_target_properties(bumpwave_vehicle_cli PROPERTIES EXPORT_NAME vehicle_cli)
bumpwave_warnings(bumpwave_vehicle_cli)

# bumpwave_add_vehicle(NAME fl6 MODEL fl6_planar [SOURCES extra_forces.cpp])
# builds <NAME>-sim: the model's generated code with the force elements and tyres it declares,
# against the runtime, with the common command line. SOURCES, when given, replace the
# declared elements: they define bumpwave::vehicles::<MODEL>() themselves.
function(bumpwave_add_vehicle)
  cmake_parse_arguments(V "" "NAME;MODEL" "SOURCES" ${ARGN})
  if(NOT V_SOURCES)
    set(MODEL ${V_MODEL})
    set(V_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/${V_MODEL}_vehicle.cpp)
    configure_file(${PROJECT_SOURCE_DIR}/runtime/declared_vehicle_source.cpp.in ${V_SOURCES} @ONLY)
  endif()
  add_library(vehicle_${V_NAME} STATIC ${V_SOURCES})
  target_link_libraries(vehicle_${V_NAME} PUBLIC bumpwave_runtime model_${V_MODEL})
  bumpwave_warnings(vehicle_${V_NAME})
  add_executable(${V_NAME}-sim ${PROJECT_SOURCE_DIR}/runtime/vehicle_main.cpp)
  target_link_libraries(${V_NAME}-sim PRIVATE vehicle_${V_NAME} bumpwave_vehicle_cli)
  target_compile_definitions(${V_NAME}-sim PRIVATE BUMPWAVE_VEHICLE=${V_MODEL})
  bumpwave_warnings(${V_NAME}-sim)
  bumpwave_install_program(${V_NAME}-sim)
endfunction()

# The installed toolkit (find_package(Bumpwave) then bumpwave_add_vehicle: BumpwaveConfig.cmake.in).
install(TARGETS bumpwave_runtime bumpwave_vehicle_cli bumpwave_model_interface bumpwave_io
  EXPORT BumpwaveTargets
  ARCHIVE DESTINATION lib)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION include/bumpwave
  FILES_MATCHING PATTERN "*.h")
install(FILES vehicle_main.cpp declared_vehicle_source.cpp.in DESTINATION share/bumpwave)
install(EXPORT BumpwaveTargets NAMESPACE Bumpwave:: DESTINATION lib/cmake/Bumpwave)
include(CMakePackageConfigHelpers)
configure_file(BumpwaveConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/BumpwaveConfig.cmake @ONLY)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/BumpwaveConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/BumpwaveConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/BumpwaveConfigVersion.cmake DESTINATION lib/cmake/Bumpwave)
