// `rotorbeam sweep`: the equilibrium (and optionally the lowest modes) over collective pitch
// or rotor speed, each point started from the previous one; one result table.
//
// Collective pitch is the root chain's control input: the neutral angle of the first pitch
// hinge's spring (the pitch link; the spring is its flexibility), else the angle of the first
// `rotate: pitch`. The swept value replaces the case's value.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <iostream>
#include <numbers>
#include <optional>
#include <unistd.h>

#include "commands.h"
#include "plotting.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/io/result_json.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"
#include "value_range.h"

namespace rotorbeam {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr long kMaxPoints = 10000;

// Ctrl-C: the current point is finished, the completed ones are kept (as simulate does).
std::atomic<bool> g_interrupted{false};

extern "C" void OnSweepInterrupt(int) { g_interrupted = true; }

// Where the sweep puts the pitch: root[step] is a pitch hinge (its neutral_deg) or a
// `rotate: pitch` (its angle_deg).
struct PitchInput {
  size_t step = 0;
  bool hinge = false;
  int hinge_index = -1;  // the model's hinge j of that step
  std::string Describe() const {
    return fmt::format("root[{}] {}", step,
                       hinge ? "pitch hinge neutral_deg" : "rotate: pitch angle_deg");
  }
};

PitchInput FindPitchInput(const Case& c) {
  std::optional<size_t> hinge, rotate;
  for (size_t i = 0; i < c.root.size(); ++i) {
    const RootStep& s = c.root[i];
    if (!hinge && s.kind == RootStep::Kind::hinge && s.hinge == HingeAxis::pitch) hinge = i;
    if (!rotate && s.kind == RootStep::Kind::rotate && s.rotate == RotateAxis::pitch) rotate = i;
  }
  PitchInput p;
  if (hinge) {
    p.step = *hinge;
    p.hinge = true;
    if (!(c.root[p.step].stiffness > 0)) {
      throw InputError(c.source, fmt::format("root[{}].stiffness", p.step),
                       "--pitch sets the pitch hinge spring's neutral_deg, which a hinge "
                       "without a spring does not hold: give the pitch hinge a stiffness "
                       "(the pitch link's)");
    }
  } else if (rotate) {
    p.step = *rotate;
  } else {
    throw InputError(c.source, "root", "the case has no pitch to sweep (--pitch): its root "
                     "chain has neither a pitch hinge with a spring (the sweep sets its "
                     "neutral_deg) nor a `rotate: pitch` (the sweep sets its angle_deg)");
  }
  return p;
}

void SetPitch(Case* c, const PitchInput& p, double pitch_deg) {
  RootStep& s = c->root[p.step];
  (p.hinge ? s.neutral_deg : s.angle_deg) = pitch_deg;
}

// Console text goes to stdout unless the JSON does, or --quiet.
void Say(const AnalysisOptions& opt, const std::string& text) {
  if (opt.quiet) return;
  (opt.json == "-" ? std::cerr : std::cout) << text;
}

const char* Name(ShapeFunctions sf) {
  return sf == ShapeFunctions::complemented ? "complemented" : "translational";
}

struct SweepPoint {
  double value = 0;  // the swept parameter
  EquilibriumResult eq;
  std::optional<EquilibriumSummary> summary;  // converged points only
  std::optional<nlohmann::json> modes;        // with --modes, converged points only
  std::optional<bool> stable;                 // with the modes: ModesResult::stable
  std::string failure;                        // why the point failed ("" = it did not)
};

struct SweepRun {
  ShapeFunctions shape_functions;
  std::vector<SweepPoint> points;
  std::vector<std::string> hinge_names;  // "<name>_deg", the model's order
  int failed = 0;
};

double Clock() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

SweepRun RunOne(Case c, const AnalysisOptions& opt, const SweepOptions& sopt, bool pitch,
                const PitchInput& pin, const std::vector<double>& values,
                const std::function<void()>& tick) {
  SweepRun run;
  run.shape_functions = c.model.shape_functions;
  EquilibriumOptions eopt;
  eopt.max_iterations = opt.max_iterations;
  std::optional<Model> model;  // a speed sweep keeps one model; a pitch sweep rebuilds it
  Eigen::VectorXd q_last;      // the last converged point: the next one's start
  double value_last = 0;
  for (double v : values) {
    if (g_interrupted) break;
    if (pitch) {
      SetPitch(&c, pin, v);
      model.reset();
    }
    if (!model) model.emplace(BuildModel(c));
    const Model& m = *model;
    if (run.hinge_names.empty()) {
      for (int j = 0; j < m.hinge_count(); ++j)
        run.hinge_names.push_back(m.chain.hinges[j].name + "_deg");
    }
    const double omega = pitch ? c.rotor.omega : v;
    Eigen::VectorXd start = q_last;
    // The control input turns the whole blade on the pitch link: predict the pitch hinge's
    // angle to move with it.
    if (q_last.size() && pitch && pin.hinge)
      start(m.HingeIndex(pin.hinge_index)) += (v - value_last) * kDeg;
    SweepPoint pt;
    pt.value = v;
    pt.eq = SolveEquilibrium(m, omega, eopt, q_last.size() ? &start : nullptr);
    if (pt.eq.converged) {
      q_last = pt.eq.q;
      value_last = v;
      pt.summary = Summarize(m, pt.eq);
      if (sopt.mode_count > 0) {
        const ModesResult modes = SolveModes(m, pt.eq.q, omega, sopt.mode_count);
        if (modes.ok) {
          pt.modes = ToJson(*pt.summary, modes)["modes"];
          pt.stable = modes.stable;
          WarnIfUnstable(omega, modes.instability);
        } else {
          pt.failure = "modes: " + modes.message;
        }
      }
    } else {
      pt.failure = pt.eq.message;
    }
    if (!pt.failure.empty()) ++run.failed;
    run.points.push_back(std::move(pt));
    tick();
  }
  return run;
}

nlohmann::json SweepJson(const SweepRun& run, const std::string& parameter,
                         const std::vector<double>& values, const std::string& input) {
  const bool completed = run.points.size() == values.size();
  nlohmann::json sweep = {{"parameter", parameter},
                          {"values", std::vector<double>(values.begin(),
                                                         values.begin() + run.points.size())},
                          {"shape_functions", Name(run.shape_functions)},
                          {"completed", completed},
                          {"interrupted", !completed}};
  if (!input.empty()) sweep["input"] = input;
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : run.points) {
    nlohmann::json j;
    if (p.summary) {
      j = ToJson(*p.summary);
    } else {  // the same keys, the results null
      j = {{"omega", p.eq.omega},          {"converged", false},
           {"iterations", p.eq.iterations}, {"residual", p.eq.residual},
           {"tip", nullptr},               {"hinges", nullptr},
           {"root_loads", nullptr}};
    }
    if (!p.failure.empty()) j["message"] = p.failure;
    if (p.stable) j["stable"] = *p.stable;
    if (p.modes) j["modes"] = *p.modes;
    points.push_back(std::move(j));
  }
  return {{"sweep", sweep}, {"points", points}};
}

std::string SweepCsv(const SweepRun& run, const std::string& parameter, int mode_count) {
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
      if (p.modes && k < static_cast<int>(p.modes->size()))
        out += fmt::format("{:.10g}", (*p.modes)[k]["frequency_hz"].get<double>());
    }
    out += "\n";
  }
  return out;
}

std::string SweepTable(const SweepRun& run, const std::string& heading, int mode_count) {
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
      if (p.modes && k < static_cast<int>(p.modes->size())) {
        out += fmt::format(" {:10.5f}", (*p.modes)[k]["frequency_hz"].get<double>());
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
                                      .max_count = kMaxPoints})
            : ParseRange(sopt.omega_range, {.name = "--omega-range", .unit = "rad/s", .lo = 0,
                                            .hi = 1e6, .max_count = kMaxPoints});
  Case c = LoadCase(path, opt);
  const std::vector<std::string> warnings = WarnIfUnhealthy(c, BuildModel(c));
  PitchInput pin;
  if (pitch) {
    pin = FindPitchInput(c);
    if (pin.hinge) {
      int j = 0;  // the model's hinges are the chain's, in order
      for (size_t i = 0; i < pin.step; ++i) j += c.root[i].kind == RootStep::Kind::hinge;
      pin.hinge_index = j;
    }
  }
  const std::string parameter = pitch ? "pitch_deg" : "omega_rad_s";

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
  const auto tick = [&] {
    ++done;
    const double now = Clock();
    if (progress && now - t0 > 1.0 && (now - t_last > 0.5 || done == all)) {
      t_last = now;
      said = true;
      std::cerr << fmt::format("\rsweep: {}/{} points", done, all) << std::flush;
    }
  };
  std::vector<SweepRun> runs;
  g_interrupted = false;
  const auto previous = std::signal(SIGINT, OnSweepInterrupt);
  for (ShapeFunctions sf : choices) {
    c.model.shape_functions = sf;
    runs.push_back(RunOne(c, opt, sopt, pitch, pin, values, tick));
    if (g_interrupted) break;  // an overlay sweep is not started
  }
  std::signal(SIGINT, previous);
  if (said) std::cerr << "\n";
  const bool interrupted = runs.front().points.size() < values.size();
  if (interrupted || runs.back().points.size() < values.size()) runs.resize(1);

  const std::string input = pitch ? pin.Describe() : "";
  const SweepRun& main = runs.front();
  const std::string heading = pitch ? "pitch [deg]" : "omega [rad/s]";
  std::string text = fmt::format(
      "sweep of {} over {}{}, S {}{}\n", c.name, parameter,
      pitch ? " (" + input + ")" : "", Name(main.shape_functions),
      pitch ? fmt::format(", omega = {:g} rad/s", c.rotor.omega) : "");
  text += SweepTable(main, heading, sopt.mode_count);
  Say(opt, text);
  if (!opt.json.empty())
    WriteFileAtomically(opt.json,
                        JsonResult(SweepJson(main, parameter, values, input), c, warnings).dump(2) +
                            "\n");
  if (!opt.out.empty()) {
    std::filesystem::create_directories(opt.out);
    WriteFileAtomically(opt.out + "/sweep.csv", SweepCsv(main, parameter, sopt.mode_count));
    std::vector<std::string> args = {"sweep"};
    for (size_t i = 0; i < runs.size(); ++i) {
      const std::string name = Name(runs[i].shape_functions);
      const std::string file = opt.out + "/sweep" + (i ? "_" + name : "") + ".json";
      WriteFileAtomically(
          file, JsonResult(SweepJson(runs[i], parameter, values, input), c, warnings).dump(1) +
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
  for (const SweepRun& r : runs) {
    failed += r.failed;
    points += static_cast<int>(r.points.size());
    for (const SweepPoint& p : r.points) {
      if (first.empty() && !p.failure.empty())
        first = fmt::format("{} = {:g} (S {}): {}", parameter, p.value, Name(r.shape_functions),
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
