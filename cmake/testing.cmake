# -DROTORBEAM_TESTS=OFF builds the library and the command line alone (what `./dev.sh demo`
# needs): no test programs, no GoogleTest.
option(ROTORBEAM_TESTS "build the tests and register them with CTest" ON)

# rotorbeam_test(NAME SOURCES... LIBS ... [INCLUDES dirs...] [DEFINITIONS defs...]): a
# GoogleTest executable registered with CTest (nothing where ROTORBEAM_TESTS is off). Its
# files are compiled one by one, also in a unity build: each test file keeps its fixtures and
# constants in an anonymous namespace of its own. Every test finds the source tree through
# validation/support/source_dir.h.
include(GoogleTest)
function(rotorbeam_test name)
  if(NOT ROTORBEAM_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;INCLUDES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/validation ${T_INCLUDES})
  target_compile_definitions(${name} PRIVATE ${T_DEFINITIONS}
                             ROTORBEAM_BUILT_FROM="${PROJECT_SOURCE_DIR}")
  rotorbeam_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "ROTORBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
