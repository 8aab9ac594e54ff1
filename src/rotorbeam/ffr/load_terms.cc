#include "rotorbeam/ffr/load_terms.h"

#include "rotorbeam/ffr/point_load_jacobian.h"
#include "rotorbeam/ffr/point_loads.h"

namespace rotorbeam {
namespace {

// The section's loads (point_loads.h) as the 6-vector (force, moment) that S^T projects: the
// inertial moment for the complemented S only (S^T = S_tra^T + S_rot^T u_A~, since
// u_A~^T = -u_A~); the gravity moment always.
Eigen::Matrix<double, 6, 1> PointLoads(const SectionLoads<double>& l, ShapeFunctions sf) {
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = l.force;
  out.tail<3>() = l.moment_gravity;
  if (sf == ShapeFunctions::complemented) out.tail<3>() += l.moment_inertial;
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
  const FrameMotionT<double> mt{m.a, m.omega, m.alpha, m.g};
  Vector16d Q = Vector16d::Zero();
  ForEachMassPoint(el, [&](const SectionPoint& p, double w) {
    const Eigen::Matrix<double, 6, 1> r = p.S * q, v = p.S * qd;
    const SectionLoads<double> l = CalcSectionLoads<double>(
        p, Eigen::Vector3d(p.X + r.head<3>()), Eigen::Vector3d(r.tail<3>()),
        Eigen::Vector3d(v.head<3>()), Eigen::Vector3d(v.tail<3>()), mt);
    Q += w * (p.S.transpose() * PointLoads(l, sf));
  });
  return Q;
}

// Each point's loads depend on q and qd only through S q and S qd (6 each): their analytic
// derivatives in those 12 (point_load_jacobian.h), chained with S.
void CalcBodyLoadsAndJacobians(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                               const FrameMotion& m, ShapeFunctions sf, Vector16d* Q,
                               Matrix16d* dQ_dq, Matrix16d* dQ_dqd) {
  Q->setZero();
  dQ_dq->setZero();
  dQ_dqd->setZero();
  ForEachMassPoint(el, [&](const SectionPoint& p, double w) {
    const Eigen::Matrix<double, 6, 1> r = p.S * q, v = p.S * qd;
    const SectionLoadsAndJacobians j = CalcSectionLoadsAndJacobians(
        p, Eigen::Vector3d(p.X + r.head<3>()), Eigen::Vector3d(r.tail<3>()),
        Eigen::Vector3d(v.head<3>()), Eigen::Vector3d(v.tail<3>()), m);
    Eigen::Matrix<double, 6, 12> dg;
    dg.topRows<3>() = j.d_state.topRows<3>();
    dg.bottomRows<3>() = j.d_state.middleRows<3>(3);
    if (sf == ShapeFunctions::complemented) dg.bottomRows<3>() += j.d_state.bottomRows<3>();
    *Q += w * (p.S.transpose() * PointLoads(j.loads, sf));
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
