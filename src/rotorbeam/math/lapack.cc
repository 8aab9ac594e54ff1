#include "rotorbeam/math/lapack.h"

#include <dlfcn.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace rotorbeam {
namespace {

// LAPACK's Fortran entry points: every argument by reference, and after them the hidden
// length of each character argument (gfortran's calling convention, also OpenBLAS' and BLIS').
using Dgbtrf = void (*)(const int* m, const int* n, const int* kl, const int* ku, double* ab,
                        const int* ldab, int* ipiv, int* info);
using Dgbtrs = void (*)(const char* trans, const int* n, const int* kl, const int* ku,
                        const int* nrhs, const double* ab, const int* ldab, const int* ipiv,
                        double* b, const int* ldb, int* info, std::size_t trans_length);

struct Lapack {
  Dgbtrf dgbtrf = nullptr;
  Dgbtrs dgbtrs = nullptr;
};

// Loaded once (a function-local static: thread-safe) and kept for the process's life.
const Lapack& Loaded() {
  static const Lapack lapack = [] {
    constexpr const char* kLibrary = "liblapack.so.3";
    void* handle = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      throw std::runtime_error(std::string("cannot load LAPACK (") + kLibrary +
                               "): " + (why ? why : "unknown reason") +
                               " (Debian: apt-get install liblapack3)");
    }
    Lapack l;
    l.dgbtrf = reinterpret_cast<Dgbtrf>(dlsym(handle, "dgbtrf_"));
    l.dgbtrs = reinterpret_cast<Dgbtrs>(dlsym(handle, "dgbtrs_"));
    if (l.dgbtrf == nullptr || l.dgbtrs == nullptr)
      throw std::runtime_error(std::string(kLibrary) + " has no dgbtrf_ or dgbtrs_");
    return l;
  }();
  return lapack;
}

}  // namespace

int BandLuFactor(int n, int kl, int ku, double* ab, int ldab, int* ipiv) {
  int info = 0;
  Loaded().dgbtrf(&n, &n, &kl, &ku, ab, &ldab, ipiv, &info);
  return info;
}

int BandLuSolve(int n, int kl, int ku, int nrhs, const double* ab, int ldab, const int* ipiv,
                double* b, int ldb) {
  int info = 0;
  const char trans = 'N';
  Loaded().dgbtrs(&trans, &n, &kl, &ku, &nrhs, ab, &ldab, ipiv, b, &ldb, &info, 1);
  return info;
}

}  // namespace rotorbeam
