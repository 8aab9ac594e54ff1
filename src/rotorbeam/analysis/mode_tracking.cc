#include "rotorbeam/analysis/mode_tracking.h"

#include <cassert>
#include <complex>
#include <limits>

#include "rotorbeam/math/real_sparse_product.h"

namespace rotorbeam {

Eigen::MatrixXd ModalAssurance(const std::vector<Eigen::VectorXcd>& a,
                               const std::vector<Eigen::VectorXcd>& b,
                               const Eigen::SparseMatrix<double>& M) {
  // Both sets as the columns of one matrix, weighed by M in one product.
  const Eigen::Index na = static_cast<Eigen::Index>(a.size());
  const Eigen::Index nb = static_cast<Eigen::Index>(b.size());
  Eigen::MatrixXcd x(M.rows(), na + nb);
  for (Eigen::Index j = 0; j < na; ++j) x.col(j) = a[j];
  for (Eigen::Index j = 0; j < nb; ++j) x.col(na + j) = b[j];
  const Eigen::MatrixXcd Mx = RealSparseTimes(M, x);
  const Eigen::MatrixXcd ab = x.leftCols(na).adjoint() * Mx.rightCols(nb);
  const Eigen::VectorXd xx = x.conjugate().cwiseProduct(Mx).colwise().sum().cwiseAbs();
  const auto aa = xx.head(na), bb = xx.tail(nb);
  Eigen::MatrixXd mac = Eigen::MatrixXd::Zero(na, nb);
  for (Eigen::Index i = 0; i < na; ++i)
    for (Eigen::Index j = 0; j < nb; ++j)
      if (aa(i) > 0 && bb(j) > 0) mac(i, j) = std::norm(ab(i, j)) / (aa(i) * bb(j));
  return mac;
}

// Kuhn-Munkres with potentials (minimizing cost = -score), O(n^2 m).
std::vector<int> MaximizeAssignment(const Eigen::MatrixXd& score) {
  const int n = static_cast<int>(score.rows()), m = static_cast<int>(score.cols());
  assert(n <= m);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(m + 1, 0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = -score(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col(n, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j] > 0) col[p[j] - 1] = j - 1;
  return col;
}

}  // namespace rotorbeam
