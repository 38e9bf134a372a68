# One folder of committed generated C++ per model in models/. With BUMPWAVE_REGENERATE the
# build rewrites a folder whenever its model file or mbsgen changes (review it as a diff);
# without it, the build fails when a folder is not what its model generates.
set(BUMPWAVE_MODELS
  pendulum double_pendulum spinning_top quarter_car fl6_planar truck3d tandem_truck
  city_bus passenger_car
  pendulum_cart5 pendulum_cart10 pendulum_cart20
  CACHE INTERNAL "Models with generated code")

foreach(model IN LISTS BUMPWAVE_MODELS)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${model})
  set(model_file ${PROJECT_SOURCE_DIR}/models/${model}.mbs)
  set(outputs ${dir}/${model}_model.h ${dir}/${model}_model.cpp)
  if(BUMPWAVE_REGENERATE)
    add_custom_command(OUTPUT ${outputs}
      COMMAND mbsgen ${model_file} --out ${dir}
      DEPENDS mbsgen ${model_file}
      COMMENT "mbsgen: generating ${model}")
  else()
    set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${model}.current)
    add_custom_command(OUTPUT ${stamp}
      COMMAND mbsgen ${model_file} --out ${dir} --check
      COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
      DEPENDS mbsgen ${model_file} ${outputs}
      COMMENT "mbsgen: checking that generated/${model} is current")
    add_custom_target(check_generated_${model} ALL DEPENDS ${stamp})
  endif()
  add_library(model_${model} STATIC ${outputs})
  target_include_directories(model_${model} PUBLIC ${dir})
  target_link_libraries(model_${model} PUBLIC bumpwave_model_interface)
  bumpwave_warnings(model_${model})
endforeach()
