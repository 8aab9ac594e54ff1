// Equilibria that must be found, or refused: a blade hanging from a free flap hinge at rest,
// states beyond the beam's small strains, the branch of a Campbell sweep against single
// solves, the stability of an equilibrium, and Newton's stopping test over the mesh.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/bmodes_import.h"
#include "rotorbeam/io/case_reader.h"
#include "support/sanitized.h"
#include "support/test_cases.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

constexpr double kG = 9.81;

std::string Source(const std::string& path) { return testing::SourcePath(path); }

// A uniform 5 m blade (10 kg/m) on a free flap hinge at 0.3 m, gravity along -z.
testing::UniformBeam HangingBlade() {
  testing::UniformBeam b;
  b.length = 5.0;
  b.I00 = 10.0;
  b.EA = 4.0e8;
  b.EI_flap = 2.0e5;
  b.EI_lag = 4.0e6;
  b.GJ = 1.5e5;
  b.I20 = 0.25;
  b.I02 = 0.01;
  b.elements = 20;
  return b;
}

Case HangingBladeCase(double omega = 0.0) {
  Case c = testing::UniformBeamCase(HangingBlade(), omega);
  c.rotor.gravity = Eigen::Vector3d(0, 0, -kG);
  c.root = {testing::Offset(0.3), testing::Hinge(HingeAxis::flap)};
  return c;
}

// At rest the free hinge's moment is stationary at the horizontal blade (its tangent is
// singular there): the blade hangs, flap -90 deg, stretched by its own weight,
// u_tip = m g L^2 / (2 EA).
TEST(Equilibrium, AnArticulatedBladeAtRestHangsFromItsFreeFlapHinge) {
  const Model m = BuildModel(HangingBladeCase());
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  ASSERT_TRUE(eq.converged) << eq.message;
  const EquilibriumSummary s = Summarize(m, eq);
  EXPECT_NEAR(s.hinges_deg.at("flap_deg"), -90.0, 1e-6);
  const testing::UniformBeam b = HangingBlade();
  const Eigen::Vector3d tip = TipDisplacement(m, eq.q);
  const double stretch = b.I00 * kG * b.length * b.length / (2 * b.EA);
  EXPECT_NEAR(tip(0), stretch, 1e-3 * stretch);
  EXPECT_LT(tip.tail<2>().norm(), 1e-3 * stretch);
}

TEST(Equilibrium, HingeAnglesAreReportedInMinus180To180) {
  const double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(WrapAngleDeg(pi), 180.0);
  EXPECT_DOUBLE_EQ(WrapAngleDeg(-pi), 180.0);
  EXPECT_DOUBLE_EQ(WrapAngleDeg(3 * pi), 180.0);
  EXPECT_NEAR(WrapAngleDeg(-1.5 * pi), 90.0, 1e-12);
  EXPECT_NEAR(WrapAngleDeg(-0.5 * pi + 2e5 * pi), -90.0, 1e-8);
  EXPECT_DOUBLE_EQ(WrapAngleDeg(0.25), 0.25 * 180 / pi);
}

// A soft beam spun fast: Newton converges, but the root is stretched by m Omega^2 L^2 / 2 /
// EA = 2.5%, where the element's small-strain energy is no model: rejected, the element
// named.
TEST(Equilibrium, AStrainBeyondTheBeamModelIsNotAnEquilibrium) {
  testing::UniformBeam b = testing::NondimensionalCantilever(10);
  b.EA = 2.0e5;
  const Model m = BuildModel(testing::UniformBeamCase(b));
  const EquilibriumResult eq = SolveEquilibrium(m, 100.0);
  EXPECT_FALSE(eq.converged);
  EXPECT_NE(eq.message.find("element 1 (s = 0 to 0.1 m)"), std::string::npos) << eq.message;
  EXPECT_NE(eq.message.find("axial strain 2.4"), std::string::npos) << eq.message;
  // the same blade slower (0.4% at the root) is accepted
  EXPECT_TRUE(SolveEquilibrium(m, 40.0).converged);
}

TEST(Equilibrium, AnElementTurnedOverIsOutsideTheModel) {
  const Model m = BuildModel(testing::UniformBeamCase(testing::NondimensionalCantilever(10)));
  EXPECT_EQ(CheckBeamValidity(m, Eigen::VectorXd::Zero(m.free_dofs())), "");
  // element 4's end B (node 4) pushed back behind its end A: its chord points inboard
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.free_dofs());
  for (int node = 4; node <= 10; ++node) q(Model::NodeOffset(node) - kNodeDofs) = -0.2;
  const std::string why = CheckBeamValidity(m, q);
  EXPECT_NE(why.find("element 4 (s = 0.3 to 0.4 m) has turned over"), std::string::npos) << why;
}

// Each speed of a sweep is on the branch that a solve at that speed alone finds: the same
// modes (frequency and damping ratio of each branch among a single solve's modes).
void ExpectSweepOnTheSingleSolveBranch(const Case& c, const std::vector<double>& omega,
                                       int count) {
  const Model m = BuildModel(c);
  const CampbellResult r = SolveCampbell(m, omega, count);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.instability.size(), omega.size());
  for (size_t k = 0; k < omega.size(); ++k) {
    const EquilibriumResult eq = SolveEquilibrium(m, omega[k]);
    ASSERT_TRUE(eq.converged) << eq.message;
    const ModesResult modes = SolveModes(m, eq.q, omega[k], count + 2);
    ASSERT_TRUE(modes.ok) << modes.message;
    EXPECT_EQ(r.instability[k], modes.instability) << "omega " << omega[k];
    EXPECT_TRUE(modes.stable) << "omega " << omega[k] << ": " << modes.instability;
    for (const CampbellBranch& br : r.branches) {
      double best = std::numeric_limits<double>::infinity();
      for (const Mode& mode : modes.modes) {
        best = std::min(best, std::abs(mode.frequency_hz - br.frequency_hz[k]) /
                                      std::max(mode.frequency_hz, 1e-3) +
                                  std::abs(mode.damping_ratio - br.damping_ratio[k]));
      }
      EXPECT_LT(best, 1e-6) << br.label << " at omega " << omega[k] << ": "
                            << br.frequency_hz[k] << " Hz, damping ratio "
                            << br.damping_ratio[k];
    }
  }
}

// At low speed the flap angle under gravity goes as 1 / Omega^2 (-41 deg at 2 rad/s, -10 at
// 4): an extrapolation of the last three equilibria overshoots it.
TEST(Equilibrium, CampbellSweepOfAFreeFlapHingeUnderGravityStaysOnTheBranch) {
  std::vector<double> omega;
  for (int i = 0; i < 10; ++i) omega.push_back(2.0 + 2.0 * i);
  ExpectSweepOnTheSingleSolveBranch(HangingBladeCase(), omega, 3);
}

TEST(Equilibrium, CampbellSweepsOfHingedBladesWithSpringsStayOnTheBranch) {
  ExpectSweepOnTheSingleSolveBranch(ReadCaseFile(Source("cases/articulated_rotor.yaml")),
                                    {0.0, 4.0, 8.0, 12.0, 16.0, 20.0, 24.0, 28.0}, 3);
  ExpectSweepOnTheSingleSolveBranch(testing::ArticulatedBladeCase(),
                                    {0.0, 8.0, 16.0, 24.0, 32.0, 40.0}, 3);
}

// An undamped blade in vacuum is neutrally stable: a gyroscopic, conservative system. The
// example blade (twisted, offsets) at 25 and 30 rad/s has roots with real parts of 1e-6 to
// 3e-6 of their size (0.00045 1/s at 23.6 Hz), which the modes reported as flutter: they are
// what the tangent's small skew part K_a (the complemented S's first-order projection about
// the deformed state) gives, the first-order shift -x^H K_a x / x^H (2 lambda M + D) x,
// which they equal to 1e-3 of themselves (perturbation theory against the eigen-solution).
TEST(Equilibrium, AnUndampedBladeIsNotReportedFlutteringByItsTangentsAsymmetry) {
  const Model m = BuildModel(ReadCaseFile(Source("cases/twisted_blade.yaml")));
  for (const double omega : {25.0, 30.0}) {
    const EquilibriumResult eq = SolveEquilibrium(m, omega);
    ASSERT_TRUE(eq.converged) << eq.message;
    const ModesResult modes = SolveModes(m, eq.q, omega, 10);
    ASSERT_TRUE(modes.ok) << modes.message;
    EXPECT_TRUE(modes.stable) << omega << ": " << modes.instability;
    const Linearization lin = Linearize(m, eq.q, SteadyDrive(m, omega));
    const Eigen::MatrixXd K = lin.K, D = lin.D, M = lin.M;
    const Eigen::MatrixXd Ka = 0.5 * (K - K.transpose());
    double largest = 0;
    for (const Mode& mode : modes.modes) {
      if (mode.rigid) continue;
      const Eigen::VectorXcd& x = mode.shape;
      const std::complex<double> l = mode.lambda;
      const std::complex<double> shift =
          -x.dot(Ka.cast<std::complex<double>>() * x) /
          x.dot((2.0 * l * M.cast<std::complex<double>>() + D.cast<std::complex<double>>()) * x);
      EXPECT_NEAR(l.real(), shift.real(), 1e-3 * std::abs(shift) + 1e-12 * std::abs(l))
          << omega << " rad/s, " << mode.frequency_hz << " Hz";
      largest = std::max(largest, l.real() / std::abs(l));
    }
    EXPECT_GT(largest, 1e-6) << "the case no longer has the asymmetry this test is about";
  }
}

// The blade standing up on its free hinge is an equilibrium too, an inverted pendulum:
// lambda = +sqrt(m g r_cg / I) = sqrt(3 g / (2 L)) for the uniform blade from the hinge
// (the section rotary inertia, I20 = 0.25 kg m beside m L^2 / 3 = 417 kg m^2, moves it by
// 1e-3). Hanging, the same is its pendulum frequency.
TEST(Equilibrium, TheInvertedBladeIsUnstableTheHangingOneStable) {
  const Model m = BuildModel(HangingBladeCase());
  const double pendulum = std::sqrt(3 * kG / (2 * HangingBlade().length));
  Eigen::VectorXd up = Eigen::VectorXd::Zero(m.free_dofs());
  up(m.HingeIndex(0)) = std::numbers::pi / 2;
  const EquilibriumResult inverted = SolveEquilibrium(m, 0.0, {}, &up);
  ASSERT_TRUE(inverted.converged) << inverted.message;
  EXPECT_NEAR(Summarize(m, inverted).hinges_deg.at("flap_deg"), 90.0, 1e-6);
  const ModesResult unstable = SolveModes(m, inverted.q, 0.0, 3);
  ASSERT_TRUE(unstable.ok) << unstable.message;
  EXPECT_FALSE(unstable.stable);
  EXPECT_NE(unstable.instability.find("real positive eigenvalue"), std::string::npos)
      << unstable.instability;
  bool found = false;
  for (const Mode& mode : unstable.modes)
    found = found || std::abs(mode.lambda - pendulum) < 2e-3 * pendulum;
  EXPECT_TRUE(found) << "the growing mode";

  const EquilibriumResult hanging = SolveEquilibrium(m, 0.0);
  ASSERT_TRUE(hanging.converged) << hanging.message;
  const ModesResult stable = SolveModes(m, hanging.q, 0.0, 3);
  ASSERT_TRUE(stable.ok) << stable.message;
  EXPECT_TRUE(stable.stable) << stable.instability;
  EXPECT_NEAR(stable.modes.front().frequency_hz, pendulum / (2 * std::numbers::pi),
              2e-3 * pendulum);
}

// Newton's stopping test over the mesh, on the blade of BModes' certification test 1 (33 m,
// 60 rpm, twisted, offsets, a stiff root section) and on a uniform blade of its sections at
// 2% span: each mesh converges, its residual at or below the round-off that the tangent's
// terms allow (which grows with the stiffness per element, 12 EI / L^2: 1e-6 N at 100
// elements, 1e-2 N at 2000), and the tip converges with the mesh.
struct MeshRun {
  int elements, iterations;
  double residual;
  Eigen::Vector3d tip;
};

std::vector<MeshRun> OverTheMesh(Case c) {
  std::vector<MeshRun> runs;
  // Under the sanitizers (50 to 100 times the Release cost) the meshes up to 500 elements:
  // the same assertions; the Release pass runs them all.
  const std::vector<int> meshes = testing::kSanitized ? std::vector<int>{100, 200, 500}
                                                      : std::vector<int>{100, 200, 500, 1000, 2000};
  for (int elements : meshes) {
    c.blade.mesh = {.elements = elements, .nodes_s = {}};
    const Model m = BuildModel(c);
    const EquilibriumResult eq = SolveEquilibrium(m, c.rotor.omega);
    EXPECT_TRUE(eq.converged) << elements << " elements: " << eq.message;
    runs.push_back({elements, eq.iterations, eq.residual, TipDisplacement(m, eq.q)});
    std::cout << fmt::format("{}: {:5d} elements, {:2d} iterations, residual {:.3e} N\n", c.name,
                             elements, eq.iterations, eq.residual);
  }
  // the tip deflection (0.2 m of lag on the certification blade) to 1e-5 from 200 elements
  for (const MeshRun& r : runs) {
    if (r.elements < 200) continue;
    EXPECT_LT((r.tip - runs.back().tip).norm(), 1e-5 * runs.back().tip.norm()) << r.elements;
  }
  return runs;
}

TEST(Equilibrium, NewtonConvergesOnFineMeshesOfTheBModesCertificationBlade) {
  const Case cert = MakeCaseFromBModes(
      ReadBModesBlade(Source("src/rotorbeam/io/test/bmodes_certtest/Test01_nonunif_blade.bmi")));
  for (const MeshRun& r : OverTheMesh(cert)) {
    // Newton's own path, not the stopping test: on 2000 elements the full load fails after
    // five iterations and the continuation's steps take five to six each (22 in all with the
    // BModes import's 96-element subdivision of this blade's sections). The bound records
    // that count, so that a regression shows; a count independent of the mesh needs a better
    // Newton path, not a better stopping test.
    EXPECT_LE(r.iterations, 25) << r.elements;
    EXPECT_LT(r.residual, 0.1) << r.elements;
  }
  Case uniform = cert;
  uniform.name = "uniform";
  uniform.blade.axis = {cert.blade.axis.front(), cert.blade.axis.back()};
  for (AxisPoint& p : uniform.blade.axis) p.twist_deg = 0;
  SectionStation st = cert.blade.sections[1];
  st.s = 0;
  uniform.blade.sections = {st, st};
  uniform.blade.sections.back().s = uniform.blade.axis.back().position.norm();
  for (const MeshRun& r : OverTheMesh(uniform)) EXPECT_LE(r.iterations, 8) << r.elements;
}

}  // namespace
}  // namespace rotorbeam
