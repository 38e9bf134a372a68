# Tests by component: tests/<component>/*_test.cpp, one executable per component, every
# Catch2 test case registered with CTest.
include(Catch)

add_library(bumpwave_test_main STATIC test_main.cpp)
target_link_libraries(bumpwave_test_main PUBLIC Catch2::Catch2)

# generator: model-file errors, canonical expressions, the mbsgen command line.
add_executable(generator_tests
  generator/model_errors_test.cpp
  generator/expression_graph_test.cpp
  generator/mbsgen_cli_test.cpp
  generator/parser_fuzz_test.cpp)
target_link_libraries(generator_tests PRIVATE bumpwave_test_main mbsgen_core)
target_compile_definitions(generator_tests PRIVATE
  MBSGEN_EXECUTABLE="$<TARGET_FILE:mbsgen>"
  BUMPWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(generator_tests mbsgen)
bumpwave_warnings(generator_tests)
catch_discover_tests(generator_tests TEST_PREFIX "generator: ")

# kinematics: every generated model against finite differences and closed forms.
set(model_includes "")
set(model_list "")
foreach(model IN LISTS BUMPWAVE_MODELS)
  string(APPEND model_includes "#include \"${model}_model.h\"\n")
  string(APPEND model_list "      &bumpwave::generated::${model}::definition(),\n")
endforeach()
configure_file(kinematics/all_models.h.in ${CMAKE_CURRENT_BINARY_DIR}/all_models.h @ONLY)
add_executable(kinematics_tests
  kinematics/finite_difference_test.cpp
  kinematics/closed_form_test.cpp)
target_include_directories(kinematics_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
foreach(model IN LISTS BUMPWAVE_MODELS)
  target_link_libraries(kinematics_tests PRIVATE model_${model})
endforeach()
target_link_libraries(kinematics_tests PRIVATE bumpwave_test_main)
bumpwave_warnings(kinematics_tests)
catch_discover_tests(kinematics_tests TEST_PREFIX "kinematics: ")

# The committed generated/ must be what the models generate (the review workflow).
foreach(model IN LISTS BUMPWAVE_MODELS)
  add_test(NAME "generated: ${model} is current"
    COMMAND mbsgen ${PROJECT_SOURCE_DIR}/models/${model}.mbs
            --out ${PROJECT_SOURCE_DIR}/generated/${model} --check)
endforeach()

# Every model mbsgen accepts compiles; the reserved names are refused.
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME "generator: an edge-case corpus compiles warning-free; reserved names are refused"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/generator/compile_corpus.sh $<TARGET_FILE:mbsgen>
          ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/runtime ${eigen_include})

# Our sources follow .clang-format (generated code is left as mbsgen writes it).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/generator/*.cpp ${PROJECT_SOURCE_DIR}/generator/*.h
    ${PROJECT_SOURCE_DIR}/runtime/*.cpp ${PROJECT_SOURCE_DIR}/runtime/*.h
    ${PROJECT_SOURCE_DIR}/soil/*.cpp ${PROJECT_SOURCE_DIR}/soil/*.h
    ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h
    ${PROJECT_SOURCE_DIR}/models/*.cpp ${PROJECT_SOURCE_DIR}/tools/*/*.cpp ${PROJECT_SOURCE_DIR}/tools/*/*.h
    ${PROJECT_SOURCE_DIR}/runtime/*/*.cpp ${PROJECT_SOURCE_DIR}/runtime/*/*.h)
  add_test(NAME "format: sources follow .clang-format"
    COMMAND ${CLANG_FORMAT} --dry-run --Werror ${formatted_sources})
endif()

# runtime: integration, statics, modes and vehicles against closed forms and hand models.
add_executable(runtime_tests
  runtime/conservation_test.cpp
  runtime/vehicle_test.cpp
  runtime/bad_input_test.cpp
  runtime/axial_element_test.cpp
  runtime/truck3d_test.cpp
  runtime/fleet_test.cpp
  runtime/atomic_output_test.cpp
  runtime/staged_folder_test.cpp)
target_link_libraries(runtime_tests PRIVATE bumpwave_test_main bumpwave_runtime
  vehicle_quarter_car vehicle_fl6 model_truck3d model_tandem_truck model_city_bus
  model_passenger_car model_pendulum model_spinning_top
  model_double_pendulum)
target_compile_definitions(runtime_tests PRIVATE FL6_SIM="$<TARGET_FILE:fl6-sim>")
add_dependencies(runtime_tests fl6-sim)
bumpwave_warnings(runtime_tests)
catch_discover_tests(runtime_tests TEST_PREFIX "runtime: ")

# tyre: the Fromm tyre and road profiles.
add_executable(tyre_tests tyre/fromm_tyre_test.cpp tyre/road_test.cpp tyre/fl6_bump_test.cpp)
target_link_libraries(tyre_tests PRIVATE bumpwave_test_main bumpwave_runtime vehicle_fl6)
target_compile_definitions(tyre_tests PRIVATE FL6_SIM="$<TARGET_FILE:fl6-sim>")
add_dependencies(tyre_tests fl6-sim)
bumpwave_warnings(tyre_tests)
catch_discover_tests(tyre_tests TEST_PREFIX "tyre: ")

# soil: soilfe's input and the physics it derives.
add_executable(soil_tests soil/soil_input_test.cpp soil/hex8_element_test.cpp
  soil/surface_load_test.cpp soil/ground_model_test.cpp soil/spectra_test.cpp
  soil/border_and_damping_test.cpp soil/lamb_closed_form.cpp soil/infinite_element_test.cpp
  soil/spectral_lamb_test.cpp soil/spectral_elements_test.cpp soil/output_staging_test.cpp
  soil/hanging_nodes_test.cpp soil/layered_halfspace.cpp soil/layered_halfspace_test.cpp
  soil/box_mesh_test.cpp soil/box_domain_test.cpp soil/hysteretic_damping_test.cpp
  soil/local_time_stepping_test.cpp soil/implicit_elements_test.cpp soil/layer_growth_watch_test.cpp soil/transfer_test.cpp
  soil/topography_test.cpp soil/dipping_interface_test.cpp soil/closed_domain_energy_test.cpp
  soil/strip_load_series_test.cpp soil/element_partition_test.cpp)
target_link_libraries(soil_tests PRIVATE bumpwave_test_main soil_transfer)
target_compile_definitions(soil_tests PRIVATE SOILFE="$<TARGET_FILE:soilfe>")
add_dependencies(soil_tests soilfe)
bumpwave_warnings(soil_tests)
catch_discover_tests(soil_tests TEST_PREFIX "soil: ")

# report: vibration guide values.
add_executable(report_tests report/vibration_criteria_test.cpp report/soil_record_test.cpp
  report/population_statistics_test.cpp)
target_link_libraries(report_tests PRIVATE bumpwave_test_main vibration_criteria report_soil_record)
bumpwave_warnings(report_tests)
catch_discover_tests(report_tests TEST_PREFIX "report: ")

# pipeline: tools/predict from the vehicle to the report, on a tiny configuration.
add_test(NAME "pipeline: a tiny prediction writes every output; PPV falls with distance, grows with bump height"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/prediction_pipeline_test.sh ${CMAKE_BINARY_DIR})
add_test(NAME "pipeline: a traffic population follows its shares, reproducibly; its percentiles are its passages'"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/traffic_population_test.sh ${CMAKE_BINARY_DIR})

add_test(NAME "install: a vehicle of one's own builds against the installed toolkit and stands"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/install_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME "tools: --help without side effects, --version on every program"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/help_version_test.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
add_test(NAME "tools: predict and study refuse bad options themselves, before writing anything"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/tool_options_test.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR})
add_test(NAME "runtime: fl6-sim's outputs survive SIGTERM and SIGINT; a killed run's temporaries are swept"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/runtime/vehicle_signal_test.sh ${CMAKE_BINARY_DIR})
add_test(NAME "soil: a corpus of bad run and load files, each refused with its field and nothing written"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/soil/bad_input_corpus.sh ${CMAKE_BINARY_DIR})
add_test(NAME "soil: every run bounded: --check answers, SIGTERM in the set-up, a stalled vehicle run"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/soil/bounded_runs_test.sh ${CMAKE_BINARY_DIR})
add_test(NAME "soil: outputs committed whole through SIGTERM, SIGINT and SIGKILL"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/soil/output_commit_test.sh ${CMAKE_BINARY_DIR})
# soil on two MPI processes: the same receivers as on one.
add_test(NAME "soil: two MPI processes give the receivers of one, bit for bit"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/soil/processes_test.sh ${CMAKE_BINARY_DIR})

# The longest tests first: the scripts' wall seconds here, the discovered tests' in
# test_costs.cmake (after catch_discover_tests' own include files, which define them).
set_tests_properties(
  "pipeline: a tiny prediction writes every output; PPV falls with distance, grows with bump height"
  PROPERTIES COST 202)
set_tests_properties("soil: two MPI processes give the receivers of one, bit for bit" PROPERTIES COST 400)
set_tests_properties(
  "soil: a corpus of bad run and load files, each refused with its field and nothing written"
  PROPERTIES COST 42)
set_tests_properties(
  "pipeline: a traffic population follows its shares, reproducibly; its percentiles are its passages'"
  PROPERTIES COST 18)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)
