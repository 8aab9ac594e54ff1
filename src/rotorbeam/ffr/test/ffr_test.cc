// The FFR beam element's terms of eq. (1) (paper eqs. 8-15, CalcElementTerms: the kernel the
// assembly runs) against a direct volume integration: each section is a homogeneous rectangle
// b x h with its centroid off the reference axis, sampled by exact Gauss points, every
// particle moved with the complemented kinematics of eq. (2); their derivatives against
// central differences.

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <vector>

#include "rotorbeam/ffr/element_terms.h"
#include "rotorbeam/ffr/load_terms.h"
#include "rotorbeam/math/rotation.h"

namespace rotorbeam {
namespace {

constexpr double kRho = 800.0, kB = 0.12, kH = 0.03, kXi0 = 0.02, kEta0 = -0.006;

SectionStation Rectangle() {
  SectionStation st;
  const double A = kB * kH;
  st.I00 = kRho * A;
  st.I10 = kRho * A * kXi0;
  st.I01 = kRho * A * kEta0;
  st.I20 = kRho * A * (kB * kB / 12 + kXi0 * kXi0);
  st.I02 = kRho * A * (kH * kH / 12 + kEta0 * kEta0);
  st.I11 = kRho * A * kXi0 * kEta0;
  st.EA = 1e7;
  st.EI_flap = 1e4;
  st.EI_lag = 1e5;
  st.GJ = 1e4;
  return st;
}

BeamElement TwistedElement() {
  const Eigen::Vector3d X_A(0.3, 0.05, 0.0), X_B(1.1, -0.1, 0.08);
  const Eigen::Vector3d d = (X_B - X_A).normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX().cross(d);
  const Eigen::Matrix3d E = RotationFromVector<double>(
      Eigen::Vector3d(axis.normalized() * std::atan2(axis.norm(), d.x())));
  BeamElement el = MakeElement(0, X_A, X_B, E, 0.2, -0.1, [](double) { return Rectangle(); });
  return el;
}

Vector16d State() {
  Vector16d q;
  q << 0.01, -0.02, 0.03, 0.05, -0.04, 0.2, 1e-3, -0.01, 2e-3, 0.02, 0.03, 0.05, -0.06, -0.03,
      0.08, 0.3;
  return q;
}

Vector16d Rate() {
  Vector16d qd;
  qd << 0.3, -0.1, 0.2, 1.0, -0.5, 2.0, 0.01, 0.3, -0.02, 0.5, 0.1, -0.4, 0.3, 0.6, -1.0, 1.5;
  return qd;
}

struct Particle {
  double m;
  Eigen::Vector3d x, v;                        // position, velocity relative to the FFR
  Eigen::Matrix<double, 3, kElementDofs> S, S_tra;  // complemented S of eq. (2), and S_tra
};

std::vector<Particle> Particles(const BeamElement& el, const Vector16d& q, const Vector16d& qd) {
  const double gx[2] = {-0.5 / std::sqrt(3.0), 0.5 / std::sqrt(3.0)};
  std::vector<Particle> ps;
  for (const SectionPoint& p : el.points) {
    const auto S_tra = p.S.topRows<3>();
    const auto S_rot = p.S.bottomRows<3>();
    const Eigen::Matrix3d TT = RotationFromVector<double>(Eigen::Vector3d(S_rot * q)) * p.R0;
    for (double a : gx)
      for (double b : gx) {
        const Eigen::Vector3d u_A = TT * Eigen::Vector3d(0, kXi0 + a * kB, kEta0 + b * kH);
        Particle pt;
        pt.m = kRho * kB * kH / 4 * p.weight;
        pt.x = p.X + S_tra * q + u_A;
        pt.S_tra = S_tra;
        pt.S = S_tra - Skew<double>(u_A) * S_rot;  // eq. (2)
        pt.v = pt.S * qd;
        ps.push_back(pt);
      }
  }
  return ps;
}

Vector16d Acceleration() {
  Vector16d qdd;
  qdd << -2.0, 1.0, 0.5, 3.0, 1.5, -4.0, 0.1, -0.2, 0.05, 2.0, -1.0, 0.7, -0.4, 1.2, 2.5, -3.0;
  return qdd;
}

FrameMotion Motion() {
  FrameMotion m;
  m.a = Eigen::Vector3d(3.0, -1.0, 0.5);
  m.omega = Eigen::Vector3d(0.5, -1.0, 30.0);
  m.alpha = Eigen::Vector3d(2.0, 1.0, -4.0);
  m.g = Eigen::Vector3d(0.0, 1.0, -9.81);
  return m;
}

ElementTerms Terms(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                   const Vector16d& qdd, const FrameMotion& m, ShapeFunctions sf) {
  return CalcElementTerms(el, q, qd, qdd, m, sf, ElementDerivatives::state_and_frame);
}

// Eqs. (8)-(13): the mass rows M are eqs. (11)-(13); eqs. (8)-(10) are the loads' derivatives
// by the frame's acceleration a and angular acceleration alpha.
TEST(InertiaShapeIntegrals, MatchDirectVolumeIntegration) {
  const BeamElement el = TwistedElement();
  const Vector16d q = State(), zero = Vector16d::Zero();
  const ElementTerms t = Terms(el, q, zero, zero, FrameMotion{}, ShapeFunctions::complemented);
  double m = 0;
  Eigen::Vector3d S_t = Eigen::Vector3d::Zero();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, kElementDofs> S_bar = Eigen::Matrix<double, 3, kElementDofs>::Zero();
  Eigen::Matrix<double, 3, kElementDofs> J_tf = S_bar;
  Matrix16d M = Matrix16d::Zero();
  for (const Particle& p : Particles(el, q, zero)) {
    const Eigen::Matrix3d xt = Skew<double>(p.x);
    m += p.m;
    S_t += p.m * p.x;
    J += p.m * xt.transpose() * xt;
    S_bar += p.m * p.S;
    J_tf += p.m * xt * p.S;
    M += p.m * p.S.transpose() * p.S;
  }
  const Eigen::Matrix3d dR_da = t.dQ_dm.block<3, 3>(0, 0), dR_dalpha = t.dQ_dm.block<3, 3>(0, 6);
  const Eigen::Matrix3d dT_da = t.dQ_dm.block<3, 3>(3, 0), dT_dalpha = t.dQ_dm.block<3, 3>(3, 6);
  // Same quadrature along the axis, exact Gauss points over the section: equal to round-off.
  const double tol = 1e-12;
  EXPECT_LT((-dR_da - m * Eigen::Matrix3d::Identity()).norm(), tol * m);  // eq. (8)
  EXPECT_LT((dR_dalpha - Skew<double>(S_t)).norm(), tol * S_t.norm());    // eq. (9)
  EXPECT_LT((-dT_da - Skew<double>(S_t)).norm(), tol * S_t.norm());       // eq. (9)
  EXPECT_LT((-dT_dalpha - J).norm(), tol * J.norm());                     // eq. (10)
  EXPECT_LT((t.M.topRows<3>() - S_bar).norm(), tol * S_bar.norm());       // eq. (11)
  EXPECT_LT((t.M.middleRows<3>(3) - J_tf).norm(), tol * J_tf.norm());     // eq. (12)
  EXPECT_LT((t.M.bottomRows<kElementDofs>() - M).norm(), tol * M.norm());  // eq. (13)
}

TEST(InertiaShapeIntegrals, MassMatrixIsSymmetricPositiveSemidefinite) {
  const Vector16d zero = Vector16d::Zero();
  const Matrix16d M = Terms(TwistedElement(), State(), zero, zero, FrameMotion{},
                            ShapeFunctions::complemented)
                          .M.bottomRows<kElementDofs>();
  EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm());
  const Eigen::SelfAdjointEigenSolver<Matrix16d> es(M);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12 * M.norm());
}

// Q = int rho (g - a - alpha~ u - omega~ omega~ u - 2 omega~ u' - S r_I'') dV on the rows
// R, on theta as the moment about the FFR origin, and projected on the flexible rows with
// S^T (eqs. 14, 15; for Q_v^f with S_tra alone in the translational choice).
TEST(LoadTerms, BodyLoadsMatchDirectVolumeIntegration) {
  const BeamElement el = TwistedElement();
  const Vector16d q = State(), qd = Rate(), qdd = Acceleration();
  const FrameMotion mo = Motion();
  const Eigen::Matrix3d W = Skew<double>(mo.omega), B = Skew<double>(mo.alpha) + W * W;
  for (ShapeFunctions sf : {ShapeFunctions::complemented, ShapeFunctions::translational}) {
    Eigen::Matrix<double, kBodyRows, 1> expected = Eigen::Matrix<double, kBodyRows, 1>::Zero();
    for (const Particle& p : Particles(el, q, qd)) {
      const Eigen::Vector3d acc = mo.a + B * p.x + 2 * W * p.v, rel = p.S * qdd;
      const Eigen::Vector3d f = p.m * (mo.g - acc - rel);
      expected.head<3>() += f;
      expected.segment<3>(3) += p.x.cross(f);
      const auto& S_v = sf == ShapeFunctions::complemented ? p.S : p.S_tra;
      expected.tail<kElementDofs>() +=
          p.m * (p.S.transpose() * (mo.g - rel) - S_v.transpose() * acc);
    }
    const ElementTerms t = CalcElementTerms(el, q, qd, qdd, mo, sf, ElementDerivatives::none);
    EXPECT_LT((t.Q - expected).norm(), 1e-11 * expected.norm());
    EXPECT_LT((Terms(el, q, qd, qdd, mo, sf).Q - t.Q).norm(), 1e-14 * t.Q.norm());
  }
}

// Every derivative of Q against central differences, and M against -dQ/dqdd. dQ/dq and
// dQ/dqd are taken at qdd = 0, as the linearization uses them.
TEST(LoadTerms, JacobiansMatchCentralDifferences) {
  const BeamElement el = TwistedElement();
  const Vector16d q = State(), qd = Rate(), zero = Vector16d::Zero();
  const FrameMotion mo = Motion();
  using Column = Eigen::Matrix<double, kBodyRows, 1>;
  for (ShapeFunctions sf : {ShapeFunctions::complemented, ShapeFunctions::translational}) {
    const ElementTerms t = Terms(el, q, qd, zero, mo, sf);
    const auto Q = [&](const Vector16d& qq, const Vector16d& vv, const Vector16d& aa,
                       const FrameMotion& m) -> Column {
      return CalcElementTerms(el, qq, vv, aa, m, sf, ElementDerivatives::none).Q;
    };
    // Q is linear in qdd: a unit step has no truncation error, and its round-off, eps |Q|,
    // is far below M's entries (with h = 1e-6 it would be eps |Q| / h, about 1e-7 |M| here,
    // since the centrifugal loads at 30 rad/s dwarf the mass terms).
    const double h = 1e-6, h_qdd = 1.0;
    ElementTerms::Rows fd_q, fd_qd, fd_qdd;
    for (int j = 0; j < kElementDofs; ++j) {
      Vector16d p = zero, m = zero;
      p(j) = h;
      m(j) = -h;
      fd_q.col(j) = (Q(q + p, qd, zero, mo) - Q(q + m, qd, zero, mo)) / (2 * h);
      fd_qd.col(j) = (Q(q, qd + p, zero, mo) - Q(q, qd + m, zero, mo)) / (2 * h);
      Vector16d a = zero;
      a(j) = h_qdd;
      fd_qdd.col(j) = (Q(q, qd, a, mo) - Q(q, qd, -a, mo)) / (2 * h_qdd);
    }
    Eigen::Matrix<double, kBodyRows, kFrameMotionVars> fd_m;
    for (int j = 0; j < kFrameMotionVars; ++j) {
      FrameMotion p = mo, m = mo;
      Eigen::Vector3d* vp[] = {&p.a, &p.omega, &p.alpha, &p.g};
      Eigen::Vector3d* vm[] = {&m.a, &m.omega, &m.alpha, &m.g};
      (*vp[j / 3])(j % 3) += h;
      (*vm[j / 3])(j % 3) -= h;
      fd_m.col(j) = (Q(q, qd, zero, p) - Q(q, qd, zero, m)) / (2 * h);
    }
    // central differences: truncation ~ h^2, round-off ~ eps |Q| / h
    EXPECT_LT((t.dQ_dq - fd_q).norm(), 1e-7 * t.dQ_dq.norm());
    EXPECT_LT((t.dQ_dqd - fd_qd).norm(), 1e-7 * t.dQ_dqd.norm());
    EXPECT_LT((t.dQ_dm - fd_m).norm(), 1e-7 * t.dQ_dm.norm());
    EXPECT_LT((-t.M - fd_qdd).norm(), 1e-10 * t.M.norm());
  }
}

TEST(LoadTerms, PointLoadIsEq16) {
  const BeamElement el = TwistedElement();
  const Eigen::Vector3d F(1, 2, 3), M(-1, 0.5, 2);
  const Vector16d Q = CalcPointLoad(el, 1.0, F, M);
  // At the B node S_tra and S_rot pick the node's translation and rotation.
  EXPECT_LT((Q.segment<3>(10) - F).norm(), 1e-14);
  EXPECT_LT((Q.segment<3>(13) - M).norm(), 1e-14);
  EXPECT_LT(Q.head<10>().norm(), 1e-14);
}

}  // namespace
}  // namespace rotorbeam
