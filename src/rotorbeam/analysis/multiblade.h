#pragma once
// Multiblade (Coleman) coordinates of a rotor of N identical, equally spaced blades on a hub
// support (Johnson, Rotorcraft Aeromechanics, 2013, ch. 15; Bir, NREL/TP-500-42553, 2008).
// Each blade's coordinates z_b (n per blade, in its rotating frame) are written as
//
//   z_b = q_0 + sum_{m=1}^{M} (q_mc cos(m psi_b) + q_ms sin(m psi_b)) [+ q_d (-1)^b, N even],
//
// psi_b = psi + 2 pi b / N, M = (N - 1) / 2: Z = T(psi) Q with Q = (q_0, q_1c, q_1s, ...,
// q_Mc, q_Ms, [q_d], s), the support's coordinates s (non-rotating) unchanged. With the hub at
// constant speed Omega, Z' = T Q' + Omega T_psi Q and Z'' = T Q'' + 2 Omega T_psi Q' +
// Omega^2 T_psipsi Q, so the linearized rotor M Z'' + D Z' + K Z = 0 becomes
//
//   M_Q = T^-1 M T,  D_Q = T^-1 (2 Omega M T_psi + D T),
//   K_Q = T^-1 (Omega^2 M T_psipsi + Omega D T_psi + K T),
//
// with constant coefficients for N >= 3 identical blades (the support couples with the
// cyclic coordinates of order 1 alone): its eigenvalues are the rotor's in the non-rotating
// frame.

#include <Eigen/Core>

namespace rotorbeam {

/// T(psi) and its first and second derivatives by psi, for N blades of n coordinates each
/// and ns support coordinates (square, N n + ns).
struct MultibladeTransform {
  Eigen::MatrixXd T, T_psi, T_psipsi;
};
MultibladeTransform MakeMultibladeTransform(int blades, int per_blade, int support, double psi);

/// Which multiblade coordinate block m (0 ... N-1) is: its order (0 collective, N/2
/// differential) and whether it is a sine.
struct MultibladeCoordinate {
  int order = 0;
  bool sine = false;
};
MultibladeCoordinate MultibladeCoordinateOf(int blades, int m);

struct MultibladeSystem {
  Eigen::MatrixXd M, D, K;
};
/// The rotor's linearization (dense, in Z at hub angle psi, speed omega) in multiblade
/// coordinates Q.
MultibladeSystem ToMultiblade(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D,
                              const Eigen::MatrixXd& K, int blades, int per_blade, int support,
                              double psi, double omega);

/// The rates w_i = sqrt(K_ii / M_ii) of the coordinates [1/s] (where K_ii <= 0, as a free
/// hinge's at rest, the smallest of the others): the scaling y = (W x, x') of the first-order
/// state that balances it, y' = [0 W; -M^-1 K W^-1  -M^-1 D] y, every entry of the size of
/// the frequencies (the unscaled form has the squares of the highest), so that the
/// eigen-solution's round-off is eps max|lambda| for every eigenvalue.
Eigen::VectorXd CoordinateRates(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K);

/// The eigenvalues of M x'' + D x' + K x = 0 and the coordinates' part x of each eigenvector
/// (dense; M invertible), from the balanced first-order form (CoordinateRates).
struct SecondOrderModes {
  Eigen::VectorXcd lambda;
  Eigen::MatrixXcd shapes;  ///< column k: x of lambda_k
};
SecondOrderModes SolveSecondOrderModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D,
                                       const Eigen::MatrixXd& K);

}  // namespace rotorbeam
