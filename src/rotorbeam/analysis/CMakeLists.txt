add_library(rotorbeam_analysis blade_assembly.cc rotor_system.cc multiblade.cc modes.cc modal_model.cc lowest_modes.cc floquet.cc stability.cc mode_labels.cc blade_system.cc blade_energy.cc bordered_band_lu.cc campbell.cc equilibrium.cc
  equilibrium_summary.cc simulation.cc sweep.cc mode_tracking.cc numerical_health.cc available_cores.cc worker_pool.cc)
target_include_directories(rotorbeam_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
# LAPACK's banded LU comes from math/lapack, loaded at run time (nothing to link).
target_link_libraries(rotorbeam_analysis PUBLIC rotorbeam_mbs PRIVATE ${ROTORBEAM_FMT} Spectra::Spectra Threads::Threads)
rotorbeam_warnings(rotorbeam_analysis)
# GCC 12 reports a false -Wuse-after-free inside Spectra's UpperHessenbergEigen (inlined
# Eigen temporaries); the code is correct and the warning is only silenced for this file.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  set_source_files_properties(modes.cc PROPERTIES COMPILE_OPTIONS -Wno-use-after-free)
endif()

rotorbeam_test(analysis_test SOURCES test/blade_system_test.cc test/multibody_test.cc
               test/modal_model_test.cc test/bordered_band_lu_test.cc test/rotor_system_test.cc
               test/multiblade_test.cc test/floquet_test.cc test/worker_pool_test.cc
               LIBS rotorbeam_analysis)

# Numerical health checks; they read the example cases, so they link the case reader.
rotorbeam_test(health_test SOURCES test/numerical_health_test.cc
               LIBS rotorbeam_io rotorbeam_analysis)

# The banded LU's tests once more under each LAPACK implementation this machine has (Debian's
# alternatives directories, put first on the library path): the results must not depend on
# it. `LapackIsTheOneNamed` checks that the library loaded is the one named.
if(ROTORBEAM_TESTS)
  set(lib_dir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
  foreach(impl lapack openblas-pthread openblas-openmp openblas-serial blis-pthread)
    if(EXISTS ${lib_dir}/${impl}/liblapack.so.3)
      add_test(NAME lapack_${impl}
               COMMAND analysis_test --gtest_filter=BorderedBandLU.*)
      set_tests_properties(lapack_${impl} PROPERTIES ENVIRONMENT
        "LD_LIBRARY_PATH=${lib_dir}/${impl}:${lib_dir}/blas;ROTORBEAM_EXPECT_LAPACK=${lib_dir}/${impl}/;ROTORBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endif()
  endforeach()
endif()
