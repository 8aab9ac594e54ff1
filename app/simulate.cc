// `rotorbeam simulate`: time integration of the rotor, the time series streamed to a CSV
// file and, for --json, to temporary files that are copied into the JSON at the end (both
// renamed into place when complete), so that memory stays flat however long the run.

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

#include "commands.h"
#include "interrupt.h"
#include "rotorbeam/analysis/modal_model.h"
#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/report/time_series.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

int RunSimulate(const std::string& path, const AnalysisOptions& opt, const SimulateOptions& sopt) {
  const Case c = LoadCase(path, opt);
  const Model m = BuildModel(c);
  const std::vector<std::string> warnings = WarnIfUnhealthy(c, m);
  SimulationOptions so;
  so.t_end = sopt.t_end;
  so.dt = sopt.dt;
  so.substeps = sopt.substeps;
  so.rho_inf = sopt.rho_inf;
  so.from_equilibrium = sopt.from == InitialState::equilibrium;
  so.equilibrium = NewtonOptions(opt);

  // --model modal: the reduced model about the equilibrium (modal_model.h), built before the
  // run's clock starts; its setup time is said on the console.
  std::optional<ModalModel> modal;
  double setup = 0;
  if (sopt.model == SimulationModel::modal) {
    CheckModalRequest(c, m, so.from_equilibrium, sopt.modal_modes);
    const auto t0 = std::chrono::steady_clock::now();
    ModalOptions mo;
    mo.modes = sopt.modal_modes;
    mo.equilibrium = so.equilibrium;
    modal = BuildModalModel(m, mo);
    setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!modal->ok) {
      std::cerr << "rotorbeam: " << modal->message << "\n";
      return 1;
    }
  }

  std::unique_ptr<AtomicFileStream> csv;
  if (!opt.out.empty()) {
    std::filesystem::create_directories(opt.out);
    csv = std::make_unique<AtomicFileStream>(opt.out + "/time_series.csv");
    csv->Write(TimeSeriesHeader(m));
  }
  const bool want_json = !opt.json.empty();
  std::unique_ptr<SimulationJson> json;
  if (want_json) json = std::make_unique<SimulationJson>(m);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  const bool progress = !opt.quiet && ::isatty(2);
  // The conserved energy said on the console: on a fixed hub blade 1's Jacobi integral
  // (conserved at constant speed), on a support the rotor's energy less the drive's work.
  const bool coupled = m.support_count() > 0;
  double first_energy = 0, last_energy = 0;
  const auto sink = [&](const SimulationSample& s) {
    if (csv) csv->Write(TimeSeriesRow(m, s));
    if (json) json->Add(s);
    last_energy = coupled ? s.EnergyLessDriveWork() : s.blades.front().energy.jacobi();
    if (s.t == 0.0) first_energy = last_energy;
    const auto now = std::chrono::steady_clock::now();
    if (progress && now - start > std::chrono::seconds(1) &&
        now - last > std::chrono::milliseconds(500)) {
      last = now;
      std::cerr << fmt::format("\rsimulate: t = {:.4g} of {:.4g} s ({:.0f}%)", s.t, so.t_end,
                               100 * s.t / so.t_end)
                << std::flush;
    }
  };
  const SimulationResult r = [&] {
    const InterruptScope ctrl_c;  // Ctrl-C: the record ends at the step under way
    const auto keep_going = [&] { return !ctrl_c.interrupted(); };
    return modal ? SimulateModal(m, *modal, so, sink, keep_going)
                 : Simulate(m, so, sink, keep_going);
  }();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress && wall > 1.0) std::cerr << "\n";

  // What was completed is kept; an unfinished run is marked so in the JSON and said on stderr.
  if (csv && (r.ok || r.interrupted || r.t_reached > 0)) csv->Commit();
  if (json && opt.json == "-") {
    json->Write(r, c.inputs, warnings, std::cout);
    std::cout.flush();
  } else if (json) {
    AtomicFileStream file(opt.json);
    json->Write(r, c.inputs, warnings, file.stream());
    file.Commit();
  }
  if (!opt.quiet) {
    (opt.json == "-" ? std::cerr : std::cout) << fmt::format(
        "simulate {}{}: t = 0 .. {:.6g} s, {} steps, {} Newton iterations, {} factorizations, "
        "{:.3g} s wall ({:.3g} x real time)\n  {}: {:.10g} J at t = 0, {:.10g} J at the end\n",
        c.name,
        modal ? fmt::format(" (modal model, {} modes per blade, setup {:.3g} s)", modal->modes,
                            setup)
              : "",
        r.t_reached, r.steps, r.iterations, r.factorizations, wall,
        wall > 0 ? r.t_reached / wall : 0.0,
        coupled ? "energy of blades and support less the drive's work"
                : "Jacobi integral T2 + V - T0 of blade 1",
        first_energy, last_energy);
  }
  if (!r.ok) {
    std::cerr << "rotorbeam: " << r.message << (r.t_reached > 0 ? " (the output up to there is kept, marked incomplete)" : "") << "\n";
    return 1;
  }
  return 0;
}

}  // namespace rotorbeam
