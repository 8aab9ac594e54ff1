#include "rotorbeam/ffr/element_terms.h"

#include "rotorbeam/ffr/point_load_jacobian.h"
#include "rotorbeam/ffr/point_loads.h"

namespace rotorbeam {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Rows6x12 = Eigen::Matrix<double, 6, 12>;

// The section's load derivatives (point_load_jacobian.h: rows force, moment_gravity,
// moment_inertial) as the 6 rows (force, moment) that S^T projects onto the flexible DOFs:
// the inertial moment for the complemented S only (S^T = S_tra^T + S_rot^T u_A~).
Rows6x12 FlexibleRows(const SectionLoadDerivatives& d, bool complemented) {
  Rows6x12 out;
  out << d.topRows<3>(), d.middleRows<3>(3);
  if (complemented) out.bottomRows<3>() += d.bottomRows<3>();
  return out;
}

// ... and as the rigid-body rows (force, moment about the FFR origin): the moment is the
// complete one, u_m~ f added (its part through u_m itself is added by the caller).
Rows6x12 RigidRows(const SectionLoadDerivatives& d, const Eigen::Vector3d& u_m) {
  Rows6x12 out;
  out << d.topRows<3>(),
      d.middleRows<3>(3) + d.bottomRows<3>() + Skew<double>(u_m) * d.topRows<3>();
  return out;
}

// Adds one mass point of weight w (Gauss weight times the element length, or 1 for a point
// mass): eqs. (14), (15) with the alpha term, and the relative-acceleration loads -G S r_I''
// with G the section's mass matrix (eq. 13's integrand).
void AddMassPoint(const SectionPoint& p, double w, const Vector16d& q, const Vector16d& qd,
                  const Vector16d& qdd, const FrameMotion& m, bool complemented,
                  ElementDerivatives derivatives, ElementTerms* t) {
  const Vector6d r = p.S * q, v = p.S * qd, acc = p.S * qdd;
  const Eigen::Vector3d u_m = p.X + r.head<3>(), theta = r.tail<3>(), du = v.head<3>(),
                        wf = v.tail<3>();
  SectionLoadsAndJacobians lj;
  if (derivatives == ElementDerivatives::none) {
    lj.moments = RotateSectionMoments<double>(p, theta);
    lj.loads = CalcSectionLoads<double>(p, lj.moments, u_m, du, wf,
                                        FrameMotionT<double>{m.a, m.omega, m.alpha, m.g});
  } else {
    lj = CalcSectionLoadsAndJacobians(p, u_m, theta, du, wf, m);
  }
  const SectionLoads<double>& sl = lj.loads;
  const Matrix6d G = SectionMass(p, lj.moments);
  const Vector6d rel = -G * acc;  // (force, moment) of the relative acceleration
  const Eigen::Vector3d f = sl.force + rel.head<3>();
  const Eigen::Vector3d mom = sl.moment_gravity + sl.moment_inertial + rel.tail<3>();

  // Fixed-size halves: a comma initializer's runtime-sized blocks draw a false
  // -Warray-bounds from GCC 12 where AVX is on (ROTORBEAM_NATIVE).
  Vector6d flex;
  flex.head<3>() = f;
  flex.tail<3>() = complemented ? mom : Eigen::Vector3d(mom - sl.moment_inertial);
  t->Q.head<3>() += w * f;
  t->Q.segment<3>(3) += w * (mom + u_m.cross(f));
  t->Q.tail<kElementDofs>() += w * (p.S.transpose() * flex);
  if (derivatives == ElementDerivatives::none) return;

  // Products of these small fixed sizes coefficient-wise (lazyProduct): the blocked general
  // product costs several times the arithmetic here.
  const Eigen::Matrix<double, 16, 6> St = w * p.S.transpose();
  const Eigen::Matrix<double, 6, 16> GS = G * p.S;
  t->M.bottomRows<kElementDofs>() += St.lazyProduct(GS);             // eq. (13)

  const Rows6x12 ls = FlexibleRows(lj.d_state, complemented);
  t->dQ_dq.bottomRows<kElementDofs>() += St.lazyProduct(ls.leftCols<6>() * p.S);
  t->dQ_dqd.bottomRows<kElementDofs>() += St.lazyProduct(ls.rightCols<6>() * p.S);
  if (derivatives != ElementDerivatives::state_and_frame) return;

  t->M.topRows<3>() += w * GS.topRows<3>();                            // eq. (11)
  t->M.middleRows<3>(3) +=                                             // eq. (12)
      w * (Skew<double>(u_m) * GS.topRows<3>() + GS.bottomRows<3>());
  Rows6x12 rs = RigidRows(lj.d_state, u_m);
  rs.block<3, 3>(3, 0) -= Skew<double>(f);  // d(u_m x f)/du_m
  t->dQ_dq.topRows<kRigidRows>() += w * rs.leftCols<6>().lazyProduct(p.S);
  t->dQ_dqd.topRows<kRigidRows>() += w * rs.rightCols<6>().lazyProduct(p.S);
  t->dQ_dm.bottomRows<kElementDofs>() += St.lazyProduct(FlexibleRows(lj.d_frame, complemented));
  t->dQ_dm.topRows<kRigidRows>() += w * RigidRows(lj.d_frame, u_m);
}

}  // namespace

ElementTerms CalcElementTerms(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                              const Vector16d& qdd, const FrameMotion& m, ShapeFunctions sf,
                              ElementDerivatives derivatives) {
  const bool complemented = sf == ShapeFunctions::complemented;
  ElementTerms t;
  for (const SectionPoint& p : el.points)
    AddMassPoint(p, p.weight, q, qd, qdd, m, complemented, derivatives, &t);
  for (const SectionPoint& p : el.lumped)
    AddMassPoint(p, 1.0, q, qd, qdd, m, complemented, derivatives, &t);
  return t;
}

}  // namespace rotorbeam
