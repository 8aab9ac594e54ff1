#include "commands.h"

#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "console.h"
#include "interrupt.h"
#include "plotting.h"
#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/report/result_tables.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/numerical_health.h"
#include "rotorbeam/analysis/rotor_system.h"
#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/result_json.h"
#include "rotorbeam/mbs/model.h"
#include "value_range.h"

namespace rotorbeam {
namespace {

void WriteJson(const AnalysisOptions& opt, const nlohmann::json& j) {
  if (!opt.json.empty()) WriteFileAtomically(opt.json, j.dump(2) + "\n");
}

// The campbell JSON, streamed branch by branch to `path` ("-" = stdout), renamed when complete.
void WriteCampbellFile(const std::string& path, const CampbellResult& r, const Case& c,
                       const std::vector<std::string>& warnings) {
  if (path == "-") {
    WriteCampbellJson(r, c.inputs, warnings, std::cout);
    std::cout.flush();
    return;
  }
  AtomicFileStream file(path);
  WriteCampbellJson(r, c.inputs, warnings, file.stream());
  file.Commit();
}

}  // namespace

EquilibriumOptions NewtonOptions(const AnalysisOptions& opt) {
  EquilibriumOptions e;
  e.max_iterations = opt.max_iterations;
  return e;
}

void Say(const AnalysisOptions& opt, const std::string& text) {
  if (opt.quiet) return;
  (opt.json == "-" ? std::cerr : std::cout) << text;
}

void WarnIfUnstable(double omega, const std::string& instability) {
  if (instability.empty()) return;
  std::cerr << fmt::format("rotorbeam: warning: the equilibrium at omega = {:g} rad/s is "
                           "unstable: {}\n",
                           omega, instability);
}

std::vector<std::string> WarnIfUnhealthy(const Case& c, const Model& m) {
  const std::vector<std::string> warnings = CheckNumericalHealth(c, m);
  for (const std::string& w : warnings) {
    std::cerr << "rotorbeam: warning: " << c.source << ": " << w << "\n";
  }
  return warnings;
}

nlohmann::json JsonResult(nlohmann::json result, const Case& c,
                          const std::vector<std::string>& warnings) {
  result["warnings"] = warnings;
  return WithProvenance(std::move(result), c.inputs);
}

Case LoadCase(const std::string& path, const AnalysisOptions& opt) {
  Case c = ReadCaseFile(path);
  if (opt.omega) c.rotor.omega = *opt.omega;
  if (opt.shape_functions) c.model.shape_functions = *opt.shape_functions;
  return c;
}

int RunCheck(const std::string& path) {
  const Case c = ReadCaseFile(path);
  const Model m = BuildModel(c);
  WarnIfUnhealthy(c, m);
  std::cout << fmt::format(
      "{}: valid\n  name: {}\n  rotor: omega {:g} rad/s, {} blade(s)\n"
      "  blade: axis length {:.6g} m, mass {:.6g} kg, {} sections, {} point masses\n"
      "  mesh: {} elements, {} nodes, {} DOFs ({} free)\n"
      "  root: {} chain entries ({} hinges, {} rigid bodies); blade root at [{:.6g}, {:.6g}, "
      "{:.6g}] m in the hub frame\n",
      path, c.name, c.rotor.omega, c.rotor.blades, m.axis_length, m.blade_mass,
      c.blade.sections.size(), c.blade.point_masses.size(), m.element_count(),
      m.element_count() + 1, m.full_dofs(), m.free_dofs(), c.root.size(), m.hinge_count(),
      m.chain.bodies.size(), m.p_HF(0), m.p_HF(1),
      m.p_HF(2));
  if (!m.force_elements.empty()) {
    std::string names;
    for (const ForceElement& f : m.force_elements) names += (names.empty() ? "" : ", ") + f.name;
    std::cout << fmt::format("  force elements: {} ({}), each blade its own\n",
                             m.force_elements.size(), names);
  }
  if (!c.support.empty()) {
    std::string directions;
    for (const SupportAxisSpec& a : c.support)
      directions += (directions.empty() ? "" : ", ") + std::string(NameOf(a.direction));
    std::cout << fmt::format("  hub support: {}; the rotor has {} coordinates\n", directions,
                             RotorDofs(m));
  }
  for (const BladeChange& change : c.blade_changes) {
    std::string set;
    for (const auto& [path, value] : change.set)
      set += (set.empty() ? "" : ", ") + fmt::format("{} = {}", path, value);
    std::cout << fmt::format("  blade {} changed: {}\n", change.blade + 1, set);
  }
  return 0;
}

int RunEquilibrium(const std::string& path, const AnalysisOptions& opt) {
  const Case c = LoadCase(path, opt);
  const Model m = BuildModel(c);
  const std::vector<std::string> warnings = WarnIfUnhealthy(c, m);
  const EquilibriumResult eq = SolveReportedEquilibrium(m, c.rotor.omega, NewtonOptions(opt));
  if (!eq.converged) {
    std::cerr << "rotorbeam: " << eq.message << "\n";
    return 1;
  }
  const EquilibriumSummary s = Summarize(m.BladeModel(0), eq);
  Say(opt, FormatEquilibrium(s));
  WriteJson(opt, JsonResult(ToJson(s), c, warnings));
  if (!opt.out.empty()) {  // the deformed blade: table and picture
    std::filesystem::create_directories(opt.out);
    const std::string csv = opt.out + "/deflection.csv";
    WriteFileAtomically(csv, DeflectionCsv(m.BladeModel(0), eq.q));
    std::string error;
    if (!RunPlotting({"deflection", "--input", csv, "--out", opt.out + "/deflection", "--title",
                      fmt::format("{} at {:g} rad/s", c.name, c.rotor.omega)},
                     &error)) {
      std::cerr << "rotorbeam: " << error << "\n";
      return 1;
    }
  }
  return 0;
}

int RunModes(const std::string& path, const AnalysisOptions& opt) {
  const Case c = LoadCase(path, opt);
  RequireFixedHub(c, "modes");
  const Model m = BuildModel(c);
  const std::vector<std::string> warnings = WarnIfUnhealthy(c, m);
  const std::vector<EquilibriumResult> eqs =
      SolveRotorEquilibrium(m, c.rotor.omega, NewtonOptions(opt));
  if (!eqs.back().converged) {
    std::cerr << "rotorbeam: " << eqs.back().message << "\n";
    return 1;
  }
  const EquilibriumResult& eq = eqs.front();
  std::vector<Eigen::VectorXd> q;
  for (const EquilibriumResult& e : eqs) q.push_back(e.q);
  const ModesResult modes = SolveRotorModes(m, q, c.rotor.omega, opt.mode_count);
  if (!modes.ok) {
    std::cerr << "rotorbeam: " << modes.message << "\n";
    return 1;
  }
  WarnIfUnstable(c.rotor.omega, modes.instability);
  const EquilibriumSummary s = Summarize(m.BladeModel(0), eq);
  Say(opt, FormatEquilibrium(s) + FormatModes(modes, c.rotor.omega, c.rotor.blades));
  WriteJson(opt, JsonResult(ToJson(s, modes), c, warnings));
  if (!opt.out.empty()) {  // mode shapes: table and picture
    std::filesystem::create_directories(opt.out);
    const std::string csv = opt.out + "/mode_shapes.csv";
    WriteFileAtomically(csv, ModeShapesCsv(m, modes));
    std::string error;
    if (!RunPlotting({"modeshapes", "--input", csv, "--out", opt.out + "/mode_shapes",
                      "--title", fmt::format("{} at {:g} rad/s", c.name, c.rotor.omega)},
                     &error)) {
      std::cerr << "rotorbeam: " << error << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace rotorbeam

namespace rotorbeam {

void ReportSpeeds(const AnalysisOptions& opt, const char* what, int done, int all) {
  if (opt.quiet || !::isatty(2)) return;
  std::cerr << "\r" << what << ": " << done << "/" << all << " speeds" << (done == all ? "\n" : "")
            << std::flush;
}

int RunCampbell(const std::string& path, const AnalysisOptions& opt,
                const CampbellOptions& copt) {
  return RunCampbell(LoadCase(path, opt), opt, copt);
}

int RunCampbell(Case c, const AnalysisOptions& opt, const CampbellOptions& copt) {
  RequireFixedHub(c, "campbell");
  const std::vector<double> omega = ParseRange(
      copt.omega_range.empty() ? fmt::format("0:{}:11", c.rotor.omega) : copt.omega_range,
      {.name = "--omega-range", .unit = "rad/s, COUNT >= 2", .lo = 0, .hi = 1e6, .ascending = true,
       .min_count = 2, .max_count = 100000, .fields = "three fields"});
  const std::string reference =  // read and checked before the sweeps (bad input: exit 2)
      copt.reference.empty() ? std::string() : ReferencePointsCsv(copt.reference, c.rotor.omega);
  std::vector<std::pair<ShapeFunctions, CampbellResult>> runs = {{c.model.shape_functions, {}}};
  if (copt.overlay_shape_functions) {
    runs.push_back({c.model.shape_functions == ShapeFunctions::complemented
                        ? ShapeFunctions::translational
                        : ShapeFunctions::complemented,
                    {}});
  }
  std::vector<std::string> warnings;
  {
    // Ctrl-C: the speed under way is finished, the completed ones are kept.
    const InterruptScope ctrl_c;
    for (auto& [sf, result] : runs) {
      c.model.shape_functions = sf;
      const Model m = BuildModel(c);
      if (&result == &runs.front().second) warnings = WarnIfUnhealthy(c, m);
      result = SolveCampbell(
          m, omega, opt.mode_count,
          [&](int done, int all) { ReportSpeeds(opt, "campbell", done, all); },
          [&] { return !ctrl_c.interrupted(); }, NewtonOptions(opt));
      if (!result.ok) {
        std::cerr << "rotorbeam: campbell failed " << result.message << "\n";
        return 1;
      }
      if (result.interrupted) break;  // an overlay sweep is not started
    }
  }
  if (runs.front().second.interrupted) runs.resize(1);
  const CampbellResult& main = runs.front().second;
  for (size_t k = 0; k < main.instability.size(); ++k)
    WarnIfUnstable(main.omega[k], main.instability[k]);
  if (!opt.quiet) Say(opt, CampbellTable(main));
  if (!opt.json.empty()) WriteCampbellFile(opt.json, main, c, warnings);
  if (!opt.out.empty()) {
    std::filesystem::create_directories(opt.out);
    std::vector<std::string> args = {"campbell"};
    for (size_t i = 0; i < runs.size(); ++i) {
      const std::string name = ToString(runs[i].first);
      const std::string file = opt.out + "/campbell" + (i ? "_" + name : "") + ".json";
      WriteCampbellFile(file, runs[i].second, c, warnings);
      args.insert(args.end(), {"--input", file, "--label", "S " + name});
    }
    WriteFileAtomically(opt.out + "/campbell.csv", CampbellCsv(main));
    args.insert(args.end(), {"--out", opt.out + "/campbell", "--title", c.name});
    if (copt.per_rev) args.push_back("--per-rev");
    if (!reference.empty()) {
      WriteFileAtomically(opt.out + "/campbell_reference.csv", reference);
      args.insert(args.end(), {"--reference", opt.out + "/campbell_reference.csv"});
    }
    std::string error;
    if (!RunPlotting(args, &error)) {
      std::cerr << "rotorbeam: " << error << "\n";
      return 1;
    }
  }
  if (main.interrupted) {  // as simulate: the output is kept, marked incomplete, exit 1
    std::cerr << fmt::format(
        "rotorbeam: campbell interrupted after {} of {} speeds (the output up to there is kept, "
        "marked incomplete)\n",
        main.omega.size(), omega.size());
    return 1;
  }
  return 0;
}

}  // namespace rotorbeam
