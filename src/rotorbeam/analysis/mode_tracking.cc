#include "rotorbeam/analysis/mode_tracking.h"

#include <cassert>
#include <complex>
#include <limits>

#include "rotorbeam/math/real_sparse_product.h"

namespace rotorbeam {

namespace {

// The shapes as columns, and M times them.
struct WeightedShapes {
  Eigen::MatrixXcd x, Mx;
};

WeightedShapes Weigh(const std::vector<Eigen::VectorXcd>& shapes,
                     const Eigen::SparseMatrix<double>& M) {
  WeightedShapes w;
  w.x.resize(M.rows(), static_cast<Eigen::Index>(shapes.size()));
  for (size_t j = 0; j < shapes.size(); ++j) w.x.col(j) = shapes[j];
  w.Mx = RealSparseTimes(M, w.x);
  return w;
}

}  // namespace

Eigen::MatrixXd ModalAssurance(const std::vector<Eigen::VectorXcd>& a,
                               const std::vector<Eigen::VectorXcd>& b,
                               const Eigen::SparseMatrix<double>& M) {
  const WeightedShapes wa = Weigh(a, M), wb = Weigh(b, M);
  const Eigen::MatrixXcd ab = wa.x.adjoint() * wb.Mx;
  const Eigen::VectorXd aa = wa.x.conjugate().cwiseProduct(wa.Mx).colwise().sum().cwiseAbs();
  const Eigen::VectorXd bb = wb.x.conjugate().cwiseProduct(wb.Mx).colwise().sum().cwiseAbs();
  Eigen::MatrixXd mac = Eigen::MatrixXd::Zero(ab.rows(), ab.cols());
  for (Eigen::Index i = 0; i < ab.rows(); ++i)
    for (Eigen::Index j = 0; j < ab.cols(); ++j)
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
