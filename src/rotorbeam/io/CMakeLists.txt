# The case reader and the other input (section tables, the BModes import), below the model,
# with the files' provenance and the atomic file writer that every output goes through.
add_library(rotorbeam_io case_reader.cc section_csv.cc bmodes_import.cc provenance.cc
            atomic_file.cc)
target_include_directories(rotorbeam_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorbeam_io PUBLIC rotorbeam_mbs nlohmann_json::nlohmann_json
                      PRIVATE ${ROTORBEAM_YAML_CPP} ${ROTORBEAM_FMT} ${ROTORBEAM_NETTLE})
target_compile_definitions(rotorbeam_io PRIVATE ROTORBEAM_VERSION="${PROJECT_VERSION}")
rotorbeam_warnings(rotorbeam_io)

rotorbeam_test(io_test SOURCES test/case_reader_test.cc test/section_csv_test.cc
               test/provenance_test.cc test/case_file_docs_test.cc test/radial_stations_test.cc
               LIBS rotorbeam_io rotorbeam_analysis
               DEFINITIONS ROTORBEAM_TEST_VERSION="${PROJECT_VERSION}")

# BModes import: the library against BModes' own results and the published
# rotating-cantilever table, and the command's exit codes.
rotorbeam_test(bmodes_import_test SOURCES test/bmodes_import_test.cc
               LIBS rotorbeam_io rotorbeam_analysis)
if(ROTORBEAM_TESTS)
  add_test(NAME bmodes_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/bmodes_cli_test.sh
                                   $<TARGET_FILE:rotorbeam> ${CMAKE_CURRENT_SOURCE_DIR}/test)
endif()
