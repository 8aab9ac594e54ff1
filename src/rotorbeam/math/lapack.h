#pragma once
// LAPACK's banded LU, dgbtrf and dgbtrs (column-major band storage with kl extra rows for the
// fill-in, as LAPACK documents it), from the liblapack.so.3 that the machine selects (Debian's
// alternatives: the reference LAPACK, OpenBLAS, BLIS...), loaded on the first call. A process
// that never factorizes a band (`--help`, `check`, an import) does not pay for loading it:
// OpenBLAS is a 30 MB library whose initialisation starts its threads, several milliseconds.
// A LAPACK that cannot be loaded throws std::runtime_error naming the library and the package.

namespace rotorbeam {

/// LU of the n x n band matrix in ab (leading dimension ldab >= 2 kl + ku + 1), in place, with
/// its row interchanges in ipiv[n]. Returns LAPACK's info: 0, or i > 0 where U(i, i) is zero.
int BandLuFactor(int n, int kl, int ku, double* ab, int ldab, int* ipiv);

/// Solves A X = B for nrhs columns of b (leading dimension ldb) with BandLuFactor's factors.
/// Returns LAPACK's info (0 on success).
int BandLuSolve(int n, int kl, int ku, int nrhs, const double* ab, int ldab, const int* ipiv,
                double* b, int ldb);

}  // namespace rotorbeam
