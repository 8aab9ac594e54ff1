// The BModes import against independent references: BModes' own frequencies for its
// certification test 1 (bmodes_certtest/, from old-NWTC/BModes), the published rotating-
// cantilever table (validation/reference/rotating_cantilever.h), and closed-form beam results
// for each mapped field; the parser against the variations users produce.

#include "rotorbeam/io/bmodes_import.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "reference/rotating_cantilever.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"
#include "rotorbeam/section/section_table.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string TestDir() { return testing::SourcePath("src/rotorbeam/io/test/"); }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The frequencies BModes printed ("-------- Mode No.   1  (freq = 0.17517E+01 Hz)").
std::vector<double> BModesFrequencies(const std::string& out_file) {
  const std::string text = Slurp(out_file);
  const std::regex freq(R"(freq = ([0-9.E+-]+) Hz)");
  std::vector<double> f;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), freq);
       it != std::sregex_iterator(); ++it) {
    f.push_back(std::stod((*it)[1]));
  }
  return f;
}

// Frequencies [Hz] of K x = w^2 M x about the equilibrium: BModes' eigenproblem (mass and
// stiffness, no Coriolis matrix). K is symmetrized (its skew part is round-off, docs/equations.md).
std::vector<double> UndampedFrequencies(const Model& m, double omega) {
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  EXPECT_TRUE(eq.converged);
  const Linearization lin = Linearize(m, eq.q, SteadyDrive(m, omega));
  const Eigen::MatrixXd K = Eigen::MatrixXd(lin.K);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      0.5 * (K + K.transpose()), Eigen::MatrixXd(lin.M));
  std::vector<double> f;
  for (int i = 0; i < eig.eigenvalues().size(); ++i) {
    f.push_back(std::sqrt(std::max(eig.eigenvalues()(i), 0.0)) / kTwoPi);
  }
  return f;
}

// The case as BModes discretizes it: BModes' elements (el_loc), each with its properties
// constant, sampled at its midpoint (BModes.f90, "interpolate for tower or blade element props").
Case SampledAtElementMidpoints(const BModesBlade& b) {
  Case c = MakeCaseFromBModes(b);
  const SectionTable table(c.blade.sections);
  const double L = b.flexible_length();
  c.blade.sections.clear();
  c.blade.mesh.nodes_s.clear();
  for (double x : b.el_loc) c.blade.mesh.nodes_s.push_back(x * L);
  const std::vector<double>& nodes = c.blade.mesh.nodes_s;
  for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
    SectionStation st = table.At(0.5 * (nodes[e] + nodes[e + 1]));
    st.s = nodes[e];
    c.blade.sections.push_back(st);
    st.s = nodes[e + 1];
    c.blade.sections.push_back(st);
  }
  return c;
}

const std::string kTest01 = "bmodes_certtest/Test01_nonunif_blade.bmi";

// Test01 with BModes' own discretization (its 12 elements, sampled at their midpoints) and
// eigenproblem isolates the mapping: what is left is the element formulation (rotorbeam's
// exact geometric stiffness about the deflected equilibrium, BModes' about the undeformed
// blade) and the 5 digits of the .out file. Largest difference seen: 0.59% (mode 7); tolerance
// 1% over the ten lowest modes.
TEST(BModesImport, Test01MatchesBModesWithItsDiscretization) {
  const BModesBlade b = ReadBModesBlade(TestDir() + kTest01);
  const Case c = SampledAtElementMidpoints(b);
  const std::vector<double> ours = UndampedFrequencies(BuildModel(c), c.rotor.omega);
  const std::vector<double> bmodes =
      BModesFrequencies(TestDir() + "bmodes_certtest/Test01_nonunif_blade.out");
  ASSERT_EQ(bmodes.size(), 20u);
  for (int n = 0; n < 10; ++n) {
    EXPECT_NEAR(ours[n], bmodes[n], 0.01 * bmodes[n]) << "mode " << n + 1;
  }
}

// BModes' six lowest frequencies [Hz] of Test01 refined to 96 elements (each of its 12 split
// into 8 equal ones, el_loc otherwise as in the .bmi): BModes v3.00.00 (old-NWTC/BModes, commit
// c8a0b48, the source of bmodes_certtest/), built with gfortran, which reproduces the 12-element
// Test01_nonunif_blade.out digit for digit. BModes' eigensolver takes at most 1000 degrees of
// freedom (eig_gb, NMAX), about 110 elements, so 96 is near its finest. From 48 to 96 elements
// these moved by 0.04% (flap 1) to 0.4% (torsion 1): BModes samples each element at its
// midpoint, and the massive root is resolved only slowly.
constexpr double kBModesTest01At96[6] = {1.7793, 2.0011, 4.3337, 6.5983, 8.6571, 10.238};

// The case as written (read back from the YAML), with rotorbeam's full eigenproblem, against
// BModes refined to 96 elements. Tolerance 1%: what remains is BModes' own discretization
// (the 0.4% its torsion mode still moved from 48 to 96 elements), its 5 printed digits, the
// Coriolis terms it omits (0.1% on these modes) and its geometric stiffness about the
// undeformed blade.
TEST(BModesImport, Test01WithinOnePercentOfBModesAt96Elements) {
  const BModesBlade b = ReadBModesBlade(TestDir() + kTest01);
  const Case direct = MakeCaseFromBModes(b);
  const Case c = ReadCaseString(WriteBModesCaseYaml(b, direct), "imported.yaml");
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, c.rotor.omega);
  ASSERT_TRUE(eq.converged);
  const ModesResult modes = SolveModes(m, eq.q, c.rotor.omega, 8);
  const char* types[] = {"flap", "lag", "flap", "lag", "flap", "torsion"};
  for (int n = 0; n < 6; ++n) {
    const double f = modes.modes[n].frequency_hz, ref = kBModesTest01At96[n];
    EXPECT_NEAR(f, ref, 0.01 * ref) << "mode " << n + 1;
    EXPECT_STREQ(ToString(modes.modes[n].type), types[n]) << "mode " << n + 1;
    std::printf("Test01 mode %d (%s): rotorbeam %.5f Hz, BModes at 96 elements %.5g Hz, %+.3f%%\n",
                n + 1, types[n], f, ref, 100 * (f / ref - 1));
  }
  // The YAML text holds every value: it models the same blade as the case in memory.
  const std::vector<double> a = UndampedFrequencies(BuildModel(direct), direct.rotor.omega);
  const std::vector<double> r = UndampedFrequencies(m, c.rotor.omega);
  for (int n = 0; n < 10; ++n) EXPECT_NEAR(a[n], r[n], 1e-9 * a[n]) << n;
}

// The import's mesh (12 BModes elements split into 8 each) is converged: twice as fine moves
// the six lowest modes of Test01 by 0.006% at most (seen); tolerance 0.1%, a tenth of the 1%
// against BModes above.
TEST(BModesImport, Test01MeshIsConverged) {
  const BModesBlade b = ReadBModesBlade(TestDir() + kTest01);
  const Case c = MakeCaseFromBModes(b);
  ASSERT_EQ(c.blade.mesh.nodes_s.size(), 97u);
  Case fine = c;
  fine.blade.mesh.nodes_s.clear();
  for (std::size_t i = 0; i + 1 < c.blade.mesh.nodes_s.size(); ++i) {
    const double s0 = c.blade.mesh.nodes_s[i], s1 = c.blade.mesh.nodes_s[i + 1];
    fine.blade.mesh.nodes_s.push_back(s0);
    fine.blade.mesh.nodes_s.push_back(0.5 * (s0 + s1));
  }
  fine.blade.mesh.nodes_s.push_back(c.blade.mesh.nodes_s.back());
  const std::vector<double> f = UndampedFrequencies(BuildModel(c), c.rotor.omega);
  const std::vector<double> g = UndampedFrequencies(BuildModel(fine), c.rotor.omega);
  for (int n = 0; n < 6; ++n) EXPECT_NEAR(f[n], g[n], 1e-3 * g[n]) << "mode " << n + 1;
}

// A uniform blade written in BModes' format.
struct UniformBlade {
  double rot_rpm = 0, rpm_mult = 1, radius = 1, hub_rad = 0, precone = 0, bl_thp = 0;
  double tip_mass = 0, cm_loc = 0, cm_axial = 0;
  double ixx = 0, iyy = 0, izz = 0, ixy = 0, izx = 0, iyz = 0;
  double mults[10] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  double str_tw = 0, tw_iner = 0, mass_den = 1, flp_iner = 1e-9, edge_iner = 1e-9;
  double flp_stff = 1, edge_stff = 1e3, tor_stff = 1e3, axial_stff = 1e8;
  double cg = 0, sc = 0, tc = 0;
  int elements = 20;

  std::string Bmi() const {
    static const char* kMultNames[10] = {
        "sec_mass_mult",   "flp_iner_mult", "lag_iner_mult", "flp_stff_mult", "edge_stff_mult",
        "tor_stff_mult", "axial_stff_mult", "cg_offst_mult", "sc_offst_mult", "tc_offst_mult"};
    std::string t = "====== BModes v3.00 Main Input File ======\nuniform test blade\n\n";
    t += "--------- General parameters ---------\n";
    t += fmt::format("true  Echo\n1  beam_type\n{}  rot_rpm:\n{}  rpm_mult:\n{}  radius:\n"
                     "{}  hub_rad:\n{}  precone:\n{}  bl_thp:\n1  hub_conn:\n20  modepr:\n"
                     "t  TabDelim\nf  mid_node_tw\n\n",
                     rot_rpm, rpm_mult, radius, hub_rad, precone, bl_thp);
    t += fmt::format("--------- Blade-tip mass properties ---------\n{} tip_mass\n{} cm_loc\n"
                     "{} cm_axial\n{} ixx_tip\n{} iyy_tip\n{} izz_tip\n{} ixy_tip\n{} izx_tip\n"
                     "{} iyz_tip\n\n",
                     tip_mass, cm_loc, cm_axial, ixx, iyy, izz, ixy, izx, iyz);
    t += "--------- Distributed-property identifiers ---------\n1 id_mat:\n"
         "'uniform.dat' sec_props_file\n\nProperty scaling factors......\n";
    for (int k = 0; k < 10; ++k) t += fmt::format("{} {}:\n", mults[k], kMultNames[k]);
    t += fmt::format("\n--------- Finite element discretization ---------\n{} nselt:\n"
                     "Distance of element boundary nodes, el_loc()\n",
                     elements);
    for (int i = 0; i <= elements; ++i) t += fmt::format("{} ", double(i) / elements);
    return t + "\n\nEND of Main Input File Data\n";
  }
  std::string Dat() const {
    std::string t = "Blade section properties\n2 n_secs:\n\n"
                    "sec_loc str_tw tw_iner mass_den flp_iner edge_iner flp_stff edge_stff "
                    "tor_stff axial_stff cg_offst sc_offst tc_offst\n(-) (deg) ...\n";
    for (double s : {0.0, 1.0}) {
      t += fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {}\n", s, str_tw, tw_iner, mass_den,
                       flp_iner, edge_iner, flp_stff, edge_stff, tor_stff, axial_stff, cg, sc,
                       tc);
    }
    return t;
  }
  BModesBlade Read() const { return ReadBModesBladeString(Bmi(), "uniform.bmi", Dat()); }
  Case MakeCase() const { return MakeCaseFromBModes(Read()); }
};

// Frequencies [Hz] of the modes of one type among the 16 lowest; at least one.
std::vector<double> OfType(const Case& c, ModeType type, double omega) {
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  EXPECT_TRUE(eq.converged);
  std::vector<double> f = FrequenciesOfType(SolveModes(m, eq.q, omega, 16), type);
  if (f.empty()) {
    ADD_FAILURE() << "no " << ToString(type) << " mode among the 16 lowest";
    f.push_back(std::nan(""));
  }
  return f;
}

// The nondimensional rotating cantilever (L = m = EI_flap = 1, hub radius 0) entered in
// BModes' units (rpm): the table's lambda is the speed in rad/s. Same tolerance as the
// validation test of the same table: 1e-4 (20 elements ~1e-6, table rounding 5e-5).
TEST(BModesImport, UniformRotatingBladeReproducesThePublishedTable) {
  for (const RotatingCantileverRow& row : {kRotatingCantileverFlap[6], kRotatingCantileverFlap[12]}) {
    UniformBlade u;
    u.rot_rpm = row.lambda * 30 / std::numbers::pi;
    const Case c = u.MakeCase();
    ASSERT_NEAR(c.rotor.omega, row.lambda, 1e-12 * row.lambda);
    const std::vector<double> f = OfType(c, ModeType::flap, c.rotor.omega);
    ASSERT_GE(f.size(), 3u);
    for (int n = 0; n < 3; ++n) {
      EXPECT_NEAR(kTwoPi * f[n], row.omega_bar[n], 1e-4 * row.omega_bar[n])
          << "lambda " << row.lambda << " mode " << n + 1;
    }
  }
}

// rot_rpm 3 x rpm_mult 2 is the speed 6 rpm (User's Guide: the multiplier scales rot_rpm).
TEST(BModesImport, RotorSpeedMultiplierIsHonoured) {
  UniformBlade u;
  u.rot_rpm = 6 * 30 / std::numbers::pi / 2;
  u.rpm_mult = 2;
  const Case c = u.MakeCase();
  EXPECT_NEAR(c.rotor.omega, 6.0, 1e-12);
  EXPECT_NEAR(kTwoPi * OfType(c, ModeType::flap, c.rotor.omega)[0], kRotatingCantileverFlap[6].omega_bar[0],
              1e-4 * kRotatingCantileverFlap[6].omega_bar[0]);
}

// Each multiplier scales its property (User's Guide, "Property scaling factors"). Bending,
// torsion and axial frequencies of a uniform cantilever go as sqrt(stiffness / inertia), so a
// multiplier 2 moves them by sqrt(2) exactly up to the ~1e-9 rotary-inertia coupling.
TEST(BModesImport, PropertyMultipliersScaleTheirFrequencies) {
  UniformBlade base;  // lowest: flap 0.56 Hz, lag 1.1 Hz, axial 7.9 Hz
  base.edge_stff = 4;
  base.axial_stff = 1e3;
  struct Check {
    int mult;
    ModeType type;
    double ratio;
  };
  const Check checks[] = {{0, ModeType::flap, 1 / std::sqrt(2.0)},
                          {1, ModeType::torsion, std::sqrt(2.0 / 3.0)},
                          {2, ModeType::torsion, std::sqrt(2.0 / 3.0)},
                          {3, ModeType::flap, std::sqrt(2.0)},
                          {4, ModeType::lag, std::sqrt(2.0)},
                          {5, ModeType::torsion, std::sqrt(2.0)},
                          {6, ModeType::axial, std::sqrt(2.0)}};
  for (const Check& k : checks) {
    // Torsion among the lowest modes needs a polar inertia; bending needs none (rotary inertia
    // would not scale with sec_mass_mult).
    UniformBlade b = base;
    if (k.type == ModeType::torsion) {  // 2.2 Hz
      b.flp_iner = b.edge_iner = 0.01;
      b.tor_stff = 4;
    }
    UniformBlade u = b;
    u.mults[k.mult] = 2;
    const double f0 = OfType(b.MakeCase(), k.type, 0)[0];
    const double f1 = OfType(u.MakeCase(), k.type, 0)[0];
    EXPECT_NEAR(f1 / f0, k.ratio, 1e-6) << "multiplier " << k.mult << " (" << ToString(k.type) << ")";
  }
}

// The offset multipliers scale the offsets as BModes does (cg by cg_offst_mult, the tension
// center's distance from the shear center by tc_offst_mult x sc_offst_mult), with BModes'
// sign: positive toward the trailing edge = -xi.
TEST(BModesImport, OffsetMultipliersScaleTheOffsets) {
  UniformBlade u;
  u.cg = 0.02;
  u.sc = 0.01;
  u.tc = 0.05;
  u.flp_iner = u.edge_iner = 0.01;
  u.mults[7] = 2;
  u.mults[8] = 3;
  u.mults[9] = 0.5;
  u.axial_stff = 1e5;  // EA e^2 = 360 N m^2 with e = 0.06 m, below edge_stff 1000
  const SectionStation st = u.MakeCase().blade.sections[0];
  EXPECT_NEAR(st.I10, -u.mass_den * 2 * 0.02, 1e-15);
  EXPECT_NEAR(st.tension_center(0), -0.5 * 3 * (0.05 - 0.01), 1e-15);
  EXPECT_NEAR(st.EI_lag, u.edge_stff - u.axial_stff * 0.06 * 0.06, 1e-9);
  EXPECT_EQ(st.I01, 0.0);
  EXPECT_EQ(st.shear_center, Eigen::Vector2d::Zero());
}

// A cantilever with a tip mass M: 1 + cos(bL) cosh(bL) + mu bL (cos(bL) sinh(bL) - sin(bL)
// cosh(bL)) = 0, mu = M / (m L) (Euler-Bernoulli, e.g. Blevins, Formulas for Natural
// Frequency, table 8-1), solved here by bisection. 20 elements: 1e-5.
TEST(BModesImport, TipMassIsHonoured) {
  UniformBlade u;
  u.tip_mass = 0.5;
  const double mu = u.tip_mass / (u.mass_den * u.radius);
  const auto g = [mu](double x) {
    return 1 + std::cos(x) * std::cosh(x) +
           mu * x * (std::cos(x) * std::sinh(x) - std::sin(x) * std::cosh(x));
  };
  double lo = 0.5, hi = 1.875;
  for (int i = 0; i < 200; ++i) (g(lo) * g(0.5 * (lo + hi)) <= 0 ? hi : lo) = 0.5 * (lo + hi);
  const double expected = lo * lo / kTwoPi;  // L = m = EI = 1
  EXPECT_NEAR(OfType(u.MakeCase(), ModeType::flap, 0)[0], expected, 1e-5 * expected);
}

// The tip body's inertia becomes point masses with its mass, c.m. and inertia tensor; its
// axes are BModes' tip-section axes (x flap-normal, y toward the trailing edge, z radial),
// rotorbeam's (zeta, xi, eta) = (z, -y, x).
TEST(BModesImport, TipInertiaAndOffsetsAreHonoured) {
  UniformBlade u;
  u.tip_mass = 40;
  u.cm_loc = 0.05;
  u.cm_axial = 0.1;
  u.ixx = 4;    // lag: about eta (Test02's 10 breaks the triangle inequality: rejected)
  u.iyy = 1.75; // flap: about xi
  u.izz = 2.5;  // torsion: about zeta
  u.ixy = 0.3;
  u.izx = -0.2;
  u.iyz = 0.1;
  const Case c = u.MakeCase();
  double mass = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const PointMass& pm : c.blade.point_masses) {
    EXPECT_EQ(pm.s, 1.0);
    mass += pm.mass;
    first += pm.mass * pm.offset;
  }
  EXPECT_NEAR(mass, 40, 1e-12);
  const Eigen::Vector3d cm = first / mass;
  EXPECT_TRUE(cm.isApprox(Eigen::Vector3d(0.1, -0.05, 0), 1e-12)) << cm.transpose();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // about the c.m.
  for (const PointMass& pm : c.blade.point_masses) {
    const Eigen::Vector3d r = pm.offset - cm;
    J += pm.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  Eigen::Matrix3d expected;  // products: int xi eta = -ixy, int zeta xi = -iyz, int zeta eta = izx
  expected << 2.5, 0.1, -(-0.2), 0.1, 1.75, 0.3, -(-0.2), 0.3, 4;
  EXPECT_TRUE(J.isApprox(expected, 1e-12)) << J;
}

// precone and the hub radius are along the coned axis, positive toward the flap side (+z):
// the blade root at hub_rad (cos b, 0, sin b), the axis along (cos b, 0, sin b).
TEST(BModesImport, PreconeIsHonoured) {
  UniformBlade u;
  u.precone = 5;
  u.hub_rad = 0.2;
  u.radius = 1.2;
  const Model m = BuildModel(u.MakeCase());
  const double b = 5 * std::numbers::pi / 180;
  const Eigen::Vector3d along(std::cos(b), 0, std::sin(b));
  EXPECT_TRUE(m.p_HF.isApprox(0.2 * along, 1e-14)) << m.p_HF.transpose();
  EXPECT_TRUE((m.R_HF * Eigen::Vector3d::UnitX()).isApprox(along, 1e-14));
  EXPECT_NEAR(m.axis_length, 1.0, 1e-14);
}

// Pitch (bl_thp) and twist (str_tw) are both positive toward feather: a blade twisted by 10
// deg and pitched by -10 deg has its principal axes in the hub frame, so its lowest flap
// (z) frequency is that of EI_flap; pitched by +80 deg instead (90 deg in all), the z-motion
// is resisted by the edge stiffness. Euler-Bernoulli (beta_1 L)^2 / (2 pi), 20 elements: 1e-5.
TEST(BModesImport, PitchIsHonouredWithTheSignOfTheTwist) {
  constexpr double kBeta1L = 1.8751040687;
  const double eb = kBeta1L * kBeta1L / kTwoPi;  // L = m = 1, EI = 1
  UniformBlade u;
  u.edge_stff = 4;
  u.str_tw = u.tw_iner = 10;
  u.bl_thp = -10;
  EXPECT_NEAR(OfType(u.MakeCase(), ModeType::flap, 0)[0], eb * std::sqrt(u.flp_stff), 1e-5 * eb);
  u.bl_thp = 80;
  EXPECT_NEAR(OfType(u.MakeCase(), ModeType::flap, 0)[0], eb * std::sqrt(u.edge_stff), 1e-5 * eb);
  EXPECT_EQ(u.MakeCase().root[2].angle_deg, -80.0);
}

// Inertia axes turned from the structural ones (tw_iner != str_tw) give the rotated second
// moments, including the product I11 (which BModes v3 drops).
TEST(BModesImport, InertiaTwistRotatesTheSecondMoments) {
  UniformBlade u;
  u.edge_iner = 0.04;
  u.flp_iner = 0.01;
  u.str_tw = 0;
  u.tw_iner = 30;  // inertia axes at -30 deg in rotorbeam's sign, relative to the section frame
  const SectionStation st = u.MakeCase().blade.sections[0];
  const double d = -30 * std::numbers::pi / 180;
  EXPECT_NEAR(st.I20, 0.04 * std::cos(d) * std::cos(d) + 0.01 * std::sin(d) * std::sin(d), 1e-15);
  EXPECT_NEAR(st.I02, 0.04 * std::sin(d) * std::sin(d) + 0.01 * std::cos(d) * std::cos(d), 1e-15);
  EXPECT_NEAR(st.I11, 0.03 * std::sin(d) * std::cos(d), 1e-15);
  EXPECT_NEAR(st.I20 + st.I02, 0.05, 1e-15);
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// CRLF endings, tabs, extra blank and comment lines, el_loc over three lines, a Fortran 'd'
// exponent: the same blade.
TEST(BModesImport, ParserCopesWithUsersVariations) {
  const std::string dir = TestDir() + "bmodes_certtest/";
  const std::string bmi = Slurp(dir + "Test01_nonunif_blade.bmi");
  const std::string dat = Slurp(dir + "blade_sec_props.dat");
  std::string v = Replace(bmi, "60.0      rot_rpm:", "\n\n  ! a comment line\n60.0\trot_rpm:");
  v = Replace(v, "0.  0.08  0.16  0.24", "0.  0.08\n\n  0.16\t0.24\n");
  v = Replace(v, "35.0      radius:", "3.5d1 radius:");
  v = std::regex_replace(v, std::regex("\n"), "\r\n");
  const std::string d = std::regex_replace(dat, std::regex("\n"), "\r\n");
  const BModesBlade a = ReadBModesBladeString(bmi, "a.bmi", dat);
  const BModesBlade b = ReadBModesBladeString(v, "b.bmi", d);
  EXPECT_EQ(a.el_loc, b.el_loc);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.title, b.title);
  ASSERT_EQ(a.sections.size(), b.sections.size());
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    EXPECT_EQ(a.sections[i].flp_stff, b.sections[i].flp_stff);
    EXPECT_EQ(a.sections[i].tc_offst, b.sections[i].tc_offst);
  }
}

// BModes' edge_stff is about the shear-center line (Struct.f90: extension and the chordwise
// curvature coupled by -EA e, edge_stff the whole bending term), so a tension center offset
// e = tc_offst - sc_offst softens lag bending: with the axial force zero along a cantilever
// (free tip), EA u' = EA e kappa and the moment is (edge_stff - EA e^2) kappa. A lag tip force
// P then deflects the tip by P L^3 / (3 (edge_stff - EA e^2)); flap is unaffected
// (P L^3 / (3 flp_stff)). Here EA e^2 is a quarter of edge_stff. BModes itself, for this lag
// section (mass_den 1 kg/m, L = 1 m, not rotating), gives the first lag mode 15.316 Hz:
// 3.516/(2 pi) sqrt(750) = 15.325 Hz, where edge_stff = 1000 taken whole would give 17.70 Hz.
TEST(BModesImport, TensionCenterOffsetSoftensLagBendingByEAe2) {
  UniformBlade u;
  u.flp_stff = 2e3;
  u.edge_stff = 1e3;
  u.axial_stff = 1e6;
  u.sc = 0.01;
  u.tc = u.sc - std::sqrt(250.0 / u.axial_stff);  // EA e^2 = 250 N m^2
  const double EI_lag = u.edge_stff - 250.0;
  const Case c0 = u.MakeCase();
  ASSERT_NEAR(c0.blade.sections[0].EI_lag, EI_lag, 1e-9 * EI_lag);
  EXPECT_EQ(c0.blade.sections[0].EI_flap, u.flp_stff);
  const double P = 1e-4, L = u.radius;  // small: the linear response
  for (int axis : {1, 2}) {
    Case c = c0;
    ExternalLoad load;
    load.s = L;
    load.force(axis) = P;
    c.blade.loads.push_back(load);
    const Model m = BuildModel(c);
    const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
    ASSERT_TRUE(eq.converged);
    const double tip = TipDisplacement(m, eq.q)(axis);
    const double EI = axis == 1 ? EI_lag : u.flp_stff;
    EXPECT_NEAR(tip, P * L * L * L / (3 * EI), 1e-6 * P / EI) << "axis " << axis;
  }
}

// BModes' nodes are kept and each element split into equal ones, 96 elements at least; a
// blade of more than 1000 BModes elements (as many axis points, one at each node) is imported
// and read back; more than 2000, the case reader's limit, is refused naming nselt.
TEST(BModesImport, MeshKeepsBModesNodesAndSplitsItsElements) {
  UniformBlade u;
  u.elements = 20;
  const Case c = u.MakeCase();
  ASSERT_EQ(c.blade.mesh.nodes_s.size(), 101u);  // 20 x 5
  for (int i = 0; i <= 20; ++i) EXPECT_NEAR(c.blade.mesh.nodes_s[5 * i], i / 20.0, 1e-15);
  u.elements = 1500;
  const BModesBlade big = u.Read();
  const Case written =
      ReadCaseString(WriteBModesCaseYaml(big, MakeCaseFromBModes(big)), "big.yaml");
  EXPECT_EQ(written.blade.axis.size(), 1501u);
  EXPECT_EQ(BuildModel(written).element_count(), 1500);
  u.elements = 2001;
  try {
    u.Read();
    ADD_FAILURE() << "2001 elements accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nselt"), std::string::npos) << e.what();
  }
}

// Messages name the file, the line and the field.
TEST(BModesImport, BadInputNamesFileLineAndField) {
  UniformBlade u;
  const auto message = [&](const std::string& bmi, const std::string& dat) {
    try {
      ReadBModesBladeString(bmi, "u.bmi", dat);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string bmi = u.Bmi(), dat = u.Dat();
  EXPECT_EQ(message(Replace(bmi, "1  hub_conn:", "2  hub_conn:"), dat).rfind("u.bmi:13: hub_conn:", 0), 0u);
  EXPECT_EQ(message(Replace(bmi, "1  beam_type", "2  beam_type"), dat).rfind("u.bmi:6: beam_type:", 0), 0u);
  EXPECT_NE(message(Replace(bmi, "0 tip_mass", "x tip_mass"), dat).find("tip_mass"), std::string::npos);
  EXPECT_NE(message(Replace(bmi, "1 tor_stff_mult:", ""), dat).find("tor_stff_mult: missing"),
            std::string::npos);
  EXPECT_NE(message(bmi, Replace(dat, "2 n_secs:", "3 n_secs:")).find("uniform.dat"),
            std::string::npos);
}

}  // namespace
}  // namespace rotorbeam
