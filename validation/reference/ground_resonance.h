#pragma once
// The classical ground-resonance model (Coleman and Feingold, NACA Report 1351, 1958; Johnson,
// Rotorcraft Aeromechanics, 2013, ch. 16), derived here independently of rotorbeam: N rigid
// blades on lag hinges at radius e, each with a spring k_z and a damper c_z, on a hub that
// translates in the rotor plane on springs and dampers (x, y), the rotor at constant speed
// Omega. Blade b at azimuth psi_b = psi + 2 pi b / N lags by zeta_b (aft); its point at
// distance rho from the hinge is at
//
//   p = X + e u(psi_b) + rho u(psi_b - zeta_b),  u(a) = (cos a, sin a), X = (x, y),
//
// and with m_b = int m, S = int m rho, I = int m rho^2 over the blade, Lagrange's equations
// linearized about zeta = 0, X = 0 are (u_perp(a) = (-sin a, cos a)):
//
//   blade b:  I zeta_b'' + c_z zeta_b' + (k_z + e S Omega^2) zeta_b - S X'' . u_perp(psi_b) = 0
//   hub:      (M_s + N m_b) X'' + C X' + K X
//             + S sum_b [ (Omega^2 zeta_b - zeta_b'') u_perp(psi_b) + 2 Omega zeta_b' u(psi_b) ] = 0
//
// (the kinetic energy T_b = 1/2 m_b |X'|^2 + 1/2 I (Omega - zeta')^2 + m_b e Omega X'.u_perp(psi)
// + S (Omega - zeta') X'.u_perp(psi - zeta) + e Omega S (Omega - zeta') cos(zeta) + const; the
// blade's equation keeps e S Omega^2 sin(zeta) and -S X''.u_perp(psi - zeta); the hub's the
// time derivative of its momentum). These are periodic in psi; their matrices at one hub angle,
// in the coordinates (zeta_1, ..., zeta_N, x, y).

#include <Eigen/Core>

namespace rotorbeam {

struct GroundResonanceRotor {
  int blades = 4;
  double e = 0;          ///< [m] lag hinge radius
  double m_b = 0;        ///< [kg] blade mass
  double S = 0;          ///< [kg m] first moment about the hinge
  double I = 0;          ///< [kg m^2] moment of inertia about the hinge
  double k_zeta = 0;     ///< [N m/rad]
  double c_zeta = 0;     ///< [N m s/rad]
  double M_s = 0;        ///< [kg] the support's mass in x and y (the rotor's excluded)
  double k_x = 0, k_y = 0, c_x = 0, c_y = 0;
};

struct GroundResonanceMatrices {
  Eigen::MatrixXd M, D, K;
};
/// The linearized equations above at hub angle psi and speed omega.
GroundResonanceMatrices GroundResonanceEquations(const GroundResonanceRotor& r, double psi,
                                                 double omega);

}  // namespace rotorbeam
