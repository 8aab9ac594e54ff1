# The built-in demo case is the file cases/propeller_moment.yaml, embedded at build time.
file(READ ${PROJECT_SOURCE_DIR}/cases/propeller_moment.yaml ROTORBEAM_DEMO_CASE)
configure_file(demo_case.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/demo_case.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/cases/propeller_moment.yaml)

add_executable(rotorbeam main.cc commands.cc demo.cc console.cc plotting.cc import_bmodes.cc
  simulate.cc stability.cc sweep.cc reference_points.cc value_range.cc interrupt.cc)
target_include_directories(rotorbeam PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rotorbeam PRIVATE rotorbeam_report rotorbeam_reference CLI11::CLI11 ${ROTORBEAM_FMT})
target_compile_definitions(rotorbeam PRIVATE ROTORBEAM_VERSION="${PROJECT_VERSION}"
                          ROTORBEAM_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
target_link_options(rotorbeam PRIVATE ${ROTORBEAM_STATIC_CXX_RUNTIME})
rotorbeam_warnings(rotorbeam)
set_target_properties(rotorbeam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
