// The verification table of docs/verification.md, regenerated: each row runs rotorbeam on a
// case with an independent reference (analytic formula, published table) and states the error and the
// tolerance it is held to. `--check FILE` compares with the table between the markers in
// FILE (a CTest test), `--update FILE` rewrites it; both fail if a row is out of tolerance.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "reference/propeller_moment.h"
#include "reference/rotating_cantilever.h"
#include "reference/uh60a.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/model.h"
#include "support/source_dir.h"
#include "support/test_cases.h"
#include "support/uh60a.h"

namespace rotorbeam {
namespace {

constexpr double kDeg = std::numbers::pi / 180, kTwoPi = 2 * std::numbers::pi;
const char* kBegin = "<!-- verification-table:begin -->";
const char* kEnd = "<!-- verification-table:end -->";
const char* kSensitivityBegin = "<!-- uh60a-sensitivity:begin -->";
const char* kSensitivityEnd = "<!-- uh60a-sensitivity:end -->";

struct Row {
  std::string what, reference_source;
  double reference, ours, tolerance;  // tolerance on |error|, relative unless absolute
  bool absolute;
  double Error() const { return absolute ? ours - reference : ours / reference - 1; }
  bool Ok() const { return std::abs(Error()) <= tolerance; }
};

std::vector<double> Frequencies(const Model& m, double omega, ModeType type) {
  const EquilibriumResult eq = SolveEquilibrium(m, omega);
  return FrequenciesOfType(SolveModes(m, eq.q, omega, 24), type);
}

void PropellerMoment(const std::string& src, std::vector<Row>* rows) {
  Case base = ReadCaseFile(src + "/cases/propeller_moment.yaml");
  for (ShapeFunctions sf : {ShapeFunctions::complemented, ShapeFunctions::translational}) {
    const bool com = sf == ShapeFunctions::complemented;
    Case c = base;
    c.model.shape_functions = sf;
    const PropellerMomentReference ref = PropellerMomentAnalytic(c);
    const Model m = BuildModel(c);
    const EquilibriumResult eq = SolveEquilibrium(m, 100.0);
    const std::string s = com ? "S complemented" : "S = S_tra";
    rows->push_back({"propeller moment, tip twist [deg], " + s,
                     com ? "eq. (17) exact; paper VAST-BAM -0.74" : "no propeller moment; paper 0",
                     com ? ref.theta_flex_exact_deg : 0.0, TipElasticTwist(m, eq.q) / kDeg,
                     com ? 7.5e-4 : 1e-9, true});
    const double rest = Frequencies(m, 0.0, ModeType::torsion).at(0);
    const double spin = Frequencies(m, 100.0, ModeType::torsion).at(0);
    if (com) {
      rows->push_back({"propeller moment, T1 at rest [Hz]", "sqrt(k/I); paper 9.10",
                       ref.f_rest_hz, rest, 1e-3, false});
      rows->push_back({"propeller moment, T1 at 100 rad/s [Hz], " + s,
                       "sqrt((k+k_p)/I), eq. (19); paper VAST-BAM 18.33", ref.f_omega_exact_hz,
                       spin, 1e-3, false});
    } else {
      rows->push_back({"propeller moment, T1 at 100 rad/s [Hz], " + s,
                       "no k_p: the rest value; paper VAST-BAM 9.37", rest, spin, 1e-6, false});
    }
  }
  for (double pitch : {10.0, 30.0}) {
    Case c = base;
    c.root.front().angle_deg = pitch;
    const PropellerMomentReference ref = PropellerMomentAnalytic(c);
    const Model m = BuildModel(c);
    const EquilibriumResult eq = SolveEquilibrium(m, 100.0);
    rows->push_back({fmt::format("propeller moment, tip twist [deg], pitch {:g} deg", pitch),
                     "eq. (17) exact", ref.theta_flex_exact_deg, TipElasticTwist(m, eq.q) / kDeg,
                     1e-3, false});
  }
}

void Cantilever(std::vector<Row>* rows) {
  const testing::UniformBeam b = testing::SlenderCantilever(20);
  const Model m = BuildModel(testing::UniformBeamCase(b));
  const double bl[3] = {1.8751040687, 4.6940911330, 7.8547574382};
  const auto flap = Frequencies(m, 0, ModeType::flap);
  for (int n = 0; n < 3; ++n) {
    rows->push_back({fmt::format("uniform cantilever, flap {} [Hz], 20 elements", n + 1),
                     "Euler-Bernoulli (beta L)^2",
                     bl[n] * bl[n] / (kTwoPi * 4.0) * std::sqrt(b.EI_flap / b.I00), flap.at(n),
                     5e-5, false});
  }
  rows->push_back({"uniform cantilever, axial 1 [Hz]", "sqrt(EA/m) / (4 L)",
                   std::sqrt(b.EA / b.I00) / (4 * b.length), Frequencies(m, 0, ModeType::axial).at(0),
                   1e-6, false});
  testing::UniformBeam t = b;
  t.I20 = t.I02 = 0.01;
  t.EI_flap = t.EI_lag = 1e7;
  rows->push_back({"uniform cantilever, torsion 1 [Hz]", "sqrt(GJ/I_p) / (4 L)",
                   std::sqrt(t.GJ / 0.02) / (4 * t.length),
                   Frequencies(BuildModel(testing::UniformBeamCase(t)), 0, ModeType::torsion).at(0), 1e-6,
                   false});
  Case cl = testing::UniformBeamCase(b);
  cl.blade.loads = {{.s = b.length, .force = Eigen::Vector3d(0, 0, 0.02),
                     .moment = Eigen::Vector3d::Zero(), .time = {}}};
  const Model ml = BuildModel(cl);
  rows->push_back({"cantilever tip deflection, tip load [m]", "P L^3 / (3 EI)",
                   0.02 * 8 / (3 * b.EI_flap), TipDisplacement(ml, SolveEquilibrium(ml, 0).q)(2),
                   1e-7, false});
  Case cg = testing::UniformBeamCase(b);
  cg.rotor.gravity = Eigen::Vector3d(0, 0, -1e-3);
  const Model mg = BuildModel(cg);
  rows->push_back({"cantilever tip deflection, own weight [m]", "w L^4 / (8 EI)",
                   -b.I00 * 1e-3 * 16 / (8 * b.EI_flap),
                   TipDisplacement(mg, SolveEquilibrium(mg, 0).q)(2), 1e-7, false});
  Case ct = testing::UniformBeamCase(b);
  for (SectionStation& st : ct.blade.sections) st.GA = Eigen::Vector2d(2e5, 5e4);
  ct.blade.loads = {{.s = b.length, .force = Eigen::Vector3d(0, 0, 0.02),
                     .moment = Eigen::Vector3d::Zero(), .time = {}}};
  const Model mt = BuildModel(ct);
  rows->push_back({"Timoshenko tip deflection [m]", "P L^3 / (3 EI) + P L / GA",
                   0.02 * 8 / (3 * b.EI_flap) + 0.02 * 2 / 5e4,
                   TipDisplacement(mt, SolveEquilibrium(mt, 0).q)(2), 1e-7, false});
}

void RotatingCantilever(std::vector<Row>* rows) {
  const Model m = BuildModel(testing::UniformBeamCase(testing::NondimensionalCantilever(20)));
  for (const RotatingCantileverRow& r : kRotatingCantileverFlap) {
    if (r.lambda != 6 && r.lambda != 12) continue;
    const auto f = Frequencies(m, r.lambda, ModeType::flap);
    for (int n = 0; n < 3; ++n) {
      rows->push_back({fmt::format("rotating cantilever, lambda {:g}, flap {}", r.lambda, n + 1),
                       "Wright et al. 1982 (reproduced independently)", r.omega_bar[n],
                       kTwoPi * f.at(n), 1e-4, false});
    }
  }
}

// Rigid flap and lag hinge modes of a uniform blade with hinge offset e (articulated_blade_test):
// nu_flap^2 = 1 + 3e/(2(1-e)) + k/(I Omega^2), nu_lag^2 = 3e/(2(1-e)) + k/(I Omega^2).
void Articulated(std::vector<Row>* rows) {
  constexpr double omega = 30.0, e = testing::RigidArticulated::e;
  const double offset = 1.5 * e / (1 - e), I = testing::RigidArticulated::HingeInertia();
  for (double spring : {0.0, 0.3}) {
    const Model m = BuildModel(
        testing::RigidArticulatedCase(omega, spring * I * omega * omega, spring * I * omega * omega));
    const EquilibriumResult eq = SolveEquilibrium(m, omega);
    const ModesResult modes = SolveModes(m, eq.q, omega, 4);
    double nu_flap = 0, nu_lag = 0;
    for (const Mode& mode : modes.modes) {
      if (!mode.rigid) continue;
      double& nu = mode.energy.flap > mode.energy.lag ? nu_flap : nu_lag;
      if (nu == 0) nu = mode.frequency_hz * kTwoPi / omega;
    }
    const std::string k = spring > 0 ? ", hinge springs k = 0.3 I Omega^2" : "";
    rows->push_back({"articulated rigid blade e = 0.05, flap [/rev]" + k,
                     "sqrt(1 + 3e/(2(1-e)) + k/(I Omega^2))", std::sqrt(1 + offset + spring),
                     nu_flap, 1e-4, false});
    rows->push_back({"articulated rigid blade e = 0.05, lag [/rev]" + k,
                     "sqrt(3e/(2(1-e)) + k/(I Omega^2))", std::sqrt(offset + spring), nu_lag,
                     1e-4, false});
  }
}

// The UH-60A case against the fan plot at 100% (validation/uh60a_test.cc): matched in
// frequency order, which tracking from 30% confirms; the mode's content in the row's name.
void Uh60aFanPlot(std::vector<Row>* rows) {
  const FanPlot fan = ReadFanPlot(testing::Uh60aFanPlotPath());
  const std::vector<double> published = fan.At(1.0);
  const Model m = BuildModel(testing::Uh60aCase());
  const std::vector<Mode> ours = testing::OscillatoryModes(m, testing::kUh60aOmega, 7);
  for (size_t i = 0; i < published.size(); ++i) {
    const EnergyFractions& e = ours[i].energy;
    std::vector<std::pair<double, std::string>> shares = {
        {e.flap, "flap"}, {e.lag, "lag"}, {e.torsion, "torsion"}, {e.axial, "axial"}};
    std::sort(shares.rbegin(), shares.rend());
    std::string content = fmt::format("{:.0f}% {}", 100 * shares[0].first, shares[0].second);
    if (shares[1].first > 0.1)
      content += fmt::format(", {:.0f}% {}", 100 * shares[1].first, shares[1].second);
    const std::string& label = fan.labels[i];
    rows->push_back({fmt::format("UH-60A at 100%, {} [Hz]; ours {}{}", label, content,
                                 label == "l1" ? " (the 3% criterion not met)" : ""),
                     "Bowen-Davies 2015 fan plot, digitized", published[i],
                     ours[i].frequency_hz, testing::Uh60aCriterion(label), false});
  }
}

// How the UH-60A's modes at 100% move with its two hub surrogates, beside the estimates of
// reference/uh60a.h (validation/uh60a_test.cc checks them).
std::string Uh60aSensitivityTable() {
  std::string t =
      "| surrogates | l1 [Hz] | l1 damping ratio (rigid blade) | lag 2 [Hz] | lag 2 damping "
      "ratio | most torsional mode [Hz] (torsion share) | torsion uncoupled: ours / rod [Hz] |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  const Case base = testing::Uh60aCase();
  const double w = testing::kUh60aOmega;
  struct Variant {
    std::string name;
    double pitch_link, damper;
  };
  Case nominal = base;
  const double k = testing::HingeStep(&nominal, HingeAxis::pitch).stiffness;
  const double c = testing::HingeStep(&nominal, HingeAxis::lag).damping;
  // 1e5, 2.5e3: the surrogates' values as the case file writes them
  auto sci = [](double x) {
    const int e = int(std::floor(std::log10(x)));
    return fmt::format("{:g}e{}", x / std::pow(10.0, e), e);
  };
  const std::string nominal_text = fmt::format("pitch link {} N m/rad, lag damper {} N m s/rad",
                                               sci(k), sci(c));
  for (const Variant& v :
       std::vector<Variant>{{"nominal: " + nominal_text, 1, 1},
                            {fmt::format("pitch link x0.5: {} N m/rad", sci(0.5 * k)), 0.5, 1},
                            {fmt::format("pitch link x2: {} N m/rad", sci(2 * k)), 2, 1},
                            {fmt::format("lag damper x0.5: {} N m s/rad", sci(0.5 * c)), 1, 0.5},
                            {fmt::format("lag damper x2: {} N m s/rad", sci(2 * c)), 1, 2}}) {
    const Case cv = testing::WithSurrogates(base, v.pitch_link, v.damper);
    const std::vector<Mode> modes = testing::OscillatoryModes(BuildModel(cv), w, 8);
    const Mode &l1 = testing::NthLagMode(modes, 0), &l2 = testing::NthLagMode(modes, 1);
    const Mode& tor = testing::MostTorsionalMode(modes);
    const Case dec = testing::TorsionDecoupled(cv);
    const Mode tor_dec =
        testing::MostTorsionalMode(testing::OscillatoryModes(BuildModel(dec), w, 8));
    t += fmt::format(
        "| {} | {:.3f} | {:.3f} ({:.3f}) | {:.2f} | {:.3f} | {:.2f} ({:.0f}%) | {:.2f} / {:.2f} |\n",
        v.name, l1.frequency_hz, l1.damping_ratio,
        RigidLagHinge(cv, w).damping_ratio, l2.frequency_hz, l2.damping_ratio, tor.frequency_hz,
        100 * tor.energy.torsion, tor_dec.frequency_hz, TorsionRodFrequency(dec, w));
  }
  return t;
}

std::string Table(const std::vector<Row>& rows) {
  std::string t = "| case | reference | reference value | rotorbeam | error | tolerance |\n";
  t += "|---|---|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    t += fmt::format("| {} | {} | {:.6g} | {:.6g} | {} | {} |\n", r.what, r.reference_source,
                     r.reference, r.ours,
                     // errors at round-off level are shown as a bound, so that the table
                     // does not change with the last bits of the arithmetic
                     std::abs(r.Error()) < 1e-8 ? std::string("< 1e-8")
                                                : fmt::format("{:.1e}", r.Error()),
                     fmt::format("{:.2g} {}", r.tolerance, r.absolute ? "abs." : "rel."));
  }
  return t;
}

}  // namespace
}  // namespace rotorbeam

int main(int argc, char** argv) {
  using namespace rotorbeam;
  const std::string src = testing::SourceDir();
  std::vector<Row> rows;
  PropellerMoment(src, &rows);
  Cantilever(&rows);
  RotatingCantilever(&rows);
  Articulated(&rows);
  Uh60aFanPlot(&rows);
  struct Block {
    const char *begin, *end;
    std::string text;
  };
  const std::vector<Block> blocks = {{kBegin, kEnd, Table(rows)},
                                     {kSensitivityBegin, kSensitivityEnd, Uh60aSensitivityTable()}};
  bool ok = true;
  for (const Row& r : rows) {
    if (!r.Ok()) {
      std::cerr << "out of tolerance: " << r.what << "\n";
      ok = false;
    }
  }
  if (argc == 3) {
    const std::string mode = argv[1], file = argv[2];
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    for (const Block& block : blocks) {
      const size_t a = text.find(block.begin), b = text.find(block.end);
      if (a == std::string::npos || b == std::string::npos || b < a) {
        std::cerr << file << ": no markers " << block.begin << " ... " << block.end << "\n";
        return 1;
      }
      const size_t start = a + std::string(block.begin).size() + 1;
      if (mode == "--check") {
        if (text.substr(start, b - start) != block.text) {
          std::cerr << file << ": the table after " << block.begin
                    << " is out of date; regenerate it with\n"
                    << "  ROTORBEAM_SOURCE_DIR=. build/validation/verification_report --update "
                    << file << "\nnew table:\n" << block.text;
          return 1;
        }
      } else if (mode == "--update") {
        text.replace(start, b - start, block.text);
      }
    }
    if (mode == "--update") std::ofstream(file) << text;
  } else {
    for (const Block& block : blocks) std::cout << block.text << "\n";
  }
  std::cout << (ok ? rows.size() : 0) << " passed, " << (ok ? 0 : rows.size()) << " failed\n";
  return ok ? 0 : 1;
}
