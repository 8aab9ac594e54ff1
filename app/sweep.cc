// `rotorbeam sweep`: the equilibrium (and optionally the lowest modes) over collective pitch
// or rotor speed (analysis/sweep.h), its table, JSON, CSV and picture.

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <unistd.h>

#include "commands.h"
#include "interrupt.h"
#include "plotting.h"
#include "rotorbeam/analysis/rotor_system.h"
#include "rotorbeam/analysis/sweep.h"
#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/report/result_json.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"
#include "value_range.h"

namespace rotorbeam {
namespace {

constexpr long kMaxSweepPoints = 10000;

double Clock() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string SweepCsv(const SweepResult& run, const std::string& parameter, int mode_count) {
  std::string out = parameter;
  if (parameter != "omega_rad_s") out += ",omega_rad_s";
  out += ",converged,iterations,residual,tip_ux_m,tip_uy_m,tip_uz_m,tip_elastic_twist_deg";
  for (const std::string& h : run.hinge_names) out += "," + h;
  out += ",root_fx_N,root_fy_N,root_fz_N,root_mx_Nm,root_my_Nm,root_mz_Nm";
  for (int k = 1; k <= mode_count; ++k) out += fmt::format(",f{}_hz", k);
  out += "\n";
  for (const SweepPoint& p : run.points) {
    out += fmt::format("{:.10g}", p.value);
    if (parameter != "omega_rad_s") out += fmt::format(",{:.10g}", p.eq.omega);
    out += fmt::format(",{},{},{:.6e}", p.summary ? 1 : 0, p.eq.iterations, p.eq.residual);
    const size_t results = 4 + run.hinge_names.size() + 6;
    if (p.summary) {
      const EquilibriumSummary& s = *p.summary;
      for (int i = 0; i < 3; ++i) out += fmt::format(",{:.10g}", s.tip_displacement(i));
      out += fmt::format(",{:.10g}", s.tip_elastic_twist_deg);
      for (const std::string& h : run.hinge_names) out += fmt::format(",{:.10g}", s.hinges_deg.at(h));
      for (int i = 0; i < 3; ++i) out += fmt::format(",{:.10g}", s.root_loads.force(i));
      for (int i = 0; i < 3; ++i) out += fmt::format(",{:.10g}", s.root_loads.moment(i));
    } else {
      out += std::string(results, ',');
    }
    for (int k = 0; k < mode_count; ++k) {
      out += ",";
      if (p.modes && p.modes->ok && k < static_cast<int>(p.modes->modes.size()))
        out += fmt::format("{:.10g}", p.modes->modes[k].frequency_hz);
    }
    out += "\n";
  }
  return out;
}

std::string SweepTable(const SweepResult& run, const std::string& heading, int mode_count) {
  std::string out = fmt::format("{:>12} {:>5} {:>5} {:>10} {:>12} {:>13} {:>13} {:>13}", heading,
                                "conv", "iter", "residual", "twist [deg]", "tip ux [m]",
                                "tip uy [m]", "tip uz [m]");
  for (const std::string& h : run.hinge_names)
    out += fmt::format(" {:>11}", h.substr(0, h.size() - 4) + " [deg]");
  for (int k = 1; k <= mode_count; ++k) out += fmt::format(" {:>10}", fmt::format("f{} [Hz]", k));
  out += "\n";
  for (const SweepPoint& p : run.points) {
    out += fmt::format("{:12.5g} {:>5} {:5d} {:10.3e}", p.value, p.summary ? "yes" : "NO",
                       p.eq.iterations, p.eq.residual);
    if (p.summary) {
      const EquilibriumSummary& s = *p.summary;
      out += fmt::format(" {:12.6f} {: 13.6e} {: 13.6e} {: 13.6e}", s.tip_elastic_twist_deg,
                         s.tip_displacement(0), s.tip_displacement(1), s.tip_displacement(2));
      for (const std::string& h : run.hinge_names) out += fmt::format(" {:11.5f}", s.hinges_deg.at(h));
    } else {
      out += fmt::format(" {:>12} {:>13} {:>13} {:>13}", "-", "-", "-", "-");
      for (size_t i = 0; i < run.hinge_names.size(); ++i) out += fmt::format(" {:>11}", "-");
    }
    for (int k = 0; k < mode_count; ++k) {
      if (p.modes && p.modes->ok && k < static_cast<int>(p.modes->modes.size())) {
        out += fmt::format(" {:10.5f}", p.modes->modes[k].frequency_hz);
      } else {
        out += fmt::format(" {:>10}", "-");
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace

int RunSweep(const std::string& path, const AnalysisOptions& opt, const SweepOptions& sopt) {
  if (sopt.pitch.empty() == sopt.omega_range.empty()) {
    throw InputError("command line", "--pitch / --omega-range",
                     "give one of them: the parameter to sweep");
  }
  const bool pitch = !sopt.pitch.empty();
  const std::vector<double> values =
      pitch ? ParseRange(sopt.pitch, {.name = "--pitch", .unit = "degrees", .lo = -90, .hi = 90,
                                      .max_count = kMaxSweepPoints})
            : ParseRange(sopt.omega_range, {.name = "--omega-range", .unit = "rad/s", .lo = 0,
                                            .hi = 1e6, .max_count = kMaxSweepPoints});
  Case c = LoadCase(path, opt);
  RequireFixedHub(c, "sweep");
  c = BladeCase(c, 0);  // the sweep is blade 1's
  const std::vector<std::string> warnings = WarnIfUnhealthy(c, BuildModel(c));
  SweepRequest request;
  request.parameter = pitch ? SweepParameter::pitch : SweepParameter::omega;
  request.values = values;
  request.mode_count = sopt.mode_count;
  request.equilibrium = NewtonOptions(opt);
  // The case's pitch input, checked before anything is computed.
  const std::string input = pitch ? FindPitchInput(c).Describe() : "";
  const std::string parameter = ToString(request.parameter);

  std::vector<ShapeFunctions> choices = {c.model.shape_functions};
  if (sopt.overlay_shape_functions) {
    choices.push_back(c.model.shape_functions == ShapeFunctions::complemented
                          ? ShapeFunctions::translational
                          : ShapeFunctions::complemented);
  }
  // Progress on stderr for sweeps longer than a second (a terminal only).
  const bool progress = !opt.quiet && ::isatty(2);
  const double t0 = Clock();
  double t_last = t0;
  bool said = false;
  int done = 0;
  const int all = static_cast<int>(values.size() * choices.size());
  std::vector<SweepResult> runs;
  {
    const InterruptScope ctrl_c;
    // After each point: the progress, an instability said as found, Ctrl-C (the point under
    // way is finished, the completed ones are kept).
    const auto after_point = [&](const SweepPoint& p) {
      if (p.modes && p.modes->ok) WarnIfUnstable(p.eq.omega, p.modes->instability);
      ++done;
      const double now = Clock();
      if (progress && now - t0 > 1.0 && (now - t_last > 0.5 || done == all)) {
        t_last = now;
        said = true;
        std::cerr << fmt::format("\rsweep: {}/{} points", done, all) << std::flush;
      }
      return !ctrl_c.interrupted();
    };
    for (ShapeFunctions sf : choices) {
      c.model.shape_functions = sf;
      runs.push_back(SolveSweep(c, request, after_point));
      if (ctrl_c.interrupted()) break;  // an overlay sweep is not started
    }
  }
  if (said) std::cerr << "\n";
  const bool interrupted = runs.front().points.size() < values.size();
  if (interrupted || runs.back().points.size() < values.size()) runs.resize(1);

  const SweepResult& main = runs.front();
  const std::string heading = pitch ? "pitch [deg]" : "omega [rad/s]";
  std::string text = fmt::format(
      "sweep of {} over {}{}, S {}{}\n", c.name, parameter,
      pitch ? " (" + input + ")" : "", ToString(main.shape_functions),
      pitch ? fmt::format(", omega = {:g} rad/s", c.rotor.omega) : "");
  text += SweepTable(main, heading, sopt.mode_count);
  Say(opt, text);
  if (!opt.json.empty())
    WriteFileAtomically(opt.json,
                        JsonResult(ToJson(main), c, warnings).dump(2) +
                            "\n");
  if (!opt.out.empty()) {
    std::filesystem::create_directories(opt.out);
    WriteFileAtomically(opt.out + "/sweep.csv", SweepCsv(main, parameter, sopt.mode_count));
    std::vector<std::string> args = {"sweep"};
    for (size_t i = 0; i < runs.size(); ++i) {
      const std::string name = ToString(runs[i].shape_functions);
      const std::string file = opt.out + "/sweep" + (i ? "_" + name : "") + ".json";
      WriteFileAtomically(
          file, JsonResult(ToJson(runs[i]), c, warnings).dump(1) +
                    "\n");
      args.insert(args.end(), {"--input", file, "--label", "S " + name});
    }
    args.insert(args.end(),
                {"--out", opt.out + "/sweep", "--title",
                 pitch ? fmt::format("{} at {:g} rad/s", c.name, c.rotor.omega) : c.name});
    std::string error;
    if (!RunPlotting(args, &error)) {
      std::cerr << "rotorbeam: " << error << "\n";
      return 1;
    }
  }
  int failed = 0, points = 0;
  std::string first;
  for (const SweepResult& r : runs) {
    failed += r.failed;
    points += static_cast<int>(r.points.size());
    for (const SweepPoint& p : r.points) {
      if (first.empty() && !p.failure.empty())
        first = fmt::format("{} = {:g} (S {}): {}", parameter, p.value, ToString(r.shape_functions),
                            p.failure);
    }
  }
  if (interrupted) {
    std::cerr << fmt::format("rotorbeam: sweep interrupted after {} of {} points (the output up "
                             "to there is kept, marked incomplete)\n",
                             main.points.size(), values.size());
    return 1;
  }
  if (failed > 0) {
    std::cerr << fmt::format("rotorbeam: sweep: {} of {} points failed (marked converged false "
                             "in the results); the first at {}\n",
                             failed, points, first);
    return 1;
  }
  return 0;
}

}  // namespace rotorbeam
