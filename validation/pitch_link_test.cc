// The pitch link (a spring_damper from the swashplate, fixed in the rotating hub frame, to a
// pitch horn on the pitch hinge's frame) against the two results that define it:
//
// (a) Pitch-flap coupling. A rigid blade on a flap hinge and a pitch hinge with no spring,
//     the horn point at x_h outboard of the flap hinge and a ahead of the pitch axis, the link
//     along the shaft. With no pitch moment but the link's, the link carries no force: its
//     length is kept, and the horn point's height x_h sin(beta) + a sin(theta) cos(beta) stays
//     zero, so that theta = -asin((x_h / a) tan beta), d theta / d beta = -x_h / a at zero:
//     the delta-3 angle of the geometry, tan(delta_3) = x_h / a.
// (b) A uniform blade on a free pitch hinge held by a link of stiffness k at horn arm a is a
//     torsion bar with a root spring k a^2: its frequencies solve
//     beta L tan(beta L) = k a^2 L / GJ, omega = beta sqrt(GJ / I_p), I_p = I20 + I02; in
//     rotation the propeller moment adds Omega^2 (I20 - I02) per length and radian, the same
//     distribution as the inertia, so omega^2 grows by Omega^2 (I20 - I02) / I_p. The link
//     and a pitch-hinge spring of k a^2 give the same frequencies.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/case_reader.h"

namespace rotorbeam {
namespace {

constexpr double kXh = 0.1, kArm = 0.15;  // [m] horn point outboard of the flap hinge, ahead

// The stiff blade behind a hinge offset of 0.5 m: flap hinge (spring 1e4 N m/rad), pitch
// hinge `horn`; a link of 1e9 N/m and 0.3 m along the shaft; a flap force at the tip.
std::string PitchFlapCase(double tip_force) {
  return fmt::format(R"(
rotor: {{ omega: 0.0 }}
root:
  - offset: [0.5, 0, 0]
  - {{ hinge: flap, stiffness: 1.0e4 }}
  - {{ hinge: pitch, name: horn }}
blade:
  axis: [{{ x: 0, y: 0, z: 0 }}, {{ x: 4, y: 0, z: 0 }}]
  sections:
    - {{ s: 0, I00: 5, I20: 1e-3, I02: 1e-3, EA: 1e12, EI_flap: 1e10, EI_lag: 1e10, GJ: 1e8 }}
    - {{ s: 4, I00: 5, I20: 1e-3, I02: 1e-3, EA: 1e12, EI_flap: 1e10, EI_lag: 1e10, GJ: 1e8 }}
  loads: [{{ s: 4, force: [0, 0, {}] }}]
  mesh: {{ elements: 8 }}
force_elements:
  - name: pitch_link
    type: spring_damper
    from: {{ body: hub, point: [{}, {}, -0.3] }}
    to: {{ body: horn, point: [{}, {}, 0] }}
    stiffness: 1.0e9
)",
                     tip_force, 0.5 + kXh, kArm, kXh, kArm);
}

// The pitch angle that keeps the link's length at flap angle beta, by bisection on the
// geometry alone (Eigen's rotations, not the chain's).
double PitchKeepingTheLink(double beta) {
  const Eigen::Vector3d hub_end(0.5 + kXh, kArm, -0.3);
  const auto elongation = [&](double theta) {
    const Eigen::Vector3d horn =
        Eigen::Vector3d(0.5, 0, 0) + Eigen::AngleAxisd(-beta, Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()) *
                                         Eigen::Vector3d(kXh, kArm, 0);
    return (horn - hub_end).norm() - 0.3;
  };
  double lo = -0.2, hi = 0.2;  // the horn rises with theta: elongation increasing
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (elongation(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(PitchLink, PitchFlapCouplingIsMinusTanDelta3) {
  const Model m = BuildModel(ReadCaseString(PitchFlapCase(10.0), "pitch_flap"));
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  ASSERT_TRUE(eq.converged) << eq.message;
  const double beta = eq.q(m.HingeIndex(0)), theta = eq.q(m.HingeIndex(1));
  ASSERT_GT(beta, 3e-3);  // 40 N m on 1e4 N m/rad
  // The geometry's exact angle: to the solver's convergence (the link's residual force
  // 1e9 N/m times the length error; 1e-8 of theta is 3e-11 m).
  EXPECT_NEAR(theta, PitchKeepingTheLink(beta), 1e-8 * std::abs(theta));
  // The linear coupling -tan(delta_3) = -x_h / a, to the O(beta^2) = 2e-5 of the arcsine
  // and tangent.
  EXPECT_NEAR(theta / beta, -kXh / kArm, 1e-4 * kXh / kArm);
}

constexpr double kGJ = 1.0e4, kI20 = 0.05, kI02 = 0.005, kLength = 5.0;

std::string TorsionCase(double link_stiffness, double arm) {
  return fmt::format(R"(
rotor: {{ omega: 0.0 }}
root:
  - offset: [0.3, 0, 0]
  - {{ hinge: pitch, name: horn }}
blade:
  axis: [{{ x: 0, y: 0, z: 0 }}, {{ x: {L}, y: 0, z: 0 }}]
  sections:
    - {{ s: 0, I00: 10, I20: {I20}, I02: {I02}, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: {GJ} }}
    - {{ s: {L}, I00: 10, I20: {I20}, I02: {I02}, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: {GJ} }}
  mesh: {{ elements: 20 }}
force_elements:
  - name: pitch_link
    type: spring_damper
    from: {{ body: hub, point: [0.3, {a}, -0.2] }}
    to: {{ body: horn, point: [0, {a}, 0] }}
    stiffness: {k}
)",
                     fmt::arg("L", kLength), fmt::arg("I20", kI20), fmt::arg("I02", kI02),
                     fmt::arg("GJ", kGJ), fmt::arg("a", arm), fmt::arg("k", link_stiffness));
}

// The lowest root x of x tan(x) = c in (0, pi/2), by bisection.
double LowestRoot(double c) {
  double lo = 0, hi = std::numbers::pi / 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::tan(mid) > c ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

double FirstTorsionHz(const Model& m, double omega) {
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  EXPECT_TRUE(eq.converged) << eq.message;
  const ModesResult modes = SolveModes(m, eq.q, omega, 8);
  EXPECT_TRUE(modes.ok) << modes.message;
  const std::vector<double> f = FrequenciesOfType(modes, ModeType::torsion);
  return f.empty() ? 0.0 : f.front();
}

TEST(PitchLink, TorsionOnAPitchLinkIsATorsionBarWithTheRootSpringKA2) {
  const double I_p = kI20 + kI02;
  for (const auto& [k, arm] : {std::pair{2.0e5, 0.1}, std::pair{1.0e6, 0.05}}) {
    const Model m = BuildModel(ReadCaseString(TorsionCase(k, arm), "torsion_link"));
    // the same blade on a pitch-hinge spring of k a^2 instead of the link
    Case c = ReadCaseString(TorsionCase(k, arm), "torsion_spring");
    c.force_elements.clear();
    c.root[1].stiffness = k * arm * arm;
    const Model spring = BuildModel(c);
    const double x = LowestRoot(k * arm * arm * kLength / kGJ);
    const double w0 = x / kLength * std::sqrt(kGJ / I_p);
    for (double omega : {0.0, 40.0}) {
      const double w = std::sqrt(w0 * w0 + omega * omega * (kI20 - kI02) / I_p);
      const double expected = w / (2 * std::numbers::pi);
      // At rest the elements' torsion is exact for the uniform bar (round-off, 1e-14). In
      // rotation the Coriolis force of the torsion rate on the section's particles, a flap
      // moment 2 Omega I02 theta' per length, couples torsion with the flap slope, which the
      // torsion bar leaves out: 7e-7 here, with the flap modes 40% away (and 1e-14 with I02
      // near zero).
      const double tol = omega == 0.0 ? 1e-10 : 5e-6;
      const double f = FirstTorsionHz(m, omega);
      EXPECT_NEAR(f, expected, tol * expected)
          << "k = " << k << ", a = " << arm << ", omega = " << omega;
      EXPECT_NEAR(FirstTorsionHz(spring, omega), f, 1e-9 * f);
    }
  }
}

}  // namespace
}  // namespace rotorbeam
