// Force elements on a root chain: the force laws against their definitions, and each
// element's generalized forces and Jacobians against the potential energy and central
// differences (the references are independent of the element's second-order differentiation).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <vector>

#include "rotorbeam/mbs/force_element.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

ForceLawSpec Table(std::vector<std::pair<double, double>> points) {
  ForceLawSpec law;
  law.table = std::move(points);
  return law;
}

TEST(ForceLaw, TableIsPiecewiseLinearAndExtrapolatedLinearly) {
  const ForceLaw law(Table({{-0.01, -500.0}, {0.0, 0.0}, {0.02, 2000.0}}));
  EXPECT_DOUBLE_EQ(law.Force(0.01), 1000.0);
  EXPECT_DOUBLE_EQ(law.Force(-0.005), -250.0);
  EXPECT_DOUBLE_EQ(law.Force(0.03), 3000.0);   // the last segment's slope, 1e5
  EXPECT_DOUBLE_EQ(law.Force(-0.02), -1000.0); // the first's, 5e4
  EXPECT_DOUBLE_EQ(law.Slope(0.015), 1e5);
  EXPECT_DOUBLE_EQ(law.Slope(-0.5), 5e4);
  const ForceLaw linear(ForceLawSpec{300.0, {}});
  EXPECT_DOUBLE_EQ(linear.Force(-2.0), -600.0);
  EXPECT_DOUBLE_EQ(linear.Energy(-2.0), 600.0);
}

// The energy is the work integral of the force: against the midpoint rule over 2e5 pieces,
// whose error on a piecewise-linear function is only in the pieces with a table point inside
// (~f' h^2 each: 1e-10 J here).
TEST(ForceLaw, EnergyIsTheIntegralOfTheForce) {
  const ForceLaw law(Table({{-0.01, -800.0}, {0.004, 100.0}, {0.02, 2500.0}}));
  for (double x : {-0.03, -0.004, 0.0, 0.001, 0.015, 0.05}) {
    const int n = 200000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += law.Force((i + 0.5) * x / n) * x / n;
    EXPECT_NEAR(law.Energy(x), sum, 1e-9) << "x = " << x;
  }
}

// A chain with every kind of step: offset, flap hinge (named hinge_frame), rotate, offset,
// lag hinge (cuff), offset, pitch hinge (horn).
std::vector<RootStep> Chain() {
  using testing::Hinge;
  using testing::Offset;
  RootStep cone;
  cone.kind = RootStep::Kind::rotate;
  cone.rotate = RotateAxis::cone;
  cone.angle_deg = 3.0;
  std::vector<RootStep> root = {Offset(0.2),       Hinge(HingeAxis::flap), cone,
                                Offset(0.1, 0.02), Hinge(HingeAxis::lag),  Offset(0.05),
                                Hinge(HingeAxis::pitch)};
  root[1].name = "hinge_frame";
  root[4].name = "cuff";
  root[6].name = "horn";
  return root;
}

// A hub or chain marker as the model builder resolves it.
Marker Resolved(const MarkerSpec& spec) {
  Marker m;
  m.body = spec.body;
  m.root_step = spec.root_step;
  m.point = spec.point;
  return m;
}

ForceElement Make(const ForceElementSpec& spec, const RootChain& chain) {
  return MakeForceElement(spec, chain, Resolved(spec.from), Resolved(spec.to), "test");
}

ForceElementSpec PitchLink() {
  ForceElementSpec f;
  f.type = ForceElementSpec::Type::spring_damper;
  f.from = testing::AtFrame(-1, Eigen::Vector3d(0.4, 0.12, -0.25));
  f.to = testing::AtFrame(6, Eigen::Vector3d(0.02, 0.12, 0.01));
  f.elastic = Table({{-0.02, -3.0e4}, {0.0, 0.0}, {0.05, 2.0e5}});
  f.damping = Table({{-1.0, -900.0}, {0.0, 0.0}, {0.3, 400.0}, {2.0, 700.0}});
  f.free_length_reference = false;
  f.free_length = 0.29;
  return f;
}

ForceElementSpec Bushing() {
  ForceElementSpec f;
  f.type = ForceElementSpec::Type::bushing;
  f.from = testing::AtFrame(1, Eigen::Vector3d(0.08, 0.0, 0.0));
  f.to = testing::AtFrame(4, Eigen::Vector3d(0.0, 0.01, 0.0));
  f.stiffness << 1e6, 2e6, 3e6, 4e3, 5e3, 6e3;
  f.damping6 << 10.0, 20.0, 30.0, 0.4, 0.5, 0.6;
  return f;
}

const Eigen::VectorXd kRates = (Eigen::VectorXd(3) << 0.7, -1.1, 2.3).finished();

Eigen::VectorXd Q(const RootChain& chain, const ForceElement& f, const Eigen::VectorXd& b,
                  const Eigen::VectorXd& bd) {
  return EvaluateForceElement(chain, f, b, bd, false).Q;
}

using Function = std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

// Central differences of g by x (or its rates) at x and the rates kRates, step h.
Eigen::MatrixXd Differences(const Function& g, const Eigen::VectorXd& x, bool by_rates,
                            double h) {
  const int n = static_cast<int>(x.size());
  const Eigen::VectorXd rates = kRates.head(n);
  Eigen::MatrixXd fd(g(x, rates).size(), n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x, xm = x, rp = rates, rm = rates;
    (by_rates ? rp : xp)(j) += h;
    (by_rates ? rm : xm)(j) -= h;
    fd.col(j) = (g(xp, rp) - g(xm, rm)) / (2 * h);
  }
  return fd;
}

// K and D against central differences of Q (h = 1e-6: truncation ~h^2 |Q'''|, round-off
// ~eps |Q| / h, both below 1e-8 of K; the damping is small beside the springs, so D by steps
// of 1e-4 in the rates, held to the round-off eps |Q| / h where that is larger), with no
// table point between the differences' states;
// without damping, Q against the gradient of the potential energy (the same errors).
void ExpectConsistent(const ForceElementSpec& spec, const std::vector<double>& angles) {
  const RootChain chain = MakeRootChain(Chain());
  const ForceElement f = Make(spec, chain);
  ASSERT_EQ(f.variable_count(), f.hinges);
  const Eigen::VectorXd beta = Eigen::Map<const Eigen::VectorXd>(angles.data(), f.hinges);
  const ForceElementLoads l = EvaluateForceElement(chain, f, beta, kRates.head(f.hinges), true);
  ASSERT_EQ(l.Q.size(), f.hinges);
  const auto q = [&](const Eigen::VectorXd& b, const Eigen::VectorXd& bd) {
    return Q(chain, f, b, bd);
  };
  const double h = 1e-6, h_rate = 1e-4;
  const double round_off = 10 * std::numeric_limits<double>::epsilon() * l.Q.norm() / h_rate;
  EXPECT_LT((l.K - Differences(q, beta, false, h)).norm(), 1e-8 * l.K.norm());
  EXPECT_LT((l.D - Differences(q, beta, true, h_rate)).norm(),
            std::max(1e-8 * l.D.norm(), round_off));
  EXPECT_GT(l.D.norm(), 0.0);
  EXPECT_GT((l.K - l.K.transpose()).norm(), 0.0);  // the damper's e' term: not symmetric

  ForceElementSpec elastic = spec;
  elastic.damping = {};
  elastic.damping6.setZero();
  const ForceElement fe = Make(elastic, chain);
  const auto energy = [&](const Eigen::VectorXd& b, const Eigen::VectorXd&) {
    return Eigen::VectorXd::Constant(1, ForceElementEnergy(chain, fe, b));
  };
  const Eigen::VectorXd Qe = Q(chain, fe, beta, kRates.head(f.hinges));
  EXPECT_LT((Qe - Differences(energy, beta, false, h).transpose()).norm(), 1e-8 * Qe.norm());
  const Eigen::MatrixXd Ke = EvaluateForceElement(chain, fe, beta, kRates.head(f.hinges), true).K;
  EXPECT_LT((Ke - Ke.transpose()).norm(), 1e-12 * Ke.norm());  // a potential's Hessian
}

TEST(ForceElement, SpringDamperJacobiansMatchCentralDifferencesAndItsPotential) {
  ExpectConsistent(PitchLink(), {0.08, -0.12, 0.3});
}

TEST(ForceElement, BushingJacobiansMatchCentralDifferencesAndItsPotential) {
  ExpectConsistent(Bushing(), {0.08, -0.12, 0.3});
  // a relative rotation beyond 90 degrees (the rotation vector from the symmetric part)
  ExpectConsistent(Bushing(), {0.3, 2.2, 0.0});
}

// A bushing from the hub to the frame after a pitch hinge (axis x), at pitch theta: its
// relative rotation is theta about x, exactly, so the hinge feels k_rx theta + c_rx theta'.
TEST(ForceElement, BushingAboutThePitchAxisIsATorsionSpring) {
  RootStep pitch = testing::Hinge(HingeAxis::pitch);
  pitch.name = "cuff";
  const RootChain chain = MakeRootChain({testing::Offset(0.3), pitch});
  ForceElementSpec spec = Bushing();
  spec.from = testing::AtFrame(-1, Eigen::Vector3d(0.3, 0.0, 0.0));
  spec.to = testing::AtFrame(1, Eigen::Vector3d::Zero());
  const ForceElement f = Make(spec, chain);
  for (double theta : {0.6, 2.5}) {  // below and beyond 90 degrees
    const ForceElementLoads l = EvaluateForceElement(chain, f, Eigen::VectorXd::Constant(1, theta),
                                                     Eigen::VectorXd::Constant(1, 1.5), true);
    EXPECT_NEAR(l.Q(0), 4e3 * theta + 0.4 * 1.5, 1e-12 * 1e4);
    EXPECT_NEAR(l.K(0, 0), 4e3, 1e-9 * 4e3);
    EXPECT_NEAR(l.D(0, 0), 0.4, 1e-12);
  }
}

// A spring_damper's free length `reference` is the markers' distance with the hinges at
// zero: no force there.
TEST(ForceElement, ReferenceFreeLengthIsUnloadedAtZeroAngles) {
  const RootChain chain = MakeRootChain(Chain());
  ForceElementSpec spec = PitchLink();
  spec.free_length_reference = true;
  const ForceElement f = Make(spec, chain);
  const ForceElementLoads l = EvaluateForceElement(chain, f, Eigen::VectorXd::Zero(3),
                                                   Eigen::VectorXd::Zero(3), false);
  EXPECT_NEAR(l.e(0), 0.0, 1e-15);
  EXPECT_NEAR(l.Q.norm(), 0.0, 1e-10);
}

}  // namespace
}  // namespace rotorbeam
