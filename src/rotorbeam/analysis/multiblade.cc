#include "rotorbeam/analysis/multiblade.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>

namespace rotorbeam {

MultibladeCoordinate MultibladeCoordinateOf(int blades, int m) {
  if (m == 0) return {0, false};
  if (blades % 2 == 0 && m == blades - 1) return {blades / 2, false};  // differential
  return {(m + 1) / 2, m % 2 == 0};
}

MultibladeTransform MakeMultibladeTransform(int blades, int per_blade, int support, double psi) {
  const int n = blades * per_blade + support;
  MultibladeTransform t;
  t.T = Eigen::MatrixXd::Zero(n, n);
  t.T_psi = t.T;
  t.T_psipsi = t.T;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(per_blade, per_blade);
  for (int b = 0; b < blades; ++b) {
    const double psi_b = psi + 2 * std::numbers::pi * b / blades;
    for (int m = 0; m < blades; ++m) {
      const MultibladeCoordinate c = MultibladeCoordinateOf(blades, m);
      double f = 1, f1 = 0, f2 = 0;  // the coordinate's function of psi_b and its derivatives
      if (c.order > 0 && 2 * c.order == blades) {
        f = b % 2 == 0 ? 1 : -1;  // (-1)^b, independent of psi
      } else if (c.order > 0) {
        const double a = c.order * psi_b, w = c.order;
        f = c.sine ? std::sin(a) : std::cos(a);
        f1 = c.sine ? w * std::cos(a) : -w * std::sin(a);
        f2 = -w * w * f;
      }
      t.T.block(b * per_blade, m * per_blade, per_blade, per_blade) = f * I;
      t.T_psi.block(b * per_blade, m * per_blade, per_blade, per_blade) = f1 * I;
      t.T_psipsi.block(b * per_blade, m * per_blade, per_blade, per_blade) = f2 * I;
    }
  }
  t.T.bottomRightCorner(support, support).setIdentity();
  return t;
}

MultibladeSystem ToMultiblade(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D,
                              const Eigen::MatrixXd& K, int blades, int per_blade, int support,
                              double psi, double omega) {
  const MultibladeTransform t = MakeMultibladeTransform(blades, per_blade, support, psi);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(t.T);
  MultibladeSystem q;
  q.M = lu.solve(M * t.T);
  q.D = lu.solve(2 * omega * M * t.T_psi + D * t.T);
  q.K = lu.solve(omega * omega * M * t.T_psipsi + omega * D * t.T_psi + K * t.T);
  return q;
}

Eigen::VectorXd CoordinateRates(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K) {
  const Eigen::Index n = M.rows();
  Eigen::VectorXd w(n);
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    w(i) = K(i, i) > 0 && M(i, i) > 0 ? std::sqrt(K(i, i) / M(i, i)) : 0.0;
    if (w(i) > 0) smallest = std::min(smallest, w(i));
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (w(i) == 0) w(i) = std::isfinite(smallest) ? smallest : 1.0;
  return w;
}

SecondOrderModes SolveSecondOrderModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D,
                                       const Eigen::MatrixXd& K) {
  const Eigen::Index n = M.rows();
  const Eigen::VectorXd w = CoordinateRates(M, K);
  const Eigen::PartialPivLU<Eigen::MatrixXd> mass(M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n) = w.asDiagonal();
  A.bottomLeftCorner(n, n) = -mass.solve(K) * w.cwiseInverse().asDiagonal();
  A.bottomRightCorner(n, n) = -mass.solve(D);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  SecondOrderModes out;
  out.lambda = es.eigenvalues();
  out.shapes = w.cwiseInverse().asDiagonal() * es.eigenvectors().topRows(n);
  return out;
}

}  // namespace rotorbeam
