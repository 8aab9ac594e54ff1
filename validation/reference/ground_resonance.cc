#include "reference/ground_resonance.h"

#include <cmath>
#include <numbers>

namespace rotorbeam {

GroundResonanceMatrices GroundResonanceEquations(const GroundResonanceRotor& r, double psi,
                                                 double omega) {
  const int N = r.blades, x = N, y = N + 1;
  GroundResonanceMatrices g;
  g.M = Eigen::MatrixXd::Zero(N + 2, N + 2);
  g.D = g.M;
  g.K = g.M;
  g.M(x, x) = g.M(y, y) = r.M_s + N * r.m_b;
  g.D(x, x) = r.c_x;
  g.D(y, y) = r.c_y;
  g.K(x, x) = r.k_x;
  g.K(y, y) = r.k_y;
  for (int b = 0; b < N; ++b) {
    const double a = psi + 2 * std::numbers::pi * b / N, s = std::sin(a), c = std::cos(a);
    // blade b: - S X''.u_perp = S (x'' sin - y'' cos)
    g.M(b, b) = r.I;
    g.D(b, b) = r.c_zeta;
    g.K(b, b) = r.k_zeta + r.e * r.S * omega * omega;
    g.M(b, x) = r.S * s;
    g.M(b, y) = -r.S * c;
    // hub: S [(Omega^2 zeta - zeta'') u_perp + 2 Omega zeta' u]
    g.M(x, b) = r.S * s;
    g.M(y, b) = -r.S * c;
    g.K(x, b) = -r.S * omega * omega * s;
    g.K(y, b) = r.S * omega * omega * c;
    g.D(x, b) = 2 * omega * r.S * c;
    g.D(y, b) = 2 * omega * r.S * s;
  }
  return g;
}

}  // namespace rotorbeam
