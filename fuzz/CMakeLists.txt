# The case reader on arbitrary input (fuzz/README.md). In every build: the replay of
# the fuzz corpora and the size-limit tests. With -DROTORBEAM_FUZZ=ON (clang, see
# cmake/fuzzing.cmake): the libFuzzer target.
rotorbeam_test(fuzz_test SOURCES replay_test.cc limits_test.cc LIBS rotorbeam_io)

if(ROTORBEAM_FUZZ)
  add_executable(case_reader_fuzz case_reader_fuzz.cc)
  target_link_libraries(case_reader_fuzz PRIVATE rotorbeam_io)
  target_link_options(case_reader_fuzz PRIVATE -fsanitize=fuzzer)
  rotorbeam_warnings(case_reader_fuzz)
endif()
