// The coupled rotor against Coleman's theory of ground resonance: four blades on lag hinges
// (a stiff beam each, rigid to 1e-7 at these frequencies) on a hub supported in x and y, at
// constant speed. rotorbeam's rotor linearized about its steady state (EvaluateRotor), taken
// to multiblade coordinates (multiblade.h), against the same transformation of the classical
// equations derived independently (reference/ground_resonance.h): the transformed systems
// are time invariant and their eigenvalues (the lag and support modes in the non-rotating
// frame) agree over a speed range through the unstable one.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <complex>
#include <vector>

#include "reference/ground_resonance.h"
#include "rotorbeam/analysis/floquet.h"
#include "rotorbeam/analysis/multiblade.h"
#include "rotorbeam/analysis/rotor_system.h"
#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/analysis/stability.h"
#include "support/sanitized.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

constexpr double kHinge = 0.3, kLength = 4.0, kMassPerLength = 10.0;

// The rotor of the reference, and the same as a rotorbeam case.
GroundResonanceRotor Reference(double c_zeta, double c_support) {
  GroundResonanceRotor r;
  r.blades = 4;
  r.e = kHinge;
  r.m_b = kMassPerLength * kLength;
  r.S = kMassPerLength * kLength * kLength / 2;
  r.I = kMassPerLength * kLength * kLength * kLength / 3;
  r.c_zeta = c_zeta;
  r.M_s = 400.0;
  r.k_x = 4.0e5;
  r.k_y = 3.0e5;
  r.c_x = r.c_y = c_support;
  return r;
}

Case RotorbeamCase(const GroundResonanceRotor& r) {
  testing::UniformBeam b;
  b.length = kLength;
  b.I00 = kMassPerLength;
  b.EA = 1e13;
  b.EI_flap = b.EI_lag = 1e12;
  b.GJ = 1e10;
  b.I20 = b.I02 = 1e-9;  // the sections' own lag inertia, 4e-9 kg m^2 of I = 213 kg m^2
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  c.rotor.blades = r.blades;
  c.root = {testing::Offset(r.e), testing::Hinge(HingeAxis::lag, r.k_zeta, r.c_zeta)};
  c.support = {{SupportDirection::x, r.M_s, r.k_x, r.c_x}, {SupportDirection::y, r.M_s, r.k_y, r.c_y}};
  return c;
}

struct Multiblade {
  MultibladeSystem system;
  Eigen::VectorXcd eigenvalues;
};

// rotorbeam's rotor at speed omega about its steady state, at hub angle psi, in multiblade
// coordinates.
Multiblade RotorbeamMultiblade(const Model& model, double omega, double psi) {
  BladeDrive hub;
  hub.omega = omega;
  hub.azimuth = psi;
  const RotorStatic st = SolveRotorSteadyState(model, hub, {}).rotor;
  EXPECT_TRUE(st.converged) << st.message;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(st.Z.size());
  const RotorEvaluation e = EvaluateRotor(model, st.Z, zero, zero, hub, Jacobians::all);
  Multiblade out;
  out.system = ToMultiblade(Eigen::MatrixXd(e.M), Eigen::MatrixXd(e.D), Eigen::MatrixXd(e.K),
                            model.blade_count(), model.free_dofs(), model.support_count(), psi,
                            omega);
  out.eigenvalues = SolveSecondOrderModes(out.system.M, out.system.D, out.system.K).lambda;
  return out;
}

Multiblade ReferenceMultiblade(const GroundResonanceRotor& r, double omega, double psi) {
  const GroundResonanceMatrices g = GroundResonanceEquations(r, psi, omega);
  Multiblade out;
  out.system = ToMultiblade(g.M, g.D, g.K, r.blades, 1, 2, psi, omega);
  out.eigenvalues = SolveSecondOrderModes(out.system.M, out.system.D, out.system.K).lambda;
  return out;
}

// The largest relative distance from a reference eigenvalue to the nearest of rotorbeam's.
double EigenvalueError(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& ours) {
  double worst = 0;
  for (const std::complex<double>& l : reference) {
    double nearest = 1e300;
    for (const std::complex<double>& x : ours) nearest = std::min(nearest, std::abs(x - l));
    worst = std::max(worst, nearest / std::abs(l));
  }
  return worst;
}

// The largest real part among the eigenvalues below `limit` in magnitude [rad/s]: the rotor's
// modes, not the stiff blades' elastic ones (above 6e4 rad/s).
double LargestRealPart(const Eigen::VectorXcd& l, double limit = 1e3) {
  double m = -1e300;
  for (const std::complex<double>& x : l)
    if (std::abs(x) < limit) m = std::max(m, x.real());
  return m;
}

// In multiblade coordinates both systems have constant coefficients: the same at another hub
// angle (to round-off; the reference's exactly as the transformation's definition demands,
// rotorbeam's through its blade-support coupling blocks turning with each blade).
TEST(GroundResonance, MultibladeCoordinatesMakeTheRotorTimeInvariant) {
  const GroundResonanceRotor r = Reference(300.0, 1000.0);
  const Model model = BuildModel(RotorbeamCase(r));
  const double omega = 40.0;
  for (const auto& [a, b] :
       {std::pair{ReferenceMultiblade(r, omega, 0.0), ReferenceMultiblade(r, omega, 0.4)},
        std::pair{RotorbeamMultiblade(model, omega, 0.0), RotorbeamMultiblade(model, omega, 0.4)}}) {
    EXPECT_LT((a.system.M - b.system.M).norm(), 1e-10 * a.system.M.norm());
    EXPECT_LT((a.system.D - b.system.D).norm(), 1e-10 * a.system.D.norm());
    EXPECT_LT((a.system.K - b.system.K).norm(), 1e-10 * a.system.K.norm());
  }
}

// Over 20 to 60 rad/s, through the crossing of the regressing lag mode (1 - nu) Omega with
// the support's modes (27 and 23 rad/s): the reference's eigenvalues (2 (N + 2) = 12) among
// rotorbeam's to 1e-6 relative, and rotorbeam has no other mode below 1000 rad/s; so the two
// are unstable at the same speeds with the same growth rate. With the dampers (lag 300
// N m s/rad, support 1000 N s/m, too weak) and without, each has an unstable range through
// the crossing and is stable (undamped: neutral) at 20 and 60 rad/s. The largest difference
// measured is 5.9e-8: the blades' elasticity (their lowest bending frequency is ~2500 times
// the lag and support frequencies) and round-off.
TEST(GroundResonance, EigenvaluesMatchColemansEquationsOverTheSpeedRange) {
  for (const double damping : {1.0, 0.0}) {  // with the dampers, and without
    const GroundResonanceRotor r = Reference(300.0 * damping, 1000.0 * damping);
    const Model model = BuildModel(RotorbeamCase(r));
    int unstable = 0;
    for (const double omega : {20.0, 30.0, 34.0, 38.0, 42.0, 50.0, 60.0}) {
      const Eigen::VectorXcd reference = ReferenceMultiblade(r, omega, 0.0).eigenvalues;
      const Eigen::VectorXcd ours = RotorbeamMultiblade(model, omega, 0.0).eigenvalues;
      EXPECT_LT(EigenvalueError(reference, ours), 1e-6) << "omega " << omega << ", damping " << damping;
      int below = 0;
      for (const std::complex<double>& x : ours) below += std::abs(x) < 1e3;
      EXPECT_EQ(below, reference.size()) << omega;
      const double growth = LargestRealPart(reference);
      const double scale = reference.cwiseAbs().maxCoeff();  // [1/s]
      EXPECT_NEAR(LargestRealPart(ours), growth, 1e-6 * scale) << omega;
      unstable += growth > 1e-3 * scale;
      if (omega == 20.0 || omega == 60.0) {  // stable, or neutral undamped (round-off)
        EXPECT_LT(growth, 1e-10 * scale) << omega << ", damping " << damping;
      }
    }
    EXPECT_GT(unstable, 0) << "damping " << damping << ": no unstable range";
  }
}

// rotorbeam's stability analysis of the rotor at omega: every root (Im >= 0) of its modes.
std::vector<std::complex<double>> Roots(const StabilityAtSpeed& s) {
  std::vector<std::complex<double>> out;
  for (const RotorMode& m : s.modes) out.push_back(m.lambda);
  return out;
}

// The largest relative distance from each of `reference` (or its conjugate, Im >= 0) to the
// nearest of `ours`.
double RootError(const Eigen::VectorXcd& reference, const std::vector<std::complex<double>>& ours) {
  double worst = 0;
  for (std::complex<double> l : reference) {
    if (l.imag() < 0) l = std::conj(l);
    double nearest = 1e300;
    for (const std::complex<double>& x : ours) nearest = std::min(nearest, std::abs(x - l));
    worst = std::max(worst, nearest / std::abs(l));
  }
  return worst;
}

constexpr int kModes = 10;

StabilityOptions Options(StabilityMethod method, int modes) {
  StabilityOptions o;
  o.method = method;
  o.modes = modes;
  return o;
}

// The analysis that `rotorbeam stability` runs (the steady state, each blade reduced to its
// lag hinge mode, multiblade coordinates), against the reference's eigenvalues to 1e-6, as
// the building blocks above. The reduction is the blade's kModes lowest modes (on a held hub),
// its lag hinge mode and the elastic ones: with the hinge mode alone the collective lag
// frequency is 1.5e-4 high at 10 rad/s and 4e-6 at 20 (the lag motion's coupling with the
// blade's extension, A1 the fifth mode, is missing), with five 4e-6 at 10 rad/s, with ten
// below 1e-6. The labels: far from the crossing (10 and 60 rad/s) the modes near the
// regressing lag frequency |1 - nu| Omega and the progressing (1 + nu) Omega carry those names
// (nu^2 = e S / I), and the stiffer support direction (x) has the higher frequency.
TEST(Stability, MultibladeAnalysisMatchesColemansEquationsAndNamesTheModes) {
  const GroundResonanceRotor r = Reference(300.0, 1000.0);
  const Model model = BuildModel(RotorbeamCase(r));
  const double nu = std::sqrt(r.e * r.S / r.I);
  for (const double omega : {10.0, 34.0, 42.0, 60.0}) {
    const StabilityAtSpeed s = SolveStabilityAt(model, omega, StabilityMethod::mbc, Options(StabilityMethod::mbc, kModes));
    ASSERT_TRUE(s.failure.empty()) << s.failure;
    EXPECT_EQ(s.modes.size(), 4u * kModes + 2);  // 4 multiblade forms of each mode, support x, y
    EXPECT_LT(RootError(ReferenceMultiblade(r, omega, 0.0).eigenvalues, Roots(s)), 1e-6) << omega;
    if (omega != 10.0 && omega != 60.0) continue;
    auto nearest = [&](double w) {  // the label of the mode nearest to w [rad/s]
      const auto it = std::min_element(s.modes.begin(), s.modes.end(), [&](const RotorMode& a, const RotorMode& b) {
        return std::abs(a.lambda.imag() - w) < std::abs(b.lambda.imag() - w);
      });
      return it->label;
    };
    EXPECT_EQ(nearest(std::abs(1 - nu) * omega), "L1 regressing") << omega;
    EXPECT_EQ(nearest((1 + nu) * omega), "L1 progressing") << omega;
    auto frequency = [&](const std::string& label) {
      for (const RotorMode& m : s.modes)
        if (m.label == label) return m.lambda.imag();
      return std::nan("");
    };
    EXPECT_GT(frequency("support x"), frequency("support y")) << omega;
  }
}

// Coleman and Feingold's result for an undamped rotor on an isotropic support (k_x = k_y =
// k): in complex coordinates w = x + i y and beta = zeta_1c + i zeta_1s the equations above
// become I (beta'' - 2 i Omega beta' - Omega^2 beta) + K_zeta beta = -i S w'' and
// M w'' + k w - i (N S / 2) beta'' = 0 (N >= 3), so whirl exp(i w t) needs
//
//   (w_h^2 - w^2)(w_zeta^2 - (w - Omega)^2) - mu w^4 = 0,  mu = N S^2 / (2 M I),
//
// w_h^2 = k / M, w_zeta^2 = (k_zeta + e S Omega^2) / I: the rotor is unstable where this
// quartic has complex roots, growing at |Im w|. Over 41 speeds through the range, the
// largest real part of rotorbeam's modes (multiblade) equals the quartic's largest |Im w| to
// 1e-6 of the modes' size, and the unstable range's ends are within one speed step of the
// quartic's (found by bisection to 1e-9 rad/s): rotorbeam interpolates them linearly.
TEST(Stability, UndampedIsotropicRotorIsUnstableWhereColemanAndFeingoldSay) {
  GroundResonanceRotor r = Reference(0.0, 0.0);
  r.k_y = r.k_x;
  const Model model = BuildModel(RotorbeamCase(r));
  const double M = r.M_s + r.blades * r.m_b, mu = r.blades * r.S * r.S / (2 * M * r.I);
  auto growth = [&](double omega) {  // the quartic's largest |Im w| [1/s]
    const double a = r.k_x / M, c = (r.k_zeta + r.e * r.S * omega * omega) / r.I - omega * omega;
    // coefficients of w^4 ... w^0, then the companion matrix
    const double p[5] = {1 - mu, -2 * omega, -(a + c), 2 * a * omega, a * c};
    Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
    for (int k = 0; k < 4; ++k) C(0, k) = -p[k + 1] / p[0];
    C.bottomLeftCorner<3, 3>().setIdentity();
    return Eigen::EigenSolver<Eigen::Matrix4d>(C).eigenvalues().imag().cwiseAbs().maxCoeff();
  };
  auto edge = [&](double stable, double unstable) {  // bisection on the quartic
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (stable + unstable);
      (growth(mid) > 1e-9 ? unstable : stable) = mid;
    }
    return 0.5 * (stable + unstable);
  };
  const double lo = edge(20.0, 40.0), hi = edge(70.0, 40.0);
  ASSERT_GT(growth(40.0), 0.1);
  ASSERT_LT(growth(20.0), 1e-9);
  ASSERT_LT(growth(70.0), 1e-9);
  std::vector<double> omega;  // 20 ... 70 rad/s
  for (int k = 0; k <= 40; ++k) omega.push_back(20.0 + 1.25 * k);
  const StabilityResult res = SolveStability(model, omega, Options(StabilityMethod::mbc, kModes));
  ASSERT_FALSE(res.any_failed());
  ASSERT_EQ(res.unstable.size(), 1u);
  EXPECT_NEAR(res.unstable[0].from, lo, 1.25);
  EXPECT_NEAR(res.unstable[0].to, hi, 1.25);
  for (size_t k = 0; k < omega.size(); ++k) {
    double largest = -1e300, scale = 0;
    for (const StabilityBranch& b : res.branches) {
      if (std::isnan(b.real_part[k])) continue;
      largest = std::max(largest, b.real_part[k]);
      scale = std::max(scale, 2 * std::numbers::pi * b.frequency_hz[k]);
    }
    EXPECT_NEAR(std::max(largest, 0.0), growth(omega[k]), 1e-6 * scale) << omega[k];
  }
}

// Floquet theory on the same rotor, integrated over a revolution in the blades' rotating
// coordinates (where its coefficients are periodic), gives the multiblade result: every root
// to 1e-6, with the frequencies' per-rev ambiguity resolved, on a rotor of rigid blades
// (one mode each) and on one whose blades keep three modes (the lag hinge mode and two
// elastic ones of a beam made 100 times softer, 8 to 20 per rev).
TEST(Stability, FloquetOnIdenticalBladesEqualsTheMultibladeResult) {
  for (const int modes : {1, 3}) {
    const GroundResonanceRotor r = Reference(300.0, 1000.0);
    Case c = RotorbeamCase(r);
    if (modes > 1) {
      for (SectionStation& st : c.blade.sections) {
        st.EI_flap *= 1e-6;
        st.EI_lag *= 1e-6;
      }
    }
    const Model model = BuildModel(c);
    for (const double omega : {30.0, 40.0}) {
      const StabilityAtSpeed mbc = SolveStabilityAt(model, omega, StabilityMethod::mbc, Options(StabilityMethod::mbc, modes));
      const StabilityAtSpeed fl = SolveStabilityAt(model, omega, StabilityMethod::floquet, Options(StabilityMethod::floquet, modes));
      ASSERT_TRUE(mbc.failure.empty()) << mbc.failure;
      ASSERT_TRUE(fl.failure.empty()) << fl.failure;
      ASSERT_EQ(fl.modes.size(), mbc.modes.size()) << omega;
      Eigen::VectorXcd reference(mbc.modes.size());
      for (size_t k = 0; k < mbc.modes.size(); ++k) reference(k) = mbc.modes[k].lambda;
      EXPECT_LT(RootError(reference, Roots(fl)), 1e-6) << "modes " << modes << ", omega " << omega;
      for (const RotorMode& m : mbc.modes) {  // the same mode under each label
        const auto it = std::find_if(fl.modes.begin(), fl.modes.end(),
                                     [&](const RotorMode& x) { return x.label == m.label; });
        ASSERT_NE(it, fl.modes.end()) << m.label;
        EXPECT_LT(std::abs(it->lambda - m.lambda), 1e-6 * std::abs(m.lambda)) << m.label;
      }
    }
  }
}

// A two-bladed rotor on an anisotropic support: its equations are periodic in any coordinates
// (the cyclic pair that would couple with the hub does not exist for N = 2), and only Floquet
// theory applies. rotorbeam's Floquet exponents of its rotor (each blade reduced to its two
// lowest modes: ten, with the stiff blades' elastic modes at 1e5 rad/s and more, would spoil
// the integration at its steps, which Liouville's check refuses) against those of Coleman's
// equations for N = 2, the same Floquet solver applied to the reference's periodic matrices
// (its Fourier series from 8 hub angles, 512 steps per revolution, which the solver's own test
// shows converged to 1e-10), below, at and above the crossing of the lag and support
// frequencies: measured 1.03e-6 of each root at 20 rad/s (the reduction's error, 1.3e-5 with
// one mode, as above), less at 30 and 45; held to 2e-6.
TEST(Stability, TwoBladesOnAnAnisotropicSupportHaveTheFloquetExponentsOfColemansEquations) {
  GroundResonanceRotor r = Reference(300.0, 1000.0);
  r.blades = 2;
  const Model model = BuildModel(RotorbeamCase(r));
  for (const double omega : {20.0, 30.0, 45.0}) {
    const StabilityAtSpeed s = SolveStabilityAt(model, omega, StabilityMethod::floquet, Options(StabilityMethod::floquet, 2));
    ASSERT_TRUE(s.failure.empty()) << s.failure;
    std::vector<Eigen::MatrixXd> M, D, K;
    for (int k = 0; k < 8; ++k) {
      const GroundResonanceMatrices g = GroundResonanceEquations(r, 2 * std::numbers::pi * k / 8, omega);
      M.push_back(g.M);
      D.push_back(g.D);
      K.push_back(g.K);
    }
    PeriodicSystem sys;
    sys.omega = omega;
    sys.M = FourierSeries(M, 3);
    sys.D = FourierSeries(D, 3);
    sys.K = FourierSeries(K, 3);
    const FloquetResult f = SolveFloquet(
        sys, 512,
        [](double psi) -> Eigen::MatrixXd { return MakeMultibladeTransform(2, 1, 2, psi).T.inverse(); },
        Eigen::VectorXd::Ones(4));
    ASSERT_TRUE(f.ok) << f.message;
    Eigen::VectorXcd reference(f.exponents.size());
    for (size_t k = 0; k < f.exponents.size(); ++k) reference(k) = f.exponents[k].lambda;
    EXPECT_LT(RootError(reference, Roots(s)), 2e-6) << omega;
  }
  // ten modes: the speed fails and says why, rather than give the spoiled roots
  const StabilityAtSpeed stiff = SolveStabilityAt(model, 20.0, StabilityMethod::floquet, Options(StabilityMethod::floquet, kModes));
  EXPECT_NE(stiff.failure.find("fewer modes per blade"), std::string::npos) << stiff.failure;
}

// One lag damper inoperative (blade 4's, `rotor.blade_changes`): dampers of 3000 N m s/rad and
// 5000 N s/m keep the rotor of identical blades stable at 40 rad/s (its largest real part is
// -0.32 1/s), blade 4 without makes it unstable, and only Floquet theory applies. Its growth
// rate against `simulate` of the same rotor, nonlinear, from the steady state, set moving by a
// short in-plane load on blade 1's tip: the hub's in-plane motion over the last two seconds
// of four (the sanitized build: the last 1.5 s of 3, 3.2% apart), when the stable modes have
// decayed, grows at the rate of the fitted line through
// the logarithms of its peaks. Measured 0.85% apart; held to 5% (the fit's share of decaying
// modes, and the integrator's numerical damping at these steps, 1e-5 per period).
TEST(Stability, FloquetGrowthWithOneDamperOffIsThatOfTheSimulation) {
  GroundResonanceRotor r = Reference(3000.0, 5000.0);
  Case c = RotorbeamCase(r);
  const double omega = 40.0;
  c.rotor.omega = omega;
  {
    const Model identical = BuildModel(c);
    const StabilityAtSpeed s = SolveStabilityAt(identical, omega, StabilityMethod::mbc, Options(StabilityMethod::mbc, 1));
    ASSERT_TRUE(s.failure.empty()) << s.failure;
    for (const RotorMode& m : s.modes) ASSERT_LT(m.lambda.real(), -0.1) << m.label;
  }
  Case off = c, pushed = c;
  off.root[1].damping = 0.0;
  ExternalLoad push;  // 10 N in the lag direction at the tip, for 40 ms
  push.s = kLength;
  push.force = Eigen::Vector3d(0, 10.0, 0);
  push.time.type = TimeFunction::Type::table;
  push.time.table = {{0.0, 0.0}, {0.02, 1.0}, {0.04, 0.0}};
  pushed.blade.loads = {push};
  c.blade_changes = {{0, {{"blade.loads", "[...]"}}}, {3, {{"root[1].damping", "0.0"}}}};
  c.changed_blades = {pushed, off};
  const Model model = BuildModel(c);
  const StabilityAtSpeed fl = SolveStabilityAt(model, omega, StabilityMethod::floquet, Options(StabilityMethod::floquet, 1));
  ASSERT_TRUE(fl.failure.empty()) << fl.failure;
  double growth = -1e300;
  for (const RotorMode& m : fl.modes) growth = std::max(growth, m.lambda.real());
  ASSERT_GT(growth, 0.5);
  SimulationOptions o;
  o.dt = 2e-3;
  o.t_end = testing::kSanitized ? 3.0 : 4.0;  // the sanitized build fits over its last 1.5 s
  std::vector<double> t, x;
  const SimulationResult run = Simulate(model, o, [&](const SimulationSample& s) {
    t.push_back(s.t);
    x.push_back(std::hypot(s.support(0), s.support(1)));
  });
  ASSERT_TRUE(run.ok) << run.message;
  // peaks of the in-plane excursion over the last two seconds, and the least-squares line
  std::vector<double> pt, px;
  for (size_t k = 1; k + 1 < x.size(); ++k)
    if (t[k] > o.t_end / 2 && x[k] > x[k - 1] && x[k] >= x[k + 1]) {
      pt.push_back(t[k]);
      px.push_back(std::log(x[k]));
    }
  ASSERT_GT(pt.size(), 6u);
  const double n = static_cast<double>(pt.size());
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (size_t k = 0; k < pt.size(); ++k) {
    st += pt[k];
    sx += px[k];
    stt += pt[k] * pt[k];
    stx += pt[k] * px[k];
  }
  const double slope = (n * stx - st * sx) / (n * stt - st * st);
  EXPECT_NEAR(slope, growth, 0.05 * growth);
  EXPECT_LT(x.back(), 0.05);  // [m]: small, the rotor's motion linear
}

// Floquet's speeds are solved several at once (StabilityOptions::threads); each speed's roots
// depend only on its steady state, so the results are those found one speed after another,
// bit for bit.
TEST(Stability, FloquetSpeedsSolvedAtOnceGiveTheResultsFoundInTurn) {
  GroundResonanceRotor r = Reference(3000.0, 5000.0);
  Case c = RotorbeamCase(r);
  Case off = c;
  off.root[1].damping = 0.0;
  c.blade_changes = {{3, {{"root[1].damping", "0.0"}}}};
  c.changed_blades = {off};
  const Model model = BuildModel(c);
  const std::vector<double> omega = {20.0, 30.0, 40.0, 50.0, 60.0};
  StabilityOptions in_turn = Options(StabilityMethod::floquet, 1), at_once = in_turn;
  in_turn.threads = 1;
  at_once.threads = 3;
  const StabilityResult a = SolveStability(model, omega, in_turn);
  const StabilityResult b = SolveStability(model, omega, at_once);
  ASSERT_EQ(a.omega, b.omega);
  ASSERT_EQ(a.failure, b.failure);
  ASSERT_EQ(a.branches.size(), b.branches.size());
  for (size_t k = 0; k < a.branches.size(); ++k) {
    EXPECT_EQ(a.branches[k].label, b.branches[k].label);
    for (size_t j = 0; j < omega.size(); ++j) {
      EXPECT_EQ(std::isnan(a.branches[k].real_part[j]), std::isnan(b.branches[k].real_part[j]));
      if (std::isnan(a.branches[k].real_part[j])) continue;
      EXPECT_EQ(a.branches[k].real_part[j], b.branches[k].real_part[j]);
      EXPECT_EQ(a.branches[k].frequency_hz[j], b.branches[k].frequency_hz[j]);
    }
  }
  EXPECT_EQ(a.unstable_at, b.unstable_at);
}

}  // namespace
}  // namespace rotorbeam
