#pragma once
// Central differences of a residual R(x, x', x'') in one of its three arguments: the
// independent reference the tests hold the assembled Jacobians K, D, M to; and a smooth,
// non-trivial state to take them at.

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace rotorbeam::testing {

/// amplitude sin(0.7 i + phase), i = 0 ... n-1.
inline Eigen::VectorXd Wavy(int n, double amplitude, double phase) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = amplitude * std::sin(0.7 * i + phase);
  return q;
}

/// dR/dx (which = 0), dR/dx' (1) or dR/dx'' (2) at `state` = (x, x', x'') by central
/// differences of step h; `residual(x, x', x'')` returns R.
template <typename Residual>
Eigen::MatrixXd CentralDifferences(const Residual& residual,
                                   const std::array<Eigen::VectorXd, 3>& state, int which,
                                   double h) {
  const Eigen::Index n = state[which].size();
  Eigen::MatrixXd fd;
  for (Eigen::Index j = 0; j < n; ++j) {
    std::array<Eigen::VectorXd, 3> plus = state, minus = state;
    plus[which](j) += h;
    minus[which](j) -= h;
    const Eigen::VectorXd d =
        (residual(plus[0], plus[1], plus[2]) - residual(minus[0], minus[1], minus[2])) / (2 * h);
    if (j == 0) fd.resize(d.size(), n);
    fd.col(j) = d;
  }
  return fd;
}

}  // namespace rotorbeam::testing
