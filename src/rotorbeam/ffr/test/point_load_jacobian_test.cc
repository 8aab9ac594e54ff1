// The analytic Jacobians of the section loads (point_load_jacobian.h) against two independent
// routes: forward automatic differentiation through the generic CalcSectionLoads<T>, and
// central differences of CalcSectionLoads<double>. The states are fixed, arbitrary values
// (no random generator): a large flexible rotation (|theta| ~ 1.1 rad), rotations either side
// of the left Jacobian's series threshold (|theta| = 0.1), and a tiny one (|theta| < 1e-4,
// the series branches of both the Rodrigues coefficients and J_l).

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

#include "rotorbeam/ffr/point_load_jacobian.h"
#include "rotorbeam/math/rotation.h"

namespace rotorbeam {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// A section 0.12 m x 0.03 m of density 800 kg/m^3, centroid off the reference point
// (xi, eta) = (0.02, -0.006) m, in a section frame tilted against the FFR.
SectionPoint OffsetSection() {
  constexpr double kRho = 800.0, kB = 0.12, kH = 0.03, kXi0 = 0.02, kEta0 = -0.006;
  const double A = kB * kH;
  SectionPoint p;
  p.X = Eigen::Vector3d(2.4, 0.05, -0.03);
  p.R0 = RotationFromVector<double>(Eigen::Vector3d(0.25, -0.1, 0.05));
  p.I00 = kRho * A;
  p.s1_loc = Eigen::Vector3d(0, kRho * A * kXi0, kRho * A * kEta0);
  const double I20 = kRho * A * (kB * kB / 12 + kXi0 * kXi0);
  const double I02 = kRho * A * (kH * kH / 12 + kEta0 * kEta0);
  const double I11 = kRho * A * kXi0 * kEta0;
  p.U2_loc << 0, 0, 0, 0, I20, I11, 0, I11, I02;
  return p;
}

// The 24 arguments (u_m, theta, du_m, omega_flex, a, omega, alpha, g).
using Args = Eigen::Matrix<double, 24, 1>;

Args State(const Eigen::Vector3d& theta) {
  Args x;
  x << 2.43, 0.07, -0.045,       // u_m [m]
      theta,                     // [rad]
      0.3, -1.2, 0.8,            // du_m [m/s]
      2.0, -0.7, 1.1,            // omega_flex [rad/s]
      1.5, -2.0, 0.7,            // a [m/s^2]
      0.4, -0.7, 27.0,           // omega [rad/s]
      0.3, 1.2, -0.5,            // alpha [rad/s^2]
      0.8, -9.7, 1.1;            // g [m/s^2]
  return x;
}

const std::vector<Eigen::Vector3d>& Rotations() {
  static const std::vector<Eigen::Vector3d> r = {
      Eigen::Vector3d(0.6, -0.8, 0.5),                                  // |theta| = 1.12
      Eigen::Vector3d(0.06, -0.05, 0.0663).normalized() * 0.0999,       // series J_l
      Eigen::Vector3d(0.06, -0.05, 0.0663).normalized() * 0.1001,       // closed-form J_l
      Eigen::Vector3d(3e-5, -5e-5, 2e-5),                               // |theta| = 6.2e-5
  };
  return r;
}

// The 9 loads (force, moment_gravity, moment_inertial) of CalcSectionLoads<T>.
template <typename T>
Eigen::Matrix<T, 9, 1> Loads(const SectionPoint& p, const Eigen::Matrix<T, 24, 1>& x) {
  const FrameMotionT<T> m{x.template segment<3>(12), x.template segment<3>(15),
                          x.template segment<3>(18), x.template segment<3>(21)};
  const SectionLoads<T> l =
      CalcSectionLoads<T>(p, Vec3<T>(x.template segment<3>(0)), Vec3<T>(x.template segment<3>(3)),
                          Vec3<T>(x.template segment<3>(6)), Vec3<T>(x.template segment<3>(9)), m);
  Eigen::Matrix<T, 9, 1> out;
  out << l.force, l.moment_gravity, l.moment_inertial;
  return out;
}

Eigen::Matrix<double, 9, 24> Analytic(const SectionPoint& p, const Args& x,
                                      Eigen::Matrix<double, 9, 1>* value) {
  const FrameMotion m{x.segment<3>(12), x.segment<3>(15), x.segment<3>(18), x.segment<3>(21)};
  const SectionLoadsAndJacobians j = CalcSectionLoadsAndJacobians(
      p, x.segment<3>(0), x.segment<3>(3), x.segment<3>(6), x.segment<3>(9), m);
  *value << j.loads.force, j.loads.moment_gravity, j.loads.moment_inertial;
  Eigen::Matrix<double, 9, 24> J;
  J << j.d_state, j.d_frame;
  return J;
}

TEST(SectionLoadJacobian, ValuesAreThoseOfCalcSectionLoads) {
  const SectionPoint p = OffsetSection();
  for (const Eigen::Vector3d& theta : Rotations()) {
    const Args x = State(theta);
    Eigen::Matrix<double, 9, 1> value;
    Analytic(p, x, &value);
    EXPECT_EQ(value, Loads<double>(p, x));  // the same function evaluates them
  }
}

// Both routes compute the same derivatives, in a different order of some tens of operations
// per entry on numbers no larger than the argument's block of the Jacobian: they differ by
// round-off, tens of eps times the block's norm at most; kRoundOff = 64 eps.
TEST(SectionLoadJacobian, MatchesAutomaticDifferentiation) {
  constexpr double kRoundOff = 64 * kEps;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 24, 1>>;
  const SectionPoint p = OffsetSection();
  for (const Eigen::Vector3d& theta : Rotations()) {
    const Args x = State(theta);
    Eigen::Matrix<AD, 24, 1> xa;
    for (int i = 0; i < 24; ++i) xa(i) = AD(x(i), 24, i);
    const Eigen::Matrix<AD, 9, 1> la = Loads<AD>(p, xa);
    Eigen::Matrix<double, 9, 24> J_ad;
    for (int i = 0; i < 9; ++i) J_ad.row(i) = la(i).derivatives().transpose();
    Eigen::Matrix<double, 9, 1> value;
    const Eigen::Matrix<double, 9, 24> J = Analytic(p, x, &value);
    for (int b = 0; b < 8; ++b) {  // each argument's 9 x 3 block on its own scale
      const Eigen::Matrix<double, 9, 3> block = J.middleCols<3>(3 * b),
                                        block_ad = J_ad.middleCols<3>(3 * b);
      EXPECT_LE((block - block_ad).cwiseAbs().maxCoeff(), kRoundOff * block_ad.norm())
          << "|theta| = " << theta.norm() << ", argument " << b << "\nanalytic\n"
          << block << "\nAD\n" << block_ad;
    }
  }
}

// Central differences with step h relative to each argument's scale: truncation h^2/6 times
// the third derivative (the loads are at most quadratic in every argument but theta, where
// the derivatives are O(|loads|)), round-off eps |loads| / h: with h = 1e-5 both are below
// 1e-9 |loads|, and the tolerance 1e-8 (|J| + |loads|) leaves a margin of ten.
TEST(SectionLoadJacobian, MatchesCentralDifferences) {
  const SectionPoint p = OffsetSection();
  for (const Eigen::Vector3d& theta : Rotations()) {
    const Args x = State(theta);
    Eigen::Matrix<double, 9, 1> value;
    const Eigen::Matrix<double, 9, 24> J = Analytic(p, x, &value);
    const double h = 1e-5;
    Eigen::Matrix<double, 9, 24> J_fd;
    for (int k = 0; k < 24; ++k) {
      Args xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      J_fd.col(k) = (Loads<double>(p, xp) - Loads<double>(p, xm)) / (2 * h);
    }
    EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-8 * (J.norm() + value.norm()))
        << "|theta| = " << theta.norm() << "\nanalytic\n" << J << "\nFD\n" << J_fd;
  }
}

}  // namespace
}  // namespace rotorbeam
