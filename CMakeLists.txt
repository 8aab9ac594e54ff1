cmake_minimum_required(VERSION 3.25)
project(rotorbeam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The Python package and the benchmarks are left out of the sanitizer and fuzzing builds (an
# instrumented extension cannot load into the uninstrumented interpreter; benchmarks are not
# run there), and all three out of a build of the tool alone (ROTORBEAM_TESTS, testing.cmake).
option(ROTORBEAM_PYTHON_PACKAGE "build the Python package (pybind11)" ON)
option(ROTORBEAM_BENCHMARKS "build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(native_arch)
include(warnings)
include(sanitizers)
include(fuzzing)
include(testing)
include(dependencies)
enable_testing()

# Library modules, one-way dependencies: math -> section -> beam -> ffr -> mbs -> analysis -> io
add_subdirectory(src/rotorbeam/math)
add_subdirectory(src/rotorbeam/section)
add_subdirectory(src/rotorbeam/beam)
add_subdirectory(src/rotorbeam/ffr)
add_subdirectory(src/rotorbeam/mbs)
add_subdirectory(src/rotorbeam/analysis)
add_subdirectory(src/rotorbeam/io)
add_subdirectory(src/rotorbeam/report)
add_subdirectory(app)
if(ROTORBEAM_PYTHON_PACKAGE)
  add_subdirectory(python)
endif()
add_subdirectory(validation)
if(ROTORBEAM_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(NOT ROTORBEAM_TESTS)
  return()
endif()
add_subdirectory(fuzz)

# The longest tests first under `ctest -j`: a fresh build directory has no CTest cost data,
# and without it CTest starts the tests in their order, so that the command-line tests (the
# last defined) and the long simulations ran alone at the end of both passes. COST is the
# order only (their seconds under the sanitizers, Makefile build, -j2 on the loaded machine; the
# Python test, not run there, in Release). CTest reads a directory's include files before its
# subdirectories, so this one belongs to the last directory read, fuzz/, after every test is
# defined.
file(WRITE ${PROJECT_BINARY_DIR}/test_costs.cmake [=[
foreach(cost_test IN ITEMS
    "Simulation.FreeResponseShowsTheFrequenciesOfTheEigenAnalysis 235"
    "sweep_cli 99" "cli 74" "python_package 82"
    "Simulation.EnergyIsConservedOverAThousandPeriodsAtRest 84"
    "Uh60a.TrackedBranchesKeepTheirFrequencyOrderFrom30To100Percent 70"
    "Uh60a.PublishedLagHingeBranchIsOurHingeWithASpringOfAbout6e3 61"
    "Cantilever.FrequenciesConvergeAtTheExpectedOrder 48"
    "Simulation.JacobiIntegralIsConservedOverAThousandPeriodsInRotation 30"
    "RotatingCantilever.FlapFrequenciesMatchThePublishedTable 28"
    "ModalModel.TipHistoryConvergesToTheFullSimulationAsModesGrow 22"
    "Multibody.JacobiansMatchCentralDifferencesWithHingesAndARigidBody 18"
    "Uh60a.LagDamperMovesTheLagHingeModeAsARigidBladeOnItsHinge 17"
    "Uh60a.FanPlotAt100PercentSpeedWithinTheValidationCriteria 16"
    "BladeSystem.TangentStiffnessMatchesCentralDifferencesOfTheResidual 13"
    "bmodes_cli 13")
  string(REPLACE " " ";" cost_test "${cost_test}")
  list(GET cost_test 0 name)
  list(GET cost_test 1 cost)
  set_tests_properties("${name}" PROPERTIES COST ${cost})
endforeach()
]=])
set_property(DIRECTORY fuzz APPEND PROPERTY TEST_INCLUDE_FILES ${PROJECT_BINARY_DIR}/test_costs.cmake)
