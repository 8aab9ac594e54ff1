# Third-party dependencies, all from Debian 12 packages (README, "The two commands").
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spectra REQUIRED)
find_package(Threads REQUIRED)
# SHA-256 of the input files in results (io/provenance.h): Nettle (Debian's nettle-dev), a
# small library that needs no initialisation (OpenSSL's libcrypto takes 1.5 ms to load and
# to set up its providers on the first digest, a fifth of `rotorbeam check`).
find_package(PkgConfig REQUIRED)
pkg_check_modules(nettle REQUIRED IMPORTED_TARGET nettle)
# Start-up: the rotorbeam executable loads no C++ shared library. Loading libstdc++ (its
# relocations and locale set-up) is 2.2 ms of the 3.5 ms that a C++ "hello" takes to run on
# the reference machine, 1.3 ms with it linked in; so the executable takes the C++ runtime
# statically, yaml-cpp and Nettle come from the archives Debian ships (for executables: the
# Python module, a shared object, takes the shared libraries, yaml-cpp's archive not being
# position-independent throughout), and fmt is used header-only (its shared library needs
# libstdc++'s). The executable is linked at a fixed address (-no-pie): a position-independent
# one has 4500 relocations for the loader to apply at start, touching a page each, 0.2 to
# 0.5 ms. The sanitized build keeps the shared libraries (the sanitizers' runtime expects
# them).
option(ROTORBEAM_STATIC_RUNTIME "link yaml-cpp and Nettle statically, fmt header-only, and the \
rotorbeam executable with the static C++ runtime at a fixed address" ON)
if(ROTORBEAM_STATIC_RUNTIME AND NOT ROTORBEAM_SANITIZE)
  find_library(ROTORBEAM_YAML_CPP_ARCHIVE libyaml-cpp.a REQUIRED)
  find_library(ROTORBEAM_NETTLE_ARCHIVE libnettle.a REQUIRED)
  # the archive where the target linked is an executable (a library's link interface is
  # evaluated for the target that links it)
  set(executable "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")
  set(ROTORBEAM_YAML_CPP "$<IF:${executable},${ROTORBEAM_YAML_CPP_ARCHIVE},yaml-cpp>")
  set(ROTORBEAM_NETTLE "$<IF:${executable},${ROTORBEAM_NETTLE_ARCHIVE},PkgConfig::nettle>")
  set(ROTORBEAM_FMT fmt::fmt-header-only)
  add_compile_definitions(FMT_HEADER_ONLY=1)  # every file that includes fmt, tests too
  set(ROTORBEAM_STATIC_CXX_RUNTIME -static-libstdc++ -static-libgcc -no-pie)
else()
  set(ROTORBEAM_YAML_CPP yaml-cpp)
  set(ROTORBEAM_NETTLE PkgConfig::nettle)
  set(ROTORBEAM_FMT fmt::fmt)
  set(ROTORBEAM_STATIC_CXX_RUNTIME)
endif()
if(ROTORBEAM_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ROTORBEAM_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
