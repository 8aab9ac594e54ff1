// The UH-60A case against the published fan plot at 100% speed, its mesh
// convergence, and the sensitivity of its modes to the two hub surrogates (the pitch-link
// spring and the lag damper) against simple estimates from the case's own data
// (reference/uh60a.h). docs/verification.md has the numbers.

#include <gtest/gtest.h>

#include <cctype>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "reference/uh60a.h"
#include "rotorbeam/analysis/campbell.h"
#include "support/uh60a.h"

namespace rotorbeam {
namespace {

using testing::kUh60aOmega;

// Published branches and ours are matched in frequency order at 100%: the published values
// are in increasing order there (checked), and tracking ours from 30% to 100% keeps them in
// that order too (the next test), so tracking and frequency order pair them alike.
TEST(Uh60a, FanPlotAt100PercentSpeedWithinTheValidationCriteria) {
  const FanPlot fan = ReadFanPlot(testing::Uh60aFanPlotPath());
  const std::vector<double> published = fan.At(1.0);
  ASSERT_EQ(fan.labels, (std::vector<std::string>{"l1", "f1", "f2", "f3", "f4", "t1", "f5"}));
  ASSERT_TRUE(std::is_sorted(published.begin(), published.end()));
  const Model m = BuildModel(testing::Uh60aCase());
  const std::vector<Mode> ours = testing::OscillatoryModes(m, kUh60aOmega, 7);
  for (size_t i = 0; i < published.size(); ++i) {
    const double error = ours[i].frequency_hz / published[i] - 1;
    EXPECT_LT(std::abs(error), testing::Uh60aCriterion(fan.labels[i]))
        << fan.labels[i] << ": published " << published[i] << " Hz, ours "
        << ours[i].frequency_hz << " Hz (" << ToString(ours[i].type) << ")";
  }
  // what the mode at each place is: l1 the lag hinge, f1 the flap hinge, f4 the second lag
  EXPECT_GT(ours[0].energy.lag, 0.9);
  EXPECT_GT(ours[1].energy.flap, 0.99);
  EXPECT_GT(ours[4].energy.lag, 0.8);
}

// From 30% (below it the lag damper makes the lag hinge mode overdamped: no fan-plot branch
// to follow) to 100% in steps of 5%, the MAC-tracked branches of the 7 lowest modes keep
// their frequency order, as the published branches do (checked at 30% and 100%): the f3/t1
// pair near 20 Hz veers rather than crosses in both. So the pairs of the previous test are
// also those of tracking, and the tracked branches end on the same modes.
TEST(Uh60a, TrackedBranchesKeepTheirFrequencyOrderFrom30To100Percent) {
  const FanPlot fan = ReadFanPlot(testing::Uh60aFanPlotPath());
  for (double x : {0.3, 1.0}) {
    const std::vector<double> p = fan.At(x);
    EXPECT_TRUE(std::is_sorted(p.begin(), p.end())) << x;
  }
  const Model m = BuildModel(testing::Uh60aCase());
  std::vector<double> omega;
  for (int k = 0; k <= 14; ++k) omega.push_back((0.3 + 0.05 * k) * kUh60aOmega);
  const CampbellResult r = SolveCampbell(m, omega, 8);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.omega.size(), omega.size());
  std::vector<const CampbellBranch*> b;
  for (const CampbellBranch& branch : r.branches) b.push_back(&branch);
  std::sort(b.begin(), b.end(), [](const CampbellBranch* x, const CampbellBranch* y) {
    return x->frequency_hz.front() < y->frequency_hz.front();
  });
  const std::vector<Mode> ours = testing::OscillatoryModes(m, kUh60aOmega, 7);
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_GT(b[i]->frequency_hz.front(), 0) << b[i]->label;  // oscillatory from 30% on
    if (i > 0) {
      EXPECT_LT(b[i - 1]->frequency_hz.back(), b[i]->frequency_hz.back()) << b[i]->label;
    }
    // the same mode as the frequency-ordered one (Campbell and modes solve alike)
    EXPECT_NEAR(b[i]->frequency_hz.back(), ours[i].frequency_hz, 1e-6 * ours[i].frequency_hz)
        << b[i]->label;
  }
  // Labels in the fan plot's own convention, hinge modes counted with the elastic ones: the
  // lag hinge mode L1, the flap hinge mode F1, the first elastic flap mode F2. The fan plot's
  // names (the digitizer's, not verified) are ours but in the cluster at 20-22 Hz, where the
  // modes are coupled: its f3 is our T1/F3 (62% torsion, 35% flap: the third mode with flap
  // content), its "f4" by our energies a lag mode (L2, 86% lag), its "t1" our F4 (80% flap).
  const std::vector<std::string> expected = {"L1", "F1", "F2", "T1/F3", "L2", "F4", "F5"};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(b[i]->label, expected[i]) << i;
    std::string published = fan.labels[i];
    for (char& ch : published) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (i != 4 && i != 5) {
      EXPECT_NE(expected[i].find(published), std::string::npos) << published << " " << i;
    }
  }
  // The coupled cluster's labels from the modes' own energy shares at 100% speed, so that
  // the names above are the physics' and not the labeller's alone.
  const EnergyFractions &t1 = b[3]->energy.back(), &l2 = b[4]->energy.back(),
                        &f4 = b[5]->energy.back();
  EXPECT_GT(t1.torsion, 0.55);
  EXPECT_GT(t1.flap, 0.3);
  EXPECT_GT(l2.lag, 0.8);
  EXPECT_GT(f4.flap, 0.75);
  EXPECT_TRUE(b[1]->rigid);  // the flap hinge mode of the stiff-in-flap blade
  EXPECT_EQ(b[0]->type, ModeType::lag);
  EXPECT_EQ(b[1]->type, ModeType::flap);
}

// The published lag hinge branch itself, its raw digitized points from 30% to 100% speed
// (below 30% they are the line's width, shared with f1), fitted with the law of a rigid blade
// on a hinge with a spring, omega^2 = k / I + nu0^2 Omega^2 (reference/uh60a.h):
//  - its centrifugal part nu0^2 is ours, e S / I from the case's data (0.0708 against our
//    0.0711): the hinge offset and the blade's mass are those of the fan plot's model;
//  - its k / I, times our I, is a lag spring of 6.2e3 N m/rad, which the data does not give
//    (the fit is at 0.27 Hz at rest, where our hinge has none);
//  - at 100% the fit is at 1.175 Hz, below the resampled 1.2017 Hz of the table (which lies
//    past the last raw point, 1.184 Hz at 99.6%); our damped lag hinge mode is 3.5% below
//    the fit.
// The one published UH-60A lag spring found, 15060 ft lbf/rad in GenHel (Howlett, NASA
// CR-166309, 1981, as J-GenHel's H60_constants.jl has it: KLAG, "lag damper stiffness"),
// would put our lag hinge mode above the fit by 16% at 50% speed, 9.5% at 70%, 6% at 90% and
// 5% at 100% (docs/verification.md): it is not what the fan plot's model has, and the case has no lag
// spring.
TEST(Uh60a, PublishedLagHingeBranchIsOurHingeWithASpringOfAbout6e3) {
  const FanPlotPoints l1 = ReadRawFanPlot(testing::Uh60aRawFanPlotPath()).at("l1");
  const HingeWithSpringFit fit = FitHingeWithSpring(l1, kUh60aOmega, 0.3);
  EXPECT_GT(fit.points, 50);
  Case undamped = testing::Uh60aCase();
  testing::HingeStep(&undamped, HingeAxis::lag).damping = 0;
  ASSERT_EQ(testing::HingeStep(&undamped, HingeAxis::lag).stiffness, 0);
  const RigidLagHingeEstimate rigid = RigidLagHinge(undamped, kUh60aOmega);
  const double nu0_squared = rigid.stiffness / (kUh60aOmega * kUh60aOmega * rigid.inertia);
  EXPECT_NEAR(fit.nu0_squared, nu0_squared, 0.01 * nu0_squared);
  const double spring = fit.spring_over_inertia * rigid.inertia;
  EXPECT_GT(spring, 5e3);
  EXPECT_LT(spring, 7.5e3);

  const double published = ReadFanPlot(testing::Uh60aFanPlotPath()).At(1.0)[0];
  const double last_raw = *std::max_element(l1.hz.begin(), l1.hz.end());
  EXPECT_NEAR(fit.HzAt(1.0), 1.175, 0.005);
  EXPECT_LT(last_raw, published);
  const Mode ours = testing::OscillatoryModes(BuildModel(testing::Uh60aCase()), kUh60aOmega, 1)[0];
  EXPECT_NEAR(ours.frequency_hz / fit.HzAt(1.0) - 1, -0.035, 0.005) << ours.frequency_hz;

  constexpr double kGenHelLagSpring = 15060 * 1.3558179483;  // ft lbf/rad -> N m/rad
  Case genhel = testing::Uh60aCase();
  testing::HingeStep(&genhel, HingeAxis::lag).stiffness = kGenHelLagSpring;
  const Model m = BuildModel(genhel);
  for (double x : {0.5, 0.7, 0.9, 1.0}) {
    const Mode l = testing::OscillatoryModes(m, x * kUh60aOmega, 1)[0];
    EXPECT_GT(l.frequency_hz / fit.HzAt(x) - 1, 0.045)
        << x << ": " << l.frequency_hz << " Hz, fit " << fit.HzAt(x) << " Hz";
  }
}

// Mesh convergence: 60 elements instead of 30 (every element halved; the nodes put at the
// axis kinks stay) move each of the 7 lowest frequencies at 100% by less than 0.2%.
// The largest change is 0.09% (the torsion-dominated mode).
TEST(Uh60a, HalvingTheElementSizeChangesThe100PercentFrequenciesByUnder0p2Percent) {
  Case coarse = testing::Uh60aCase();
  ASSERT_EQ(coarse.blade.mesh.elements, 30);
  Case fine = coarse;
  fine.blade.mesh.elements = 60;
  const std::vector<Mode> a = testing::OscillatoryModes(BuildModel(coarse), kUh60aOmega, 7);
  const std::vector<Mode> b = testing::OscillatoryModes(BuildModel(fine), kUh60aOmega, 7);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_STREQ(ToString(a[i].type), ToString(b[i].type)) << i;
    EXPECT_LT(std::abs(b[i].frequency_hz / a[i].frequency_hz - 1), 2e-3)
        << i << ": " << a[i].frequency_hz << " -> " << b[i].frequency_hz << " Hz";
  }
}

// The lag damper (5e3 N m s/rad) at x0.5, x1, x2 against the blade as a rigid body on the lag
// hinge (reference/uh60a.h): zeta = c / (2 sqrt(Omega^2 e S_x I)) proportional to c, and the
// damped frequency f_n sqrt(1 - zeta^2). The elastic blade's lag hinge mode is not quite
// rigid (2% of its energy axial, and lag bending): held to 3% in zeta and 2.5% in frequency
// (measured: -1.5..0% and -0.1..+1.8%, the largest at x2, zeta = 0.33).
TEST(Uh60a, LagDamperMovesTheLagHingeModeAsARigidBladeOnItsHinge) {
  const Case base = testing::Uh60aCase();
  double zeta_nominal = 0;
  for (double factor : {1.0, 0.5, 2.0}) {
    const Case c = testing::WithSurrogates(base, 1.0, factor);
    const RigidLagHingeEstimate est = RigidLagHinge(c, kUh60aOmega);
    const Mode l1 =
        testing::NthLagMode(testing::OscillatoryModes(BuildModel(c), kUh60aOmega, 8), 0);
    EXPECT_NEAR(l1.damping_ratio, est.damping_ratio, 0.03 * est.damping_ratio) << factor;
    EXPECT_NEAR(l1.frequency_hz, est.damped_hz, 0.025 * est.damped_hz) << factor;
    if (factor == 1.0) {
      zeta_nominal = l1.damping_ratio;
    } else {
      EXPECT_NEAR(l1.damping_ratio / zeta_nominal, factor, 0.03 * factor);  // zeta ~ c
    }
  }
}

// The pitch-link spring (1e5 N m/rad) at x0.5, x1, x2. With the flap-torsion coupling taken
// out (testing::TorsionDecoupled: straight axis, c.g. on it) the torsion mode is a rod in
// torsion on the spring with the propeller moment's stiffness (reference/uh60a.h, solved on
// its own 400 linear elements): within 0.5% at rest and at 100% (measured: within 0.03%;
// what is left: the elastic twist of the equilibrium in cos(2 theta), the discretizations).
// The case itself, where that mode mixes with the third flap mode near 20 Hz, has its most
// torsional mode rising with the spring as well.
TEST(Uh60a, PitchLinkSpringMovesTorsionAsARodOnASpring) {
  const Case base = testing::Uh60aCase();
  std::vector<double> coupled;
  for (double factor : {0.5, 1.0, 2.0}) {
    const Case decoupled = testing::TorsionDecoupled(testing::WithSurrogates(base, factor, 1.0));
    const Model m = BuildModel(decoupled);
    for (double omega : {0.0, kUh60aOmega}) {
      const Mode t = testing::MostTorsionalMode(testing::OscillatoryModes(m, omega, 8));
      const double rod = TorsionRodFrequency(decoupled, omega);
      EXPECT_GT(t.energy.torsion, 0.95) << factor << " " << omega;
      EXPECT_NEAR(t.frequency_hz, rod, 0.005 * rod)
          << "pitch link x" << factor << ", omega " << omega;
    }
    const Case c = testing::WithSurrogates(base, factor, 1.0);
    coupled.push_back(
        testing::MostTorsionalMode(testing::OscillatoryModes(BuildModel(c), kUh60aOmega, 8))
            .frequency_hz);
  }
  EXPECT_LT(coupled[0], coupled[1]);
  EXPECT_LT(coupled[1], coupled[2]);
}

}  // namespace
}  // namespace rotorbeam
