cmake_minimum_required(VERSION 3.25)
project(Bumpwave VERSION 0.7.0 LANGUAGES CXX
  DESCRIPTION "Ground-borne vibration from heavy vehicles crossing speed bumps")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Every program answers --version and writes it into its outputs' headers.
add_compile_definitions(BUMPWAVE_VERSION="${PROJECT_VERSION}")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUMPWAVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BUMPWAVE_REGENERATE
  "Regenerate generated/ when a model or mbsgen changes (OFF: only check that it is current)" ON)

if(BUMPWAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Catch2 2 REQUIRED)

# Every target of ours builds warning-free under -Wall -Wextra, generated code included.
function(bumpwave_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

# Installs a program and its man page, made from its --help (tools/man/help-to-man).
function(bumpwave_install_program target)
  install(TARGETS ${target} RUNTIME DESTINATION bin)
  install(CODE "execute_process(COMMAND ${PROJECT_SOURCE_DIR}/tools/man/help-to-man
    \"\${CMAKE_INSTALL_PREFIX}/bin/${target}\" ${target}
    \"\${CMAKE_INSTALL_PREFIX}/share/man/man1/${target}.1\" COMMAND_ERROR_IS_FATAL ANY)")
endfunction()

add_subdirectory(generator)
add_subdirectory(runtime)
add_subdirectory(generated)
add_subdirectory(models)
add_subdirectory(soil)

enable_testing()
add_subdirectory(tests)
add_subdirectory(tools/bench)
add_subdirectory(tools/plots)
add_subdirectory(tools/report)
add_subdirectory(tools/bumpwave)
