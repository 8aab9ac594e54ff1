// `rotorbeam stability` (docs/cli.md, "stability"): the whole rotor's modes in the
// non-rotating frame over rotor speed, the unstable ranges, their picture.

#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "commands.h"
#include "console.h"
#include "interrupt.h"
#include "plotting.h"
#include "rotorbeam/analysis/stability.h"
#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/report/result_json.h"
#include "rotorbeam/report/result_tables.h"
#include "value_range.h"

namespace rotorbeam {

int RunStability(const std::string& path, const AnalysisOptions& opt,
                 const StabilityCommandOptions& so) {
  const Case c = LoadCase(path, opt);
  const std::string range =
      so.omega_range.empty() ? fmt::format("0:{}:11", c.rotor.omega) : so.omega_range;
  const std::vector<double> omega = ParseRange(
      range, {.name = "--omega-range", .unit = "rad/s, COUNT >= 2", .lo = 0, .hi = 1e6,
              .ascending = true, .min_count = 2, .max_count = 100000, .fields = "three fields"});
  if (!(omega.front() < omega.back())) {
    throw InputError("command line", "--omega-range",
                     fmt::format("increasing speeds, START < STOP, got '{}'", range));
  }
  const Model model = BuildModel(c);
  StabilityOptions sto;
  sto.method = so.method;
  sto.modes = opt.mode_count;
  sto.threads = so.threads;
  sto.equilibrium = NewtonOptions(opt);
  CheckStabilityRequest(c, model, sto);
  const std::vector<std::string> warnings = WarnIfUnhealthy(c, model);
  StabilityResult res;
  {
    const InterruptScope ctrl_c;  // the speed under way is finished, the others kept
    res = SolveStability(
        model, omega, sto,
        [&](int done, int all) { ReportSpeeds(opt, "stability", done, all); },
        [&] { return !ctrl_c.interrupted(); });
  }
  for (size_t k = 0; k < res.omega.size(); ++k)
    if (!res.failure[k].empty())
      std::cerr << fmt::format("rotorbeam: stability at omega = {:g} rad/s failed: {}\n",
                               res.omega[k], res.failure[k]);
  Say(opt, StabilityTable(res));
  const nlohmann::json json = JsonResult(ToJson(res), c, warnings);
  if (!opt.json.empty()) WriteFileAtomically(opt.json, json.dump(2) + "\n");  // "-": stdout
  if (!opt.out.empty()) {
    std::filesystem::create_directories(opt.out);
    const std::string file = opt.out + "/stability.json";
    WriteFileAtomically(file, json.dump(2) + "\n");
    WriteFileAtomically(opt.out + "/stability.csv", StabilityCsv(res));
    std::string error;
    if (!RunPlotting({"stability", "--input", file, "--out", opt.out + "/stability", "--title", c.name},
                     &error)) {
      std::cerr << "rotorbeam: " << error << "\n";
      return 1;
    }
  }
  if (res.interrupted) {
    std::cerr << fmt::format(
        "rotorbeam: stability interrupted after {} of {} speeds (the output up to there is "
        "kept, marked incomplete)\n",
        res.omega.size(), omega.size());
    return 1;
  }
  return res.any_failed() ? 1 : 0;
}

}  // namespace rotorbeam
