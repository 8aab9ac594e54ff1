#include "console.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace rotorbeam {

std::string FormatEquilibrium(const EquilibriumSummary& s) {
  std::string out = fmt::format(
      "equilibrium at omega = {:g} rad/s: {} in {} iterations, residual {:.3e}\n", s.omega,
      s.converged ? "converged" : "NOT converged", s.iterations, s.residual);
  out += fmt::format("  tip displacement (FFR) [m]:  {: .6e} {: .6e} {: .6e}\n",
                     s.tip_displacement(0), s.tip_displacement(1), s.tip_displacement(2));
  out += fmt::format("  tip elastic twist [deg]:     {: .6f}\n", s.tip_elastic_twist_deg);
  out += fmt::format("  root force (FFR) [N]:        {: .6e} {: .6e} {: .6e}\n",
                     s.root_loads.force(0), s.root_loads.force(1), s.root_loads.force(2));
  out += fmt::format("  root moment (FFR) [N m]:     {: .6e} {: .6e} {: .6e}\n",
                     s.root_loads.moment(0), s.root_loads.moment(1), s.root_loads.moment(2));
  for (const auto& [name, value] : s.hinges_deg) out += fmt::format("  {}: {:.6f}\n", name, value);
  for (const auto& [name, value] : s.support) out += fmt::format("  support {}: {: .6e}\n", name, value);
  for (const ForceElementReport& f : s.force_elements) {
    if (f.type == ForceElementSpec::Type::spring_damper) {
      out += fmt::format("  {} ({}): elongation {: .6e} m, force {: .6e} N\n", f.name,
                         NameOf(f.type), f.deflection(0), f.load(0));
      continue;
    }
    out += fmt::format("  {} ({}, in the frame of from): translation [m] {: .6e} {: .6e} "
                       "{: .6e}, rotation [rad] {: .6e} {: .6e} {: .6e}\n"
                       "      force [N] {: .6e} {: .6e} {: .6e}, moment [N m] {: .6e} {: .6e} "
                       "{: .6e}\n",
                       f.name, NameOf(f.type), f.deflection(0), f.deflection(1), f.deflection(2), f.deflection(3),
                       f.deflection(4), f.deflection(5), f.load(0), f.load(1), f.load(2),
                       f.load(3), f.load(4), f.load(5));
  }
  return out;
}

std::string FormatModes(const ModesResult& modes, double omega, int blades) {
  const double rev_hz = std::abs(omega) / (2 * std::numbers::pi);
  const bool by_blade = blades > 1;
  std::string out =
      fmt::format("{:>3}  {}{:>12}  {:>9}  {:>10}  {:>11}  {:<13} {:>6} {:>6} {:>7} {:>6}\n", "#",
                  by_blade ? "blade  x  " : "", "f [Hz]", "f [/rev]", "damping", "Re [1/s]",
                  "type", "flap", "lag", "torsion", "axial");
  int i = 0;
  bool any_overdamped = false;
  for (const Mode& m : modes.modes) {
    ++i;
    if (m.multiplicity == 0) continue;  // another blade's copy, counted in `x`
    const std::string per_rev = rev_hz > 0 ? fmt::format("{:9.4f}", m.frequency_hz / rev_hz)
                                           : std::string(9, '-');
    const std::string blade =
        by_blade ? fmt::format("{:>5} {:>2}  ", m.blade + 1, m.multiplicity) : "";
    const std::string frequency =
        m.overdamped() ? fmt::format("{:>12}", "overdamped") : fmt::format("{:12.5f}", m.frequency_hz);
    any_overdamped = any_overdamped || m.overdamped();
    const std::string type = std::string(ToString(m.type)) + (m.rigid ? " (rigid)" : "");
    out += fmt::format(
        "{:>3}  {}{}  {}  {:10.3e}  {:11.4e}  {:<13} {:6.3f} {:6.3f} {:7.3f} {:6.3f}\n", i,
        blade, frequency, m.overdamped() ? std::string(9, '-') : per_rev, m.damping_ratio,
        m.real_part(), type, m.energy.flap, m.energy.lag, m.energy.torsion, m.energy.axial);
  }
  if (any_overdamped)
    out += "  overdamped: a real root, decaying at the rate Re without oscillating; it is not "
           "counted in --modes\n";
  if (by_blade)
    out += "  x: the number of blades with this mode (identical blades' modes are listed once)\n";
  return out;
}

std::string CampbellTable(const CampbellResult& c) {
  std::string out = fmt::format("{:>12}", "omega [rad/s]");
  for (const CampbellBranch& b : c.branches) out += fmt::format(" {:>11}", b.label);
  out += "   (frequency [Hz])\n";
  for (size_t k = 0; k < c.omega.size(); ++k) {
    out += fmt::format("{:12.4f}", c.omega[k]);
    for (const CampbellBranch& b : c.branches)
      out += b.overdamped[k] ? fmt::format(" {:>11}", "-") : fmt::format(" {:11.5f}", b.frequency_hz[k]);
    out += "\n";
  }
  const bool any_overdamped = std::any_of(c.branches.begin(), c.branches.end(), [](const auto& b) {
    return std::find(b.overdamped.begin(), b.overdamped.end(), true) != b.overdamped.end();
  });
  if (any_overdamped)
    out += "  -: overdamped at that speed (a real root; its decay rate is the JSON's real_part)\n";
  return out;
}

std::string StabilityTable(const StabilityResult& s) {
  std::string out = fmt::format(
      "rotor stability ({}, {} modes per blade), the least stable mode at each speed:\n",
      s.method == StabilityMethod::mbc ? "multiblade coordinates" : "Floquet", s.modes);
  out += fmt::format("{:>13}  {:<24} {:>14} {:>15} {:>13}\n", "omega [rad/s]", "mode",
                     "frequency [Hz]", "real part [1/s]", "damping ratio");
  for (size_t k = 0; k < s.omega.size(); ++k) {
    if (!s.failure[k].empty()) {
      out += fmt::format("{:13.4f}  failed: {}\n", s.omega[k], s.failure[k]);
      continue;
    }
    const StabilityBranch* least = nullptr;
    for (const StabilityBranch& b : s.branches)
      if (!std::isnan(b.real_part[k]) && (!least || b.real_part[k] > least->real_part[k])) least = &b;
    if (!least) continue;
    out += fmt::format("{:13.4f}  {:<24} {:14.5f} {:15.6g} {:13.6f}{}\n", s.omega[k], least->label,
                       least->frequency_hz[k], least->real_part[k], least->damping_ratio[k],
                       s.unstable_at[k] ? "  UNSTABLE" : "");
  }
  int unresolved = 0;
  for (int u : s.unresolved) unresolved = std::max(unresolved, u);
  if (unresolved > 0) {
    out += fmt::format("(up to {} roots per speed decay by more than 1e8 in a revolution, beyond "
                       "what Floquet theory resolves: left out, stable)\n",
                       unresolved);
  }
  if (s.unstable.empty()) out += "stable at every speed solved\n";
  for (const UnstableRange& u : s.unstable) {
    out += fmt::format("unstable from {:g} to {:g} rad/s, the largest real part {:.6g} 1/s\n",
                       u.from, u.to, u.max_real_part);
  }
  return out;
}

}  // namespace rotorbeam
