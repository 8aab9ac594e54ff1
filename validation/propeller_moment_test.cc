// Paper section 3.1 (Tables 2 and 3): the propeller moment on a spinning cuboid behind a
// torsion spring, against the analytic solution (eqs. 17-19, reference/propeller_moment.h).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/propeller_moment.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/model.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Case PaperCase(ShapeFunctions sf, double pre_pitch_deg = 1.0) {
  Case c = ReadCaseFile(testing::SourcePath("cases/propeller_moment.yaml"));
  c.model.shape_functions = sf;
  c.root.front().angle_deg = pre_pitch_deg;
  return c;
}

double TwistDeg(const Case& c, double omega) {
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  EXPECT_TRUE(eq.converged) << eq.message;
  return TipElasticTwist(m, eq.q) / kDeg;
}

double FirstTorsionHz(const Case& c, double omega) {
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  const std::vector<double> f = FrequenciesOfType(SolveModes(m, eq.q, omega, 4), ModeType::torsion);
  if (f.empty()) ADD_FAILURE() << "no torsion mode";
  return f.empty() ? 0.0 : f.front();
}

// Table 2: the issue asks for 0.02 deg of the analytic -0.75 deg; the quasi-massless,
// quasi-rigid idealization is the only modelling difference, so we hold 0.1% (7.5e-4 deg).
TEST(PropellerMoment, ElasticTwistMatchesEq18WithTheComplementedS) {
  const Case c = PaperCase(ShapeFunctions::complemented);
  const PropellerMomentReference ref = PropellerMomentAnalytic(c);
  EXPECT_NEAR(ref.theta_flex_small_deg, -0.75, 0.005);  // the paper's number, eq. (18)
  EXPECT_NEAR(TwistDeg(c, 100.0), ref.theta_flex_exact_deg, 7.5e-4);
  EXPECT_NEAR(TwistDeg(c, 100.0), -0.75, 0.02);
}

TEST(PropellerMoment, TranslationalShapeFunctionsMissThePropellerMoment) {
  EXPECT_NEAR(TwistDeg(PaperCase(ShapeFunctions::translational), 100.0), 0.0, 1e-9);
}

// Large pre-pitch: against the exact solution of k theta_flex = -W^2 dI sin(theta)cos(theta).
TEST(PropellerMoment, ElasticTwistMatchesTheExactSolutionAtLargePitch) {
  for (double pitch : {10.0, 30.0}) {
    const Case c = PaperCase(ShapeFunctions::complemented, pitch);
    const PropellerMomentReference ref = PropellerMomentAnalytic(c);
    // relative 1e-3: the same idealization error as at 1 deg
    EXPECT_NEAR(TwistDeg(c, 100.0), ref.theta_flex_exact_deg, 1e-3 * std::abs(ref.theta_flex_exact_deg))
        << "pitch " << pitch;
  }
}

// Table 3: 9.10 Hz at rest; 18.19 Hz at 100 rad/s within 1.5% (the bound); we hold
// 0.1% of the analytic value.
TEST(PropellerMoment, TorsionFrequencyRisesWithThePropellerMomentStiffness) {
  const Case c = PaperCase(ShapeFunctions::complemented);
  const PropellerMomentReference ref = PropellerMomentAnalytic(c);
  EXPECT_NEAR(ref.f_rest_hz, 9.10, 0.005);
  EXPECT_NEAR(ref.f_omega_hz, 18.19, 0.01);
  EXPECT_NEAR(FirstTorsionHz(c, 0.0), ref.f_rest_hz, 1e-3 * ref.f_rest_hz);
  EXPECT_NEAR(FirstTorsionHz(c, 100.0), ref.f_omega_exact_hz, 1e-3 * ref.f_omega_exact_hz);
  EXPECT_NEAR(FirstTorsionHz(c, 100.0), 18.19, 0.015 * 18.19);
}

TEST(PropellerMoment, NoPropellerMomentRiseWithTranslationalShapeFunctions) {
  const Case c = PaperCase(ShapeFunctions::translational);
  const double rest = FirstTorsionHz(c, 0.0), spin = FirstTorsionHz(c, 100.0);
  EXPECT_NEAR(rest, 9.10, 0.005);
  // no centrifugal torsion stiffening at all in this model (EA_polar = 0): equal to 1e-6
  EXPECT_NEAR(spin, rest, 1e-6 * rest);
}

// Large pre-pitch: k_p = W^2 dI cos(2 theta) at the exact equilibrium angle.
TEST(PropellerMoment, TorsionFrequencyMatchesTheExactStiffnessAtLargePitch) {
  for (double pitch : {10.0, 30.0}) {
    const Case c = PaperCase(ShapeFunctions::complemented, pitch);
    const PropellerMomentReference ref = PropellerMomentAnalytic(c);
    EXPECT_NEAR(FirstTorsionHz(c, 100.0), ref.f_omega_exact_hz, 1e-3 * ref.f_omega_exact_hz)
        << "pitch " << pitch;
  }
}

// Why the paper's VAST-BAM numbers differ from the analytic ones (9.37 vs 9.10 Hz with
// S_tra, 18.33 vs 18.19 Hz and -0.74 vs -0.75 deg with the complemented S): one extra
// torsional stiffness from the centrifugal tension in the grey beam (a tension-torsion
// term) explains all three. Calibrate it to the S_tra rise, EA_polar/EA = dk L / N with
// dk = k ((9.37/9.10)^2 - 1), and the complemented results follow: 18.26 Hz against VAST's
// 18.33 (held to 0.5%) and -0.741 deg against -0.74 (held to the paper's 0.005 deg).
TEST(PropellerMoment, ATensionTorsionTermExplainsThePapersNumbers) {
  Case c = PaperCase(ShapeFunctions::translational);
  const PropellerMomentReference ref = PropellerMomentAnalytic(c);
  const double dk = ref.k * (std::pow(9.37 / 9.10, 2) - 1);
  const double L = 0.4, N = 10.0 * 100.0 * 100.0 * 0.45;  // tension: m Omega^2 r_cg
  for (SectionStation& st : c.blade.sections)
    if (st.s < 0.4 || (st.s == 0.4 && st.I00 < 1)) st.EA_polar = dk * L / N * st.EA;
  EXPECT_NEAR(FirstTorsionHz(c, 100.0), 9.37, 0.005 * 9.37);
  c.model.shape_functions = ShapeFunctions::complemented;
  EXPECT_NEAR(FirstTorsionHz(c, 100.0), 18.33, 0.005 * 18.33);
  EXPECT_NEAR(TwistDeg(c, 100.0), -0.74, 0.005);
}

}  // namespace
}  // namespace rotorbeam
