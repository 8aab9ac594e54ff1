// Time integration (simulate): the spin-up maneuver with and without geometric stiffness,
// conservation of the Jacobi integral, and the free response against the eigen-analysis.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/io/case_reader.h"
#include "support/sanitized.h"
#include "support/test_cases.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

using testing::SourceDir;

struct Record {
  std::vector<double> t;
  std::vector<BladeSample> blade;
};

Record Integrate(const Model& m, const SimulationOptions& o, SimulationResult* r) {
  Record rec;
  *r = Simulate(m, o, [&](const SimulationSample& s) {
    rec.t.push_back(s.t);
    rec.blade.push_back(s.blades.front());
  });
  return rec;
}

// Kane, Ryan and Banerjee (1987): with the geometric stiffness the in-plane tip deflection
// stays bounded during the spin-up and the beam settles at the final speed; the linear
// floating-frame model (no geometric stiffness) diverges because the final speed is above the
// beam's first bending frequency at rest.
TEST(Simulation, SpinUpStaysBoundedWithGeometricStiffnessAndDivergesWithout) {
  // The longest simulation test (40 s under the sanitizers), on the same code as the others:
  // left to the Release pass.
  if (testing::kSanitized) GTEST_SKIP() << "20 s of spin-up: run in the Release pass only";
  Case c = ReadCaseFile(SourceDir() + "/cases/spin_up.yaml");
  SimulationOptions o;
  o.from_equilibrium = false;
  o.t_end = 20.0;
  o.dt = 0.01;
  SimulationResult r;
  const Record stiff = Integrate(BuildModel(c), o, &r);
  ASSERT_TRUE(r.ok) << r.message;
  double peak = 0, after = 0;
  for (size_t i = 0; i < stiff.t.size(); ++i) {
    const double uy = std::abs(stiff.blade[i].tip_displacement(1));
    peak = std::max(peak, uy);
    if (stiff.t[i] > 16.0) after = std::max(after, uy);
  }
  // Kane et al.'s figure: about 0.55 m at t ~ 7 s, back to ~0 at the end of the ramp.
  EXPECT_GT(peak, 0.4);
  EXPECT_LT(peak, 0.7);
  EXPECT_LT(after, 0.02 * peak);

  c.model.geometric_stiffness = false;
  o.t_end = 11.0;
  const Record linear = Integrate(BuildModel(c), o, &r);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(std::abs(linear.blade.back().tip_displacement(1)), 1000 * peak);
}

// During the spin-up the hub's speed changes, so neither the energy nor the Jacobi integral
// is conserved: the energy T + V grows by the drive's work, the integral of omega times the
// drive torque (the spin's row of the equations). Over the ramp's first 6 s (to 60 % of
// the final speed) T + V - W stays within 1e-4 of W (measured 3.5e-6): the trapezoidal
// rule's O(h^2) error at 100 steps per second, on a smooth load. A drive torque missing a
// term (a rigid body's, gravity's) would show at once: the work is 680 J.
TEST(Simulation, TheEnergyOfASpinUpIsTheDrivesWork) {
  const Case c = ReadCaseFile(SourceDir() + "/cases/spin_up.yaml");
  SimulationOptions o;
  o.from_equilibrium = false;
  o.rho_inf = 1.0;
  o.t_end = testing::kSanitized ? 2.0 : 6.0;
  o.dt = 0.01;
  SimulationResult r;
  const Record rec = Integrate(BuildModel(c), o, &r);
  ASSERT_TRUE(r.ok) << r.message;
  const double work = rec.blade.back().drive_work;
  EXPECT_GT(work, 0.0);
  double drift = 0;
  for (const BladeSample& b : rec.blade)
    drift = std::max(drift, std::abs(b.energy.kinetic + b.energy.potential() - b.drive_work));
  EXPECT_LT(drift, 1e-4 * work);
}

// A free vibration of the undamped articulated blade (hinges with springs, a rigid body,
// gravity along the shaft) at rotor speed omega after a tip pulse: the Jacobi integral
// T2 + V - T0 at every output time, 1000 periods of the lowest mode, relative to the
// vibration's energy. The integrator is generalized-alpha with rho_inf = 1, the trapezoidal
// rule, which conserves the energy of linear systems exactly.
struct EnergyRun {
  double vibration = 0;  // J after the pulse less J at the equilibrium [J]
  double drift = 0;      // largest |J(t) - J(after the pulse)| [J]
  double damping_ratio = 0;  // of the lowest mode, from the eigen-analysis
};

// The record's length in periods of the lowest mode: 1000, under the sanitizers 50 (dev.sh).
constexpr int kPeriods = testing::kSanitized ? 50 : 1000;

// Springs between the hub and the chain's frames, without dampers: a pitch link with a
// force table (a stiffening spring) from the hub to the frame after the pitch hinge, and a
// bushing from the hub to the frame after the lag hinge.
void AddForceElementSprings(Case* c) {
  c->root[3].name = "cuff";
  c->root[5].name = "horn";
  ForceElementSpec link;
  link.from = testing::AtFrame(-1, Eigen::Vector3d(0.3, 0.1, -0.2));
  link.to = testing::AtFrame(5, Eigen::Vector3d(0.0, 0.1, 0.0));
  link.elastic.table = {{-1e-3, -2.0e3}, {0.0, 0.0}, {1e-3, 3.0e3}, {2e-3, 8.0e3}};
  ForceElementSpec bushing;
  bushing.type = ForceElementSpec::Type::bushing;
  bushing.from = testing::AtFrame(-1, Eigen::Vector3d(0.25, 0.01, 0.0));
  bushing.to = testing::AtFrame(3, Eigen::Vector3d::Zero());
  bushing.stiffness << 1e5, 2e5, 3e5, 2e3, 3e3, 4e3;
  c->force_elements = {link, bushing};
}

EnergyRun FreeVibration(double omega, double force, bool gravity, bool force_elements = false) {
  Case c = testing::ArticulatedBladeCase(omega);
  if (force_elements) AddForceElementSprings(&c);
  if (!gravity) c.rotor.gravity.setZero();
  c.model.structural_damping = {};
  for (RootStep& s : c.root) s.damping = 0.0;
  c.blade.mesh.elements = 4;
  const Model unloaded = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(unloaded, omega);
  EXPECT_TRUE(eq.converged);
  const ModesResult modes = SolveModes(unloaded, eq.q, omega, 1);
  EXPECT_TRUE(modes.ok);
  const double period = 1 / modes.modes.front().frequency_hz;
  ExternalLoad tip;
  tip.s = unloaded.axis_length;
  tip.force = Eigen::Vector3d(0, 0.5, 1.0) * force;
  tip.time.type = TimeFunction::Type::pulse;
  tip.time.start = period;  // after the start, so that the equilibrium is the unloaded one
  tip.time.duration = 0.25 * period;
  c.blade.loads.push_back(tip);
  const Model m = BuildModel(c);
  SimulationOptions o;
  o.rho_inf = 1.0;
  o.dt = period / 16;
  o.t_end = (kPeriods + 2) * period;
  SimulationResult r;
  const Record rec = Integrate(m, o, &r);
  EXPECT_TRUE(r.ok) << r.message;
  const size_t after = 2 * 16;
  EnergyRun out;
  const double j_after = rec.blade[after].energy.jacobi();
  out.vibration = j_after - rec.blade.front().energy.jacobi();
  for (size_t i = after; i < rec.t.size(); ++i)
    out.drift = std::max(out.drift, std::abs(rec.blade[i].energy.jacobi() - j_after));
  out.damping_ratio = modes.modes.front().damping_ratio;
  return out;
}

TEST(Simulation, EnergyIsConservedOverAThousandPeriodsAtRest) {
  // At rest the Jacobi integral is the total energy T + V. What is left is the integrator's
  // and Newton's (tolerance 1e-10 m per step) error: bounded, far below 1e-4.
  const EnergyRun e = FreeVibration(0.0, 1.0, false);
  EXPECT_GT(e.vibration, 0.0);
  EXPECT_LT(e.drift, 1e-4 * e.vibration);
}

TEST(Simulation, EnergyIsConservedWithForceElementSprings) {
  // The same with a pitch link and a bushing: their potentials are in V, their forces the
  // gradients of them; the pulse stretches the link into its table's stiffer segments.
  const EnergyRun e = FreeVibration(0.0, 1.0, false, true);
  EXPECT_GT(e.vibration, 0.0);
  EXPECT_LT(e.drift, 1e-4 * e.vibration);
}

TEST(Simulation, JacobiIntegralIsConservedOverAThousandPeriodsInRotation) {
  // In rotation the formulation itself is very slightly non-conservative: the centrifugal
  // loads of the offset section masses, rotated exactly by T(r_I) but projected with the
  // linear S_rot, have a tangent that is not exactly symmetric, which the eigen-analysis
  // shows as a damping ratio of order 1e-7..1e-6 in undamped cases. Over 1000 periods that is
  // an energy change of about 4 pi 1000 |zeta|, under 1 %. The sanitized pass's 50 periods
  // would not show it: there the bounded oscillation of the energy is larger than the drift.
  if (testing::kSanitized) GTEST_SKIP() << "needs 1000 periods: run in the Release pass only";
  const EnergyRun e = FreeVibration(40.0, 40.0, true);
  EXPECT_GT(e.vibration, 0.0);
  EXPECT_LT(std::abs(e.damping_ratio), 1e-6);
  EXPECT_LT(e.drift, 0.01 * e.vibration);
  EXPECT_LT(e.drift, 2 * (4 * std::numbers::pi * kPeriods * std::abs(e.damping_ratio)) * e.vibration +
                         1e-4 * e.vibration);
}

// The peak of |X(f)| of a Hann-windowed record near f0, refined by a parabola through the
// log magnitudes of the three bins around the largest (a discrete Fourier sum at the bins).
double SpectralPeak(const std::vector<double>& x, double dt, double f_lo, double f_hi) {
  const size_t n = x.size();
  const double df = 1 / (n * dt);
  auto magnitude = [&](double f) {
    std::complex<double> sum = 0;
    for (size_t i = 0; i < n; ++i) {
      const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / (n - 1));
      sum += w * x[i] * std::exp(std::complex<double>(0, -2 * std::numbers::pi * f * i * dt));
    }
    return std::abs(sum);
  };
  long best = -1;
  double best_mag = -1;
  for (long k = std::lround(f_lo / df); k <= std::lround(f_hi / df); ++k) {
    const double m = magnitude(k * df);
    if (m > best_mag) best_mag = m, best = k;
  }
  const double a = std::log(magnitude((best - 1) * df)), b = std::log(best_mag),
               c = std::log(magnitude((best + 1) * df));
  return (best + 0.5 * (a - c) / (a - 2 * b + c)) * df;
}

// After a small tip pulse, the free response of the rotating twisted blade: the spectral
// peaks of the flap and lag tip motion at the eigen-analysis' first flap and lag frequencies
// (the 1 %: the record of 40 periods resolves the peak to ~0.1 %, the trapezoidal
// rule's period error at 40 steps per period is ~0.2 %).
TEST(Simulation, FreeResponseShowsTheFrequenciesOfTheEigenAnalysis) {
  Case c = ReadCaseFile(SourceDir() + "/cases/twisted_blade.yaml");
  c.rotor.blades = 1;
  c.blade.mesh.elements = testing::kSanitized ? 4 : 10;  // the same check, fewer DOFs per step
  ExternalLoad tip;
  tip.s = BuildModel(c).axis_length;
  tip.force = Eigen::Vector3d(0, 50.0, 50.0);
  tip.time.type = TimeFunction::Type::pulse;
  tip.time.start = 0.01;
  tip.time.duration = 0.01;
  c.blade.loads.push_back(tip);
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, c.rotor.omega);
  ASSERT_TRUE(eq.converged);
  const ModesResult modes = SolveModes(m, eq.q, c.rotor.omega, 6);
  ASSERT_TRUE(modes.ok);
  const double f_flap = FrequenciesOfType(modes, ModeType::flap).at(0);
  const double f_lag = FrequenciesOfType(modes, ModeType::lag).at(0);
  SimulationOptions o;
  o.dt = 1 / (40 * std::max(f_flap, f_lag));
  o.t_end = 40 / std::min(f_flap, f_lag);
  o.rho_inf = 1.0;
  SimulationResult r;
  const Record rec = Integrate(m, o, &r);
  ASSERT_TRUE(r.ok) << r.message;
  std::vector<double> flap, lag;
  const SpanBasis b = SpanBasisAt(m, m.element_count() - 1);
  for (size_t i = 0; i < rec.t.size(); ++i) {
    if (rec.t[i] < 0.03) continue;
    flap.push_back(b.flap.dot(rec.blade[i].tip_displacement));
    lag.push_back(b.lag.dot(rec.blade[i].tip_displacement));
  }
  EXPECT_NEAR(SpectralPeak(flap, o.dt, 0.8 * f_flap, 1.2 * f_flap), f_flap, 0.01 * f_flap);
  EXPECT_NEAR(SpectralPeak(lag, o.dt, 0.8 * f_lag, 1.2 * f_lag), f_lag, 0.01 * f_lag);
}

}  // namespace
}  // namespace rotorbeam
