# SuiteSparse 5 in Debian 12 ships neither CMake nor pkg-config files for CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
bumpwave_soil_room(operator SOURCES
  coarse_stiffness.cpp elastic_operator.cpp element_kernel.cpp share_plan.cpp
  element_stiffness.cpp single_threaded_blas.cpp static_preconditioner.cpp
  viscoelastic_damping.cpp hysteretic_damping_fit.cpp
  DEPENDS soil_boundary soil_parallel soil_setup soil_mesh)
target_include_directories(soil_operator PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(soil_operator PRIVATE OpenMP::OpenMP_CXX ${CHOLMOD_LIBRARY})
# The spectral elements' kernel is compute-bound: the machine's own vector instructions
# (AVX2 / AVX-512, FMA) make it about twice as fast; the binaries are built where they run.
option(BUMPWAVE_NATIVE "Build the soil kernel for this machine's instruction set" ON)
if(BUMPWAVE_NATIVE)
  set_source_files_properties(element_kernel.cpp PROPERTIES COMPILE_OPTIONS "-march=native")
endif()
