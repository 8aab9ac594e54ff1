# The result writers, above the analyses: JSON (docs/results.md), CSV tables and the
# simulation's streamed time series.
add_library(rotorbeam_report result_json.cc result_tables.cc time_series.cc)
target_include_directories(rotorbeam_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorbeam_report PUBLIC rotorbeam_analysis rotorbeam_io
                      nlohmann_json::nlohmann_json PRIVATE ${ROTORBEAM_FMT})
rotorbeam_warnings(rotorbeam_report)
