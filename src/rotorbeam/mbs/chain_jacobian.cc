#include "rotorbeam/mbs/chain_jacobian.h"

#include <unsupported/Eigen/AutoDiff>

namespace rotorbeam {
namespace {

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

Eigen::Vector3d Tangent(const Vec3<Dual>& v) {
  return {v(0).derivatives()(0), v(1).derivatives()(0), v(2).derivatives()(0)};
}

FrameJacobian ValuesOf(const ChainFrame<double>& f, int columns) {
  FrameJacobian out;
  out.m = {f.a, f.omega, f.alpha, f.g};
  out.dm = Eigen::Matrix<double, 12, Eigen::Dynamic>::Zero(12, columns);
  out.t = f.t;
  out.n = f.n;
  out.dt.assign(f.t.size(), Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, columns));
  out.dn = out.dt;
  return out;
}

// Column k of the derivatives from a pass seeded in direction k.
void SetColumn(const ChainFrame<Dual>& f, int k, FrameJacobian* out) {
  out->dm.block<3, 1>(0, k) = Tangent(f.a);
  out->dm.block<3, 1>(3, k) = Tangent(f.omega);
  out->dm.block<3, 1>(6, k) = Tangent(f.alpha);
  out->dm.block<3, 1>(9, k) = Tangent(f.g);
  for (size_t j = 0; j < f.t.size(); ++j) {
    out->dt[j].col(k) = Tangent(f.t[j]);
    out->dn[j].col(k) = Tangent(f.n[j]);
  }
}

}  // namespace

ChainJacobian EvaluateChainJacobian(const RootChain& chain, const HubMotion& hub,
                                    const std::vector<double>& beta,
                                    const std::vector<double>& beta_d,
                                    const std::vector<double>& beta_dd, bool derivatives) {
  const int nj = static_cast<int>(beta.size()), columns = derivatives ? 3 * nj : 0;
  const ChainState<double> values = EvaluateChain<double>(chain, hub, beta, beta_d, beta_dd);
  ChainJacobian out;
  out.ffr = ValuesOf(values.ffr, columns);
  for (const ChainFrame<double>& b : values.bodies) out.bodies.push_back(ValuesOf(b, columns));
  for (int k = 0; k < columns; ++k) {
    std::vector<Dual> b(beta.begin(), beta.end()), bd(beta_d.begin(), beta_d.end()),
        bdd(beta_dd.begin(), beta_dd.end());
    std::vector<Dual>* seeded[] = {&b, &bd, &bdd};
    (*seeded[k / nj])[k % nj].derivatives()(0) = 1.0;
    const ChainState<Dual> pass = EvaluateChain<Dual>(chain, hub, b, bd, bdd);
    SetColumn(pass.ffr, k, &out.ffr);
    for (size_t i = 0; i < pass.bodies.size(); ++i) SetColumn(pass.bodies[i], k, &out.bodies[i]);
  }
  return out;
}

}  // namespace rotorbeam
