#pragma once
// Floquet analysis of a linear system with coefficients periodic in the hub angle psi = Omega t,
//
//   M(psi) x'' + D(psi) x' + K(psi) x = 0,                                               (1)
//
// (Johnson, Rotorcraft Aeromechanics, 2013, ch. 15; Bir, NREL/TP-500-42553, 2008). In its
// first-order form y' = A(t) y, y = (x, x'), A = [0 I; -M^-1 K  -M^-1 D], the state transition
// over one revolution T = 2 pi / Omega, the monodromy matrix Phi(T), has the eigenvalues
// mu_k (characteristic multipliers); the characteristic exponents
//
//   lambda_k = ln(mu_k) / T + i h_k Omega                                                (2)
//
// are the rates of the solutions y_k(t) = exp(lambda_k t) p_k(t), p_k periodic. Their real
// parts are exact; the frequency is known up to a multiple h_k of Omega, which is taken as the
// harmonic at which the periodic part, seen through an observation matrix (e.g. to multiblade
// coordinates, the non-rotating frame), has the largest content.

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace rotorbeam {

/// A matrix periodic in psi as its Fourier series to harmonic H:
/// A(psi) = C_0 + sum_{h=1}^{H} (C_h cos(h psi) + S_h sin(h psi)).
struct FourierMatrix {
  std::vector<Eigen::MatrixXd> C, S;  ///< C[0 ... H], S[0 ... H] (S[0] zero)
  Eigen::MatrixXd operator()(double psi) const;
};

/// The series through K equally spaced samples A(2 pi k / K), k = 0 ... K-1, to harmonic
/// H < K / 2 (exact where A has no harmonic above H); *beyond (optional) is the size of
/// the content the samples show at harmonics above H, relative to the largest sample: a
/// harmonic the series cannot represent, were it not zero.
FourierMatrix FourierSeries(const std::vector<Eigen::MatrixXd>& samples, int harmonics,
                            double* beyond = nullptr);

/// Eq. (1) with its speed.
struct PeriodicSystem {
  FourierMatrix M, D, K;
  double omega = 0;  ///< [rad/s], > 0
};

struct FloquetExponent {
  std::complex<double> lambda;  ///< eq. (2), the harmonic h included [1/s]
  /// The periodic part's harmonic h in the observed coordinates (its coordinates' part): the
  /// mode's shape at its frequency.
  Eigen::VectorXcd content;
};

/// Not ok, `message` says why, where the monodromy matrix is not finite or breaks Liouville's
/// formula, ln det Phi(T) = int_0^T tr A dt, by more than 1e-6 (1 + |int tr A dt|) (checked
/// where the determinant is resolved: the LU's pivots within 1e10 of each other): stiff modes
/// coupled with the periodic terms, h times their frequency far above 1, spoil the
/// integration.
struct FloquetResult {
  bool ok = false;
  std::string message;
  /// Those of the 2n whose multipliers are resolved: |mu| >= 1e-8 max |mu|. A mode that
  /// decays more over one revolution (Re lambda < -18.4 / T) has a multiplier that the
  /// eigen-solution's round-off (1e-16 max |mu|) blurs; it is left out and counted.
  std::vector<FloquetExponent> exponents;
  int unresolved = 0;
};

/// The exponents from the monodromy matrix of eq. (1) by the sixth-order Magnus integrator (three Gauss points
/// and three commutators per step, Blanes, Casas and Ros 2000; the step's exponential exact
/// for constant coefficients) in the balanced state (CoordinateRates), over `steps` equal
/// steps; the exponents' harmonics from the periodic parts p_k sampled at the steps and seen
/// through observe(psi) (n x n), the harmonic with the largest sum_i w_i |c_h,i|^2 of the
/// discrete Fourier coefficients c_h, searched over g - steps/2 < h < g + steps/2 about the
/// estimate g from the observed rate q' / q of the solution at t = 0 (a solution that is one
/// harmonic in the observed coordinates has q' = (ln(mu) / T + i g Omega) q). Where
/// multipliers are equal (to 1e-8 relative), the basis of their solutions is chosen so that
/// each is concentrated in one harmonic (floquet.cc).
FloquetResult SolveFloquet(const PeriodicSystem& system, int steps,
                           const std::function<Eigen::MatrixXd(double)>& observe,
                           const Eigen::VectorXd& weights);

}  // namespace rotorbeam
