// The rotor on a hub support (`hub.support`), integrated as one system by `simulate`:
// an unbalanced rotor's whirl against the forced response of a mass on isotropic springs,
// and the energy balance of the coupled rotor (total energy less the drive's work).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rotorbeam/analysis/rotor_system.h"
#include "rotorbeam/analysis/simulation.h"
#include "support/sanitized.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

std::vector<SimulationSample> Record(const Model& m, const SimulationOptions& o) {
  std::vector<SimulationSample> out;
  const SimulationResult r = Simulate(m, o, [&](const SimulationSample& s) { out.push_back(s); });
  EXPECT_TRUE(r.ok) << r.message;
  return out;
}

// A blade so stiff that it is rigid (its lowest bending frequency is ~100 times the
// support's), 2 m long, 1 kg/m, clamped at the hub centre, at 20 rad/s.
constexpr double kOmega = 20.0, kLength = 2.0, kMassPerLength = 1.0;
Case RigidBladeCase() {
  testing::UniformBeam b;
  b.length = kLength;
  b.I00 = kMassPerLength;
  b.EA = 1e12;
  b.EI_flap = b.EI_lag = 1e10;
  b.GJ = 1e8;
  b.I20 = b.I02 = 1e-4;
  b.elements = 4;
  return testing::UniformBeamCase(b, kOmega);
}

// An unbalanced rotor on an undamped isotropic support (mass m_s, springs k): a resultant
// centrifugal force F turning with blade 1 makes the hub a mass m on springs k under a
// rotating force, m x'' + k x = F cos(Omega t), m y'' + k y = F sin(Omega t). From the static
// state at t = 0 (x = F/k, at rest):
//   x = A cos(Omega t) + (F/k - A) cos(w t),  y = A sin(Omega t) - A (Omega/w) sin(w t),
// A = F / (k - m Omega^2), w^2 = k/m. The support's coordinates are exact (a sliding joint
// has no geometric nonlinearity), so the difference is the integrator's phase error,
// (w h)^2/12 per radian: 5 periods at 400 steps each leave ~1e-3 of the amplitude, held to
// 5e-3. Returns the record.
std::vector<SimulationSample> ExpectWhirl(const Case& c, double m, double F, double k) {
  const Model model = BuildModel(c);
  const double w = std::sqrt(k / m), A = F / (k - m * kOmega * kOmega);
  SimulationOptions o;
  o.rho_inf = 1.0;
  const double period = 2 * std::numbers::pi / w;
  o.dt = period / 400;
  o.t_end = 5 * period;
  const std::vector<SimulationSample> rec = Record(model, o);
  EXPECT_EQ(rec.front().support.size(), 2);
  double error = 0;
  for (const SimulationSample& s : rec) {
    const double x = A * std::cos(kOmega * s.t) + (F / k - A) * std::cos(w * s.t);
    const double y = A * std::sin(kOmega * s.t) - A * (kOmega / w) * std::sin(w * s.t);
    error = std::max({error, std::abs(s.support(0) - x), std::abs(s.support(1) - y)});
  }
  EXPECT_NEAR(rec.front().support(0), F / k, 1e-6 * F / k);  // the static start
  EXPECT_LT(error, 5e-3 * std::abs(A));
  return rec;
}

// One rigid blade: its centrifugal force F = m_b Omega^2 L/2 turns with it, m = m_s + m_b.
// And the energy less the drive's work: the trapezoidal rule's O(h^2) error of it (halving h
// quarters it), 1e-4 of the drive's work at these steps, held to 2e-4.
TEST(HubSupport, AnUnbalancedRotorWhirlsAsAMassOnSpringsUnderARotatingForce) {
  const double m_s = 98.0, k = 1.0e5, m_b = kMassPerLength * kLength;
  Case c = RigidBladeCase();
  c.support = {{SupportDirection::x, m_s, k, 0.0}, {SupportDirection::y, m_s, k, 0.0}};
  const std::vector<SimulationSample> rec =
      ExpectWhirl(c, m_s + m_b, m_b * kOmega * kOmega * kLength / 2, k);
  double range = 0;  // the drive feeds the whirl
  for (const SimulationSample& s : rec)
    range = std::max(range, std::abs(s.blades[0].drive_work));
  EXPECT_GT(range, 0.0);
  for (const SimulationSample& s : rec)
    EXPECT_NEAR(s.EnergyLessDriveWork(), rec.front().EnergyLessDriveWork(), 2e-4 * range) << s.t;
}

// Dissimilar blades: three rigid blades on the isotropic support, blade 1 heavier by dm per
// metre (a blade change of its sections' mass). Their centrifugal forces cancel but for the
// excess, F = dm L Omega^2 L/2 along blade 1: the unbalanced rotor's whirl with
// m = m_s + 3 m_b + dm L.
TEST(HubSupport, AHeavierBladeWhirlsTheRotorAsItsExcessMass) {
  const double m_s = 94.0, k = 1.0e5, dm = 0.5;
  Case c = RigidBladeCase();
  c.rotor.blades = 3;
  c.support = {{SupportDirection::x, m_s, k, 0.0}, {SupportDirection::y, m_s, k, 0.0}};
  Case heavy = c;
  for (SectionStation& st : heavy.blade.sections) st.I00 += dm;
  c.blade_changes = {{0, {{"blade.sections[*].I00", "1.5"}}}};
  c.changed_blades = {heavy};
  ASSERT_FALSE(BuildModel(c).identical_blades());
  ExpectWhirl(c, m_s + 3 * kMassPerLength * kLength + dm * kLength,
              dm * kLength * kOmega * kOmega * kLength / 2, k);
}

// Three articulated blades (flap, lag and pitch hinges with springs, a rigid body) on an
// undamped support in all five directions, at constant speed, with gravity in the rotor plane
// (a wind turbine's): from the static state at t = 0 each blade's weight turns with it, a
// 1/rev load that sets blades and support moving. The energy of blades and support less the
// drive's work is constant; measured 1.5e-7 of the work over 0.5 s (15 000 steps of 0.5 ms
// would pile up Newton's tolerance, 1e-8 of each step's change, to ~1e-6 at most), held to
// 1e-5. The load is smooth: a pulse would excite elastic modes far above 1/h, whose share of
// the drive's power the trapezoidal sum of its work does not resolve.
TEST(HubSupport, TheCoupledRotorsEnergyChangesByTheDrivesWork) {
  Case c = testing::ArticulatedBladeCase(30.0);
  c.rotor.blades = 3;
  c.rotor.gravity = Eigen::Vector3d(-9.81, 0, 0);
  c.model.structural_damping = {};
  for (RootStep& s : c.root) s.damping = 0.0;
  c.blade.mesh.elements = 4;
  c.support = {{SupportDirection::x, 40.0, 2.0e5, 0.0},
               {SupportDirection::y, 55.0, 1.5e5, 0.0},
               {SupportDirection::z, 60.0, 4.0e5, 0.0},
               {SupportDirection::roll, 3.0, 8.0e4, 0.0},
               {SupportDirection::pitch, 4.0, 6.0e4, 0.0}};
  const Model model = BuildModel(c);
  SimulationOptions o;
  o.rho_inf = 1.0;
  o.dt = 5e-4;
  o.t_end = testing::kSanitized ? 0.1 : 0.5;
  const std::vector<SimulationSample> rec = Record(model, o);
  ASSERT_FALSE(rec.empty());
  double work = 0, support = 0;
  for (const SimulationSample& s : rec) {
    for (const BladeSample& b : s.blades) work = std::max(work, std::abs(b.drive_work));
    support = std::max(support, s.support.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(work, 1.0);        // [J]
  EXPECT_GT(support, 1e-3);    // [m, rad]: the support moves
  const double e0 = rec.front().EnergyLessDriveWork();
  double drift = 0;
  for (const SimulationSample& s : rec) drift = std::max(drift, std::abs(s.EnergyLessDriveWork() - e0));
  EXPECT_LT(drift, 1e-5 * work);
}

// The rotor's static state on its support: the hub sinks on its vertical spring under the
// weight of the support's mass and of every blade and its chain, z = -(m_s + N m) g / k_z,
// and, the rotor being symmetric, does not move in the plane nor tilt (to round-off). The
// blades hang from their flap hinges as on a fixed hub: a translation of the hub does not
// change their static equations.
TEST(HubSupport, TheStaticDeflectionIsTheRotorsWeightOnTheVerticalSpring) {
  Case c = testing::ArticulatedBladeCase(30.0);
  c.rotor.blades = 4;
  const double m_s = 60.0, k_z = 4.0e5;
  c.support = {{SupportDirection::x, 40.0, 2.0e5, 0.0},
               {SupportDirection::z, m_s, k_z, 0.0},
               {SupportDirection::roll, 3.0, 8.0e4, 0.0}};
  const Model model = BuildModel(c);
  const EquilibriumResult eq = SolveReportedEquilibrium(model, 30.0, {});
  ASSERT_TRUE(eq.converged) << eq.message;
  double blade = model.blade_mass;
  for (const ChainBody& b : model.chain.bodies) blade += b.spec.mass;
  const double z = (m_s + 4 * blade) * c.rotor.gravity(2) / k_z;
  EXPECT_NEAR(eq.q(model.SupportIndex(1)), z, 1e-9 * std::abs(z));
  EXPECT_NEAR(eq.q(model.SupportIndex(0)), 0.0, 1e-12);
  EXPECT_NEAR(eq.q(model.SupportIndex(2)), 0.0, 1e-12);
  const EquilibriumResult fixed = SolveEquilibrium(model, 30.0);
  EXPECT_LT((eq.q.head(model.free_dofs()) - fixed.q).lpNorm<Eigen::Infinity>(), 1e-10);
}

}  // namespace
}  // namespace rotorbeam
