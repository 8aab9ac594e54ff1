# -DROTORBEAM_FUZZ=ON: the libFuzzer targets of fuzz/ (clang only). Every target gets
# libFuzzer's coverage instrumentation, so that the fuzzer sees the branches of the reader and
# the model builder; combine with -DROTORBEAM_SANITIZE=ON to catch memory errors and undefined
# behaviour, not only crashes. Default OFF: the GCC build is unaffected.
option(ROTORBEAM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(ROTORBEAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROTORBEAM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
