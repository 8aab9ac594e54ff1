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
if(ROTORBEAM_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ROTORBEAM_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
