# Google Benchmark programs (not registered as tests; run by hand, see bench/README.md).
add_executable(rotorbeam_bench bench_main.cc)
target_include_directories(rotorbeam_bench PRIVATE ${PROJECT_SOURCE_DIR}/validation)
target_link_libraries(rotorbeam_bench PRIVATE rotorbeam_analysis benchmark::benchmark)
rotorbeam_warnings(rotorbeam_bench)
