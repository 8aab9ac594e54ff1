# Code for the building machine's processor (-march=native: AVX2 and FMA where it has them).
# Eigen's fixed-size products in the element and inertia terms, the Arnoldi process's vector
# operations and the Schur form then run on four doubles at once instead of two: the
# 40-speed Campbell sweep of docs/performance.md takes a third less time. AVX-512 is left
# out: Eigen 3.4's 512-bit complex kernels draw false -Wmaybe-uninitialized reports from
# GCC 12, and valgrind (the profiles in docs/performance.md) cannot run it. Off for binaries
# that must run on other processors (packages, a cluster's mixed nodes).
option(ROTORBEAM_NATIVE "compile for the building machine's processor (-march=native)" ON)
if(ROTORBEAM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native -mno-avx512f" ROTORBEAM_HAS_MARCH_NATIVE)
  if(ROTORBEAM_HAS_MARCH_NATIVE)
    add_compile_options(-march=native -mno-avx512f)
  endif()
endif()
