// The general formulation against classical beam theory: a uniform cantilever's bending,
// axial and torsion frequencies, static tip deflections, their h-convergence, and the
// rotating cantilever's flap frequencies against reference/rotating_cantilever.h.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "reference/rotating_cantilever.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/mbs/model.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// beta_n L of the clamped-free Euler-Bernoulli beam (cos(bL) cosh(bL) = -1)
constexpr double kBetaL[3] = {1.8751040687, 4.6940911330, 7.8547574382};

testing::UniformBeam Slender(int elements) { return testing::SlenderCantilever(elements); }

// The `count` lowest frequencies of one type at the equilibrium at omega.
std::vector<double> LowestOfType(const Model& m, double omega, ModeType type,
                                 int count) {
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  EXPECT_TRUE(eq.converged);
  std::vector<double> f = FrequenciesOfType(SolveModes(m, eq.q, omega, 24), type);
  if (static_cast<int>(f.size()) > count) f.resize(count);
  EXPECT_EQ(static_cast<int>(f.size()), count) << ToString(type);
  return f;
}

double BendingHz(const testing::UniformBeam& b, double EI, int n) {
  return kBetaL[n] * kBetaL[n] / (kTwoPi * b.length * b.length) * std::sqrt(EI / b.I00);
}
double QuarterWaveHz(const testing::UniformBeam& b, double stiffness, double inertia, int n) {
  return (2 * n + 1) / (4 * b.length) * std::sqrt(stiffness / inertia);
}

// 20 cubic elements: the discretization error (~h^4) is 1.6e-5 for the third bending mode,
// so 5e-5; rotary inertia shifts the EB values by ~1e-9.
TEST(Cantilever, NonRotatingBendingAndAxialFrequenciesMatchBeamTheory) {
  const testing::UniformBeam b = Slender(20);
  const Model m = BuildModel(testing::UniformBeamCase(b));
  const auto flap = LowestOfType(m, 0, ModeType::flap, 3);
  const auto lag = LowestOfType(m, 0, ModeType::lag, 3);
  const auto axial = LowestOfType(m, 0, ModeType::axial, 2);
  ASSERT_EQ(flap.size() + lag.size() + axial.size(), 8u);
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(flap[n], BendingHz(b, b.EI_flap, n), 5e-5 * flap[n]) << "flap " << n;
    EXPECT_NEAR(lag[n], BendingHz(b, b.EI_lag, n), 5e-5 * lag[n]) << "lag " << n;
  }
  for (int n = 0; n < 2; ++n)
    EXPECT_NEAR(axial[n], QuarterWaveHz(b, b.EA, b.I00, n), 1e-6 * axial[n]) << "axial " << n;
}

// Torsion: a section with polar inertia I20 + I02 = 0.02 kg m puts the torsion modes among the
// lowest; the quarter-wave values within 1e-6 (C0 cubic torsion field, error ~ h^6).
testing::UniformBeam TorsionBeam(int elements) {
  testing::UniformBeam b = Slender(elements);
  b.I20 = b.I02 = 0.01;
  b.EI_flap = b.EI_lag = 1e7;
  return b;
}

TEST(Cantilever, NonRotatingTorsionFrequenciesMatchBeamTheory) {
  const testing::UniformBeam b = TorsionBeam(20);
  const Model m = BuildModel(testing::UniformBeamCase(b));
  const auto torsion = LowestOfType(m, 0, ModeType::torsion, 3);
  ASSERT_EQ(torsion.size(), 3u);
  for (int n = 0; n < 3; ++n)
    EXPECT_NEAR(torsion[n], QuarterWaveHz(b, b.GJ, b.I20 + b.I02, n), 1e-6 * torsion[n]) << n;
}

// Halving the element size: cubic Hermite bending converges as h^4, the C0 cubic torsion
// field (with the differential DOFs) as h^6. From 4 elements on (the asymptotic range for
// the second mode) we ask for an observed order above 3.5 and 5.
TEST(Cantilever, FrequenciesConvergeAtTheExpectedOrder) {
  std::vector<double> err_flap, err_tors;
  for (int ne : {4, 8, 16}) {
    const testing::UniformBeam b = Slender(ne);
    const auto f = LowestOfType(BuildModel(testing::UniformBeamCase(b)), 0, ModeType::flap, 2);
    const testing::UniformBeam bt = TorsionBeam(ne);
    const auto t = LowestOfType(BuildModel(testing::UniformBeamCase(bt)), 0, ModeType::torsion, 2);
    ASSERT_EQ(f.size() + t.size(), 4u);
    err_flap.push_back(std::abs(f[1] / BendingHz(b, b.EI_flap, 1) - 1));
    err_tors.push_back(std::abs(t[1] / QuarterWaveHz(bt, bt.GJ, bt.I20 + bt.I02, 1) - 1));
  }
  for (size_t i = 1; i < err_flap.size(); ++i) {
    EXPECT_GT(std::log2(err_flap[i - 1] / err_flap[i]), 3.5) << "flap, step " << i;
    if (err_tors[i] > 1e-11) {
      EXPECT_GT(std::log2(err_tors[i - 1] / err_tors[i]), 5.0) << "torsion, step " << i;
    }
  }
}

// Euler-Bernoulli static deflections: P L^3 / (3 EI) under a tip load, w L^4 / (8 EI) under
// its own weight. Hermite elements are nodally exact; the loads are small (w/L ~ 1e-5) so
// the geometric nonlinearity is below 1e-9; we hold 1e-7.
TEST(Cantilever, StaticTipDeflectionsMatchBeamTheory) {
  for (int ne : {1, 4, 16}) {
    const testing::UniformBeam b = Slender(ne);
    const double P = 0.02;
    Case cp = testing::UniformBeamCase(b);
    cp.blade.loads = {{.s = b.length, .force = Eigen::Vector3d(0, 0, P),
                       .moment = Eigen::Vector3d::Zero(), .time = {}}};
    const Model m = BuildModel(cp);
    const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
    ASSERT_TRUE(eq.converged);
    const double expected = P * std::pow(b.length, 3) / (3 * b.EI_flap);
    EXPECT_NEAR(TipDisplacement(m, eq.q)(2), expected, 1e-7 * expected) << ne;

    Case c = testing::UniformBeamCase(b);
    c.rotor.gravity = Eigen::Vector3d(0, 0, -1e-3);
    const Model mg = BuildModel(c);
    const EquilibriumResult eg = SolveEquilibrium(mg, 0.0);
    ASSERT_TRUE(eg.converged);
    const double wg = -b.I00 * 1e-3 * std::pow(b.length, 4) / (8 * b.EI_flap);
    EXPECT_NEAR(TipDisplacement(mg, eg.q)(2), wg, 1e-7 * std::abs(wg)) << ne;
  }
}

// A spring from the hub to the tip section at the chordwise offset a (a marker on the blade),
// along the shaft, and a flap force P at the tip's axis: with the tip's flap stiffness
// K_w = 3 EI / L^3 and torsion stiffness K_phi = GJ / L, the spring's force F_s = -k (w + a
// phi) gives w = (P + F_s) / K_w, phi = a F_s / K_phi, so that
// F_s = -(k P / K_w) / (1 + k / K_w + k a^2 / K_phi). Small loads (w / L ~ 1e-6): the linear
// theory to 1e-6; the tip load makes cubic elements exact for bending, linear twist exact.
TEST(Cantilever, TipSpringOffTheAxisTakesItsShareOfTheLoad) {
  const testing::UniformBeam b = Slender(8);
  Case c = testing::UniformBeamCase(b);
  const double k = 4.0e3, a = 0.05, P = 0.02;
  ForceElementSpec spring;
  spring.from = testing::AtFrame(-1, Eigen::Vector3d(b.length, a, -1.0));
  spring.to = testing::OnBlade(b.length, a, 0.0);
  spring.elastic.coefficient = k;
  c.force_elements = {spring};
  c.blade.loads = {{.s = b.length, .force = Eigen::Vector3d(0, 0, P),
                    .moment = Eigen::Vector3d::Zero(), .time = {}}};
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  ASSERT_TRUE(eq.converged) << eq.message;
  const double K_w = 3 * b.EI_flap / std::pow(b.length, 3), K_phi = b.GJ / b.length;
  const double F_s = -(k * P / K_w) / (1 + k / K_w + k * a * a / K_phi);
  const double w = (P + F_s) / K_w, phi = a * F_s / K_phi;
  EXPECT_NEAR(TipDisplacement(m, eq.q)(2), w, 1e-6 * std::abs(w));
  EXPECT_NEAR(TipElasticTwist(m, eq.q), phi, 1e-6 * std::abs(phi));
  EXPECT_GT(std::abs(F_s), 0.1 * P);  // the spring carries a real share
}

// Rotating uniform cantilever, hub radius 0: lambda = Omega sqrt(m L^4/EI). With L = 1,
// m = 1, EI_flap = 1 the nondimensional values are rad/s. 20 elements: discretization error
// ~1e-6 for mode 3; the table is rounded to 5e-5; tolerance 1e-4 relative (about 2x both).
TEST(RotatingCantilever, FlapFrequenciesMatchThePublishedTable) {
  const Model m = BuildModel(testing::UniformBeamCase(testing::NondimensionalCantilever(20)));
  for (const RotatingCantileverRow& row : kRotatingCantileverFlap) {
    const auto f = LowestOfType(m, row.lambda, ModeType::flap, 3);
    for (int n = 0; n < 3; ++n)
      EXPECT_NEAR(kTwoPi * f[n], row.omega_bar[n], 1e-4 * row.omega_bar[n])
          << "lambda " << row.lambda << " mode " << n + 1;
  }
}

}  // namespace
}  // namespace rotorbeam
