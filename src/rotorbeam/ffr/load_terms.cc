#include "rotorbeam/ffr/load_terms.h"

#include <unsupported/Eigen/AutoDiff>

#include "rotorbeam/ffr/point_loads.h"

namespace rotorbeam {
namespace {

// The section's loads (point_loads.h) as the 6-vector (force, moment) that S^T projects: the
// inertial moment for the complemented S only (S^T = S_tra^T + S_rot^T u_A~, since
// u_A~^T = -u_A~); the gravity moment always.
template <typename T>
Eigen::Matrix<T, 6, 1> PointLoads(const SectionPoint& p, const Vec3<T>& u_m, const Vec3<T>& theta,
                                  const Vec3<T>& du_m, const Vec3<T>& omega_flex,
                                  const FrameMotion& m, ShapeFunctions sf) {
  const FrameMotionT<T> mt{m.a.cast<T>(), m.omega.cast<T>(), m.alpha.cast<T>(), m.g.cast<T>()};
  const SectionLoads<T> l = CalcSectionLoads<T>(p, u_m, theta, du_m, omega_flex, mt);
  Eigen::Matrix<T, 6, 1> out;
  out.template head<3>() = l.force;
  out.template tail<3>() = l.moment_gravity;
  if (sf == ShapeFunctions::complemented) out.template tail<3>() += l.moment_inertial;
  return out;
}

template <typename F>
void ForEachMassPoint(const BeamElement& el, F&& f) {
  for (const SectionPoint& p : el.points) f(p, p.weight);
  for (const SectionPoint& p : el.lumped) f(p, 1.0);
}

}  // namespace

Vector16d CalcBodyLoads(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                        const FrameMotion& m, ShapeFunctions sf) {
  Vector16d Q = Vector16d::Zero();
  ForEachMassPoint(el, [&](const SectionPoint& p, double w) {
    const Eigen::Matrix<double, 6, 1> r = p.S * q, v = p.S * qd;
    Q += w * (p.S.transpose() * PointLoads<double>(p, Eigen::Vector3d(p.X + r.head<3>()),
                                                   Eigen::Vector3d(r.tail<3>()),
                                                   Eigen::Vector3d(v.head<3>()),
                                                   Eigen::Vector3d(v.tail<3>()), m, sf));
  });
  return Q;
}

// Each point's loads depend on q and qd only through S q and S qd (6 each): differentiate in
// those 12 and chain with S.
void CalcBodyLoadsAndJacobians(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                               const FrameMotion& m, ShapeFunctions sf, Vector16d* Q,
                               Matrix16d* dQ_dq, Matrix16d* dQ_dqd) {
  using Deriv = Eigen::Matrix<double, 12, 1>;
  using AD = Eigen::AutoDiffScalar<Deriv>;
  Q->setZero();
  dQ_dq->setZero();
  dQ_dqd->setZero();
  ForEachMassPoint(el, [&](const SectionPoint& p, double w) {
    const Eigen::Matrix<double, 6, 1> r = p.S * q, v = p.S * qd;
    Vec3<AD> u_m, theta, du, wf;
    for (int i = 0; i < 3; ++i) {
      u_m(i) = AD(p.X(i) + r(i), 12, i);
      theta(i) = AD(r(3 + i), 12, 3 + i);
      du(i) = AD(v(i), 12, 6 + i);
      wf(i) = AD(v(3 + i), 12, 9 + i);
    }
    const Eigen::Matrix<AD, 6, 1> g = PointLoads<AD>(p, u_m, theta, du, wf, m, sf);
    Eigen::Matrix<double, 6, 1> gv;
    Eigen::Matrix<double, 6, 12> dg;
    for (int i = 0; i < 6; ++i) {
      gv(i) = g(i).value();
      dg.row(i) = g(i).derivatives().transpose();
    }
    *Q += w * (p.S.transpose() * gv);
    *dQ_dq += w * (p.S.transpose() * dg.leftCols<6>() * p.S);
    *dQ_dqd += w * (p.S.transpose() * dg.rightCols<6>() * p.S);
  });
}

Vector16d CalcPointLoad(const BeamElement& el, double x, const Eigen::Vector3d& F,
                        const Eigen::Vector3d& M) {
  const ShapeMatrix S = ShapeFunctionsAt(el, x);
  return S.topRows<3>().transpose() * F + S.bottomRows<3>().transpose() * M;  // eq. (16)
}

}  // namespace rotorbeam
