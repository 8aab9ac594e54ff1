// `rotorbeam demo`: the paper's section 3.1 (propeller moment) with both shape-function
// choices, beside the paper's Tables 2 and 3 and the analytic solution (eqs. 17-19).

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <numbers>

#include "commands.h"
#include "demo_case.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/model.h"
#include "reference/propeller_moment.h"

namespace rotorbeam {
namespace {

struct DemoRow {
  double twist_deg = 0;   // theta_flex at Omega
  double f_rest_hz = 0;   // first torsion frequency at 0
  double f_omega_hz = 0;  // ... at Omega
};

double FirstTorsionHz(const Model& m, double omega, const Eigen::VectorXd& q) {
  const std::vector<double> f = FrequenciesOfType(SolveModes(m, q, omega, 6), ModeType::torsion);
  return f.empty() ? std::nan("") : f.front();
}

DemoRow Run(Case c, ShapeFunctions sf) {
  c.model.shape_functions = sf;
  const Model m = BuildModel(c);
  const double omega = c.rotor.omega;
  const EquilibriumResult rest = SolveEquilibrium(m, 0.0);
  const EquilibriumResult spin = SolveEquilibrium(m, omega);
  DemoRow row;
  row.twist_deg = TipElasticTwist(m, spin.q) * 180 / std::numbers::pi;
  row.f_rest_hz = FirstTorsionHz(m, 0.0, rest.q);
  row.f_omega_hz = FirstTorsionHz(m, omega, spin.q);
  return row;
}

}  // namespace

int RunDemo(const AnalysisOptions& opt) {
  const Case c = ReadCaseString(kDemoCaseYaml, "cases/propeller_moment.yaml");
  const PropellerMomentReference ref = PropellerMomentAnalytic(c);
  const DemoRow tra = Run(c, ShapeFunctions::translational);
  const DemoRow com = Run(c, ShapeFunctions::complemented);
  std::string out;
  out += "rotorbeam demo: the propeller moment (Weiss & Merlis, section 3.1)\n";
  out += fmt::format("case cases/propeller_moment.yaml: Omega = {:g} rad/s, pre-pitch {:g} deg\n\n",
                     c.rotor.omega, ref.theta_pre_deg);
  out += "Table 2. Equilibrium elastic tip twist theta_flex [deg]\n";
  out += fmt::format("  {:<34} {:>8} {:>10}\n", "", "paper", "rotorbeam");
  out += fmt::format("  {:<34} {:>8} {:>10.4f}\n", "analytic, eq. (18) small angle", "-0.75",
                     ref.theta_flex_small_deg);
  out += fmt::format("  {:<34} {:>8} {:>10.4f}\n", "analytic, eq. (17) exact", "",
                     ref.theta_flex_exact_deg);
  out += fmt::format("  {:<34} {:>8} {:>10.4f}\n", "S = S_tra", "0", tra.twist_deg);
  out += fmt::format("  {:<34} {:>8} {:>10.4f}\n\n", "S = S_tra - u_A~ S_rot", "-0.74",
                     com.twist_deg);
  out += "Table 3. First torsion eigenfrequency [Hz]\n";
  out += fmt::format("  {:<34} {:>8} {:>9}   {:>8} {:>9}\n", "", "0 rad/s", "", "Omega", "");
  out += fmt::format("  {:<34} {:>8} {:>9}   {:>8} {:>9}\n", "", "paper", "rotorbeam", "paper",
                     "rotorbeam");
  out += fmt::format("  {:<34} {:>8} {:>9.3f}   {:>8} {:>9.3f}\n", "analytic, sqrt((k+k_p)/I)",
                     "9.10", ref.f_rest_hz, "18.19", ref.f_omega_hz);
  out += fmt::format("  {:<34} {:>8} {:>9.3f}   {:>8} {:>9.3f}\n", "S = S_tra", "9.10",
                     tra.f_rest_hz, "9.37", tra.f_omega_hz);
  out += fmt::format("  {:<34} {:>8} {:>9.3f}   {:>8} {:>9.3f}\n", "S = S_tra - u_A~ S_rot",
                     "9.10", com.f_rest_hz, "18.33", com.f_omega_hz);
  out += "\nThe paper's VAST-BAM values (9.37, 18.33 Hz, -0.74 deg) also hold a tension-torsion\n"
         "stiffening that the analytic model and this case leave out; calibrated to the 9.37 Hz,\n"
         "it gives 18.26 Hz and -0.741 deg here (docs/verification.md, 'The paper's section 3.1').\n";
  // The Campbell diagram of the torsion branch, both shape-function choices (paper Table 3
  // as a curve over speed).
  AnalysisOptions sweep = opt;
  sweep.quiet = true;
  sweep.mode_count = 1;
  if (sweep.out.empty()) sweep.out = "rotorbeam-demo";
  CampbellOptions copt;
  copt.omega_range = fmt::format("0:{}:21", c.rotor.omega);
  copt.overlay_shape_functions = true;
  Case cc = c;
  cc.model.shape_functions = ShapeFunctions::complemented;
  const int status = RunCampbell(cc, sweep, copt);
  if (status == 0) {
    out += fmt::format("\nCampbell diagram of the first torsion mode, both S: {0}/campbell.png, "
                       "{0}/campbell.svg (data: {0}/campbell.csv, {0}/campbell*.json)\n",
                       sweep.out);
  }
  if (!opt.quiet) std::cout << out;
  return status;
}

}  // namespace rotorbeam
