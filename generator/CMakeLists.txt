# mbsgen, the symbolic generator. The only part of Bumpwave that links GiNaC and CLN.
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)

add_library(mbsgen_core STATIC
  body_statements.cpp
  cpp_emitter.cpp
  element_statements.cpp
  element_validation.cpp
  element_values.cpp
  expression_graph.cpp
  expression_syntax.cpp
  kinematics_derivation.cpp
  line_cursor.cpp
  model_parser.cpp
  model_validation.cpp
  output_files.cpp
  parameter_statements.cpp
  reserved_names.cpp
  straight_line_code.cpp
  symbolic_model.cpp)
target_include_directories(mbsgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mbsgen_core PUBLIC PkgConfig::GINAC fmt::fmt)
bumpwave_warnings(mbsgen_core)

add_executable(mbsgen main.cpp)
target_link_libraries(mbsgen PRIVATE mbsgen_core CLI11::CLI11)
bumpwave_warnings(mbsgen)
bumpwave_install_program(mbsgen)
