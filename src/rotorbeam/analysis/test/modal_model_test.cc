// The modal reduced model (modal_model.h) against the full nonlinear simulation and the
// full model's own functions, the energy of its undamped form, and its input checks.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "rotorbeam/analysis/blade_energy.h"
#include "rotorbeam/analysis/modal_model.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/simulation.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

constexpr double kOmega = 40.0;  // [rad/s]

// The articulated test blade (three hinges with springs, a lag damper, a rigid body,
// structural damping, gravity along the shaft) on a coarse mesh, a small tip pulse.
Model PulsedBlade(double force, bool damped = true) {
  Case c = testing::ArticulatedBladeCase(kOmega);
  c.blade.mesh.elements = 4;
  if (!damped) {
    c.model.structural_damping = {};
    for (RootStep& s : c.root) s.damping = 0.0;
  }
  ExternalLoad tip;  // a pulse at the tip
  tip.s = BuildModel(c).axis_length;
  tip.force = Eigen::Vector3d(0, 0.5, 1.0) * force;
  tip.time.type = TimeFunction::Type::pulse;
  tip.time.start = 0.002;
  tip.time.duration = 0.01;
  c.blade.loads.push_back(tip);
  return BuildModel(c);
}

std::vector<BladeSample> Integrate(const Model& m, const SimulationOptions& o,
                                   const ModalModel* modal) {
  std::vector<BladeSample> out;
  const auto sink = [&](const SimulationSample& s) { out.push_back(s.blades.front()); };
  const SimulationResult r = modal ? SimulateModal(m, *modal, o, sink) : Simulate(m, o, sink);
  EXPECT_TRUE(r.ok) << r.message;
  return out;
}

ModalModel Reduce(const Model& m, int modes) {
  ModalOptions mo;
  mo.modes = modes;
  const ModalModel modal = BuildModalModel(m, mo);
  EXPECT_TRUE(modal.ok) << modal.message;
  return modal;
}

// The largest difference of the tip displacement histories, relative to the largest motion
// of the full model's tip away from its equilibrium.
double TipError(const std::vector<BladeSample>& full, const std::vector<BladeSample>& modal) {
  double err = 0, motion = 0;
  for (size_t i = 0; i < full.size(); ++i) {
    err = std::max(err, (full[i].tip_displacement - modal[i].tip_displacement).norm());
    motion = std::max(motion, (full[i].tip_displacement - full[0].tip_displacement).norm());
  }
  return err / motion;
}

// A small tip pulse (10 N for 0.01 s on the 2.3 m blade, 4 elements: 43 DOFs): the modal
// model's tip history converges to the full nonlinear one as N grows. What is left with every
// mode (N = n) is the nonlinearity: it scales with the amplitude (0.11% here, 0.43% at a 40 N
// pulse). The truncation error is the dropped modes' share of the response to the tip load:
// 7% with 4 modes, 1% with 8, 0.6% with 16.
TEST(ModalModel, TipHistoryConvergesToTheFullSimulationAsModesGrow) {
  const Model m = PulsedBlade(10.0);
  SimulationOptions o;
  o.dt = std::numbers::pi / 180 / kOmega;  // 1 deg
  o.t_end = 300 * o.dt;
  const std::vector<BladeSample> full = Integrate(m, o, nullptr);
  std::vector<double> errors;
  for (int n : {4, 8, 16, m.free_dofs()}) {
    const ModalModel modal = Reduce(m, n);
    errors.push_back(TipError(full, Integrate(m, o, &modal)));
  }
  EXPECT_LT(errors[0], 0.1);
  EXPECT_LT(errors[1], 0.02);
  EXPECT_LT(errors[2], 0.01);
  EXPECT_LT(errors[3], 0.002);
  for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]);
}

// Every output of the modal model is the second-order (energies) or first-order (root loads)
// Taylor expansion of the full model's at z = z_eq + Phi q: halving the state divides the
// error of the energies by 8 or more (by 7.6 for the kinetic energy's q' q' q terms, by ~20
// for the strain energy, whose cubic and quartic terms partly cancel here) and of the root
// loads by 4.
TEST(ModalModel, OutputsAreTheFullModelsToTheOrderOfTheModel) {
  const Model m = PulsedBlade(0.0);
  const ModalModel modal = Reduce(m, 6);
  const ModalBlade& mb = modal.blades.front();
  const Eigen::VectorXd q0 = Eigen::VectorXd::LinSpaced(6, 0.02, 0.01);
  const Eigen::VectorXd v0 = Eigen::VectorXd::LinSpaced(6, 0.5, -0.5);
  const Eigen::VectorXd a0 = Eigen::VectorXd::LinSpaced(6, -20.0, 10.0);
  BladeDrive drive = SteadyDrive(m, kOmega);
  const auto errors = [&](double scale) {
    const Eigen::VectorXd q = scale * q0, v = scale * v0, a = scale * a0;
    const BladeSample s = CalcModalSample(m, mb, 0, 0.0, q, v, a);
    const Eigen::VectorXd z = mb.z_eq + mb.Phi * q, zd = mb.Phi * v, zdd = mb.Phi * a;
    const BladeEnergy e = CalcBladeEnergy(m, z, zd, drive);
    const RootLoads r = EvaluateBlade(m, z, zd, zdd, drive, Jacobians::none).root_loads;
    return Eigen::Vector4d(std::abs(s.energy.jacobi() - e.jacobi()),
                           std::abs(s.energy.kinetic - e.kinetic),
                           std::abs(s.energy.strain - e.strain),
                           (s.root_loads.force - r.force).norm() +
                               (s.root_loads.moment - r.moment).norm());
  };
  const Eigen::Vector4d big = errors(1.0), small = errors(0.5);
  for (int i = 0; i < 3; ++i) EXPECT_GT(big(i) / small(i), 6.0) << "energy " << i;
  EXPECT_GT(big(3) / small(3), 3.5);
  EXPECT_LT(big(3) / small(3), 4.5);
}

// The undamped model (rho_inf = 1: the trapezoidal rule, which conserves the energy of a
// linear system with symmetric K and skew D exactly) after a pulse, 1000 periods of the
// lowest mode: its Jacobi integral drifts only by the tangent's asymmetry (the formulation's
// slight non-conservativeness, simulation_test.cc: 4 pi 1000 |zeta| of the energy).
TEST(ModalModel, JacobiIntegralOfTheUndampedModelIsConserved) {
  const Model m = PulsedBlade(40.0, false);
  const ModalModel modal = Reduce(m, 10);
  const double f1 = modal.blades.front().frequency_hz(0);
  const ModesResult modes = SolveModes(m, modal.blades.front().z_eq, kOmega, 1);
  ASSERT_TRUE(modes.ok);
  SimulationOptions o;
  o.rho_inf = 1.0;
  o.dt = 1 / (16 * f1);
  o.t_end = 1000 / f1;
  const std::vector<BladeSample> rec = Integrate(m, o, &modal);
  const size_t after = static_cast<size_t>(std::ceil(0.012 / o.dt)) + 1;  // the pulse is over
  const double j_after = rec[after].energy.jacobi();
  const double vibration = j_after - rec.front().energy.jacobi();
  double drift = 0;
  for (size_t i = after; i < rec.size(); ++i)
    drift = std::max(drift, std::abs(rec[i].energy.jacobi() - j_after));
  EXPECT_GT(vibration, 0.0);
  EXPECT_LT(drift, 2 * 4 * std::numbers::pi * 1000 * std::abs(modes.modes.front().damping_ratio) *
                           vibration + 1e-6 * vibration);
}

TEST(ModalModel, RefusesAModeCountAboveTheDofsAndASpeedProfile) {
  const Model m = PulsedBlade(0.0);
  ModalOptions mo;
  mo.modes = m.free_dofs() + 1;
  EXPECT_THROW(BuildModalModel(m, mo), std::invalid_argument);
  Model spin = m;
  spin.rotor.omega_profile.type = OmegaProfile::Type::smooth_ramp;
  spin.rotor.omega_profile.omega = kOmega;
  spin.rotor.omega_profile.duration = 1.0;
  mo.modes = 4;
  EXPECT_THROW(BuildModalModel(spin, mo), std::invalid_argument);
}

}  // namespace
}  // namespace rotorbeam
