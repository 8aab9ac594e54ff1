# Independent references (analytic formulas, published tables) and the tests that compare.
add_library(rotorbeam_reference reference/propeller_moment.cc reference/uh60a.cc
            reference/ground_resonance.cc)
target_include_directories(rotorbeam_reference PUBLIC ${PROJECT_SOURCE_DIR}/validation)
target_link_libraries(rotorbeam_reference PUBLIC rotorbeam_mbs)
rotorbeam_warnings(rotorbeam_reference)

# The tests, and the report that regenerates the verification table.
if(ROTORBEAM_TESTS)
  rotorbeam_test(validation_test
    SOURCES propeller_moment_test.cc cantilever_test.cc campbell_test.cc bent_axis_test.cc
            articulated_blade_test.cc simulation_test.cc structural_damping_test.cc
            equilibrium_test.cc pitch_link_test.cc hub_support_test.cc ground_resonance_test.cc
    LIBS rotorbeam_reference rotorbeam_report)

  # The UH-60A case against the fan plot, its mesh convergence and surrogate sensitivity.
  rotorbeam_test(uh60a_test SOURCES uh60a_test.cc
    LIBS rotorbeam_reference rotorbeam_analysis rotorbeam_io)

  add_test(NAME cli COMMAND bash ${PROJECT_SOURCE_DIR}/validation/cli_test.sh
                           $<TARGET_FILE:rotorbeam> ${PROJECT_SOURCE_DIR})
  # `sweep` and `campbell --reference` through the binary (Debian's python3 with matplotlib).
  add_test(NAME sweep_cli COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/sweep_cli_test.py
                                 $<TARGET_FILE:rotorbeam> ${PROJECT_SOURCE_DIR})

  add_executable(verification_report verification_report.cc)
  target_include_directories(verification_report PRIVATE ${PROJECT_SOURCE_DIR}/validation)
  target_link_libraries(verification_report PRIVATE rotorbeam_reference rotorbeam_analysis
                        rotorbeam_io ${ROTORBEAM_FMT})
  target_compile_definitions(verification_report PRIVATE
                             ROTORBEAM_BUILT_FROM="${PROJECT_SOURCE_DIR}")
  rotorbeam_warnings(verification_report)
  add_test(NAME verification_table
           COMMAND verification_report --check ${PROJECT_SOURCE_DIR}/docs/verification.md)
  set_tests_properties(verification_table PROPERTIES
                       ENVIRONMENT "ROTORBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
