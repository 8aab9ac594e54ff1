// rotorbeam: the command line (docs/cli.md). Thin: parse, dispatch, and map
// errors to exit codes (2 bad input or usage, 1 failed computation).

#include <CLI/CLI.hpp>
#include <exception>
#include <fmt/format.h>
#include <iostream>
#include <malloc.h>

#include "commands.h"
#include "import_bmodes.h"
#include "named_choice.h"
#include "rotorbeam/mbs/input_error.h"

namespace {

using rotorbeam::AddChoiceOption;

// Help lines give each number's unit and default (the help is the manual); the ranges are
// said in words, since CLI11's own description of a Range is its parser's.
CLI::Validator Within(double lo, double hi) { return CLI::Range(lo, hi).description(""); }

void AddAnalysisOptions(CLI::App* cmd, rotorbeam::AnalysisOptions* opt) {
  cmd->add_option("--omega", opt->omega,
                  "rotor speed [rad/s], 0 to 1e6 (default: the case's rotor.omega)")
      ->type_name("W")
      ->check(Within(0.0, 1e6));
  AddChoiceOption<rotorbeam::ShapeFunctions>(
      cmd, "--shape-functions", &opt->shape_functions,
                  "the S that projects the inertial loads Q_v^f (paper eq. 15) (default: the "
                  "case's model.shape_functions, else complemented)");
  cmd->add_option("--json", opt->json,
                  "write the machine-readable result to FILE, - = stdout (default: none)")
      ->type_name("FILE");
  cmd->add_option("--out", opt->out, "directory for output files (default: none)")
      ->type_name("DIR");
  cmd->add_flag("--quiet", opt->quiet, "no console output");
  cmd->add_option("--max-iterations", opt->max_iterations,
                  fmt::format("Newton iterations per continuation step of the equilibrium, 1 to "
                              "1000 (default {})",
                              opt->max_iterations))
      ->type_name("N")
      ->check(Within(1, 1000));
}

/// `rotorbeam --help`: every command with all its options, as `COMMAND --help` shows them.
std::string FullHelp(const CLI::App& app) {
  std::string text = app.help("", CLI::AppFormatMode::Normal);
  for (const CLI::App* cmd : app.get_subcommands([](const CLI::App*) { return true; })) {
    text += "\n" + cmd->help("rotorbeam");
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  // The analyses free and allocate the same few megabytes over and over (sparse
  // factorizations, Arnoldi bases): glibc keeps them instead of returning them to the kernel
  // each time, which cost ~15% of a Campbell sweep in page faults.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{"rotorbeam: structural dynamics of helicopter rotor blades (FFR beam with "
               "complemented shape functions)"};
  app.set_version_flag("--version", std::string("rotorbeam ") + ROTORBEAM_VERSION);
  app.require_subcommand(1);
  rotorbeam::AnalysisOptions opt;
  std::string path;

  CLI::App* demo = app.add_subcommand(
      "demo", "built-in propeller-moment case (paper section 3.1), both shape-function choices");
  demo->add_option("--out", opt.out, "directory for output files (default: none)")
      ->type_name("DIR");
  demo->add_flag("--quiet", opt.quiet, "no console output");

  CLI::App* check = app.add_subcommand("check", "validate a case file and print a summary");
  check->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();

  CLI::App* equilibrium =
      app.add_subcommand("equilibrium", "static equilibrium in the rotating frame at --omega");
  equilibrium->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();
  AddAnalysisOptions(equilibrium, &opt);

  CLI::App* modes = app.add_subcommand(
      "modes", "equilibrium, then the linearized eigen-analysis about it at --omega");
  modes->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();
  AddAnalysisOptions(modes, &opt);
  modes->add_option("--modes", opt.mode_count,
                    fmt::format("number of modes, lowest first, 1 to 500 (default {})",
                                opt.mode_count))
      ->type_name("N")
      ->check(Within(1, 500));

  rotorbeam::CampbellOptions copt;
  CLI::App* campbell = app.add_subcommand(
      "campbell", "modes over --omega-range START:STOP:COUNT, tracked by MAC; table + picture");
  campbell->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();
  AddAnalysisOptions(campbell, &opt);
  campbell->add_option("--modes", opt.mode_count,
                       fmt::format("number of branches (lowest at the first speed), 1 to 200 "
                                   "(default {})",
                                   opt.mode_count))
      ->type_name("N")
      ->check(Within(1, 200));
  campbell->add_option("--omega-range", copt.omega_range,
                       "rotor speeds [rad/s] from START to STOP, COUNT of them (default "
                       "0:omega:11, omega the case's rotor.omega or --omega)")
      ->type_name("START:STOP:COUNT");
  campbell->add_flag("--per-rev", copt.per_rev, "picture in frequency per rev");
  campbell->add_flag("--overlay-shape-functions", copt.overlay_shape_functions,
                     "also sweep with the other --shape-functions choice and overlay it");
  campbell->add_option("--reference", copt.reference,
                       "CSV of reference points drawn on the picture: a header row naming "
                       "omega_rad_s or omega_fraction, frequency_hz or frequency_per_rev, "
                       "and optionally label (default: none)")
      ->type_name("FILE")
      ->needs(campbell->get_option("--out"));

  rotorbeam::SweepOptions swopt;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "equilibrium over collective pitch (--pitch) or rotor speed (--omega-range), "
               "each point started from the previous one; one table");
  sweep->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();
  AddAnalysisOptions(sweep, &opt);
  CLI::Option* sweep_pitch =
      sweep
          ->add_option("--pitch", swopt.pitch,
                       "collective pitch [deg] from START to STOP, COUNT of them: the pitch "
                       "hinge spring's neutral_deg, else the angle of the root's rotate: pitch "
                       "(default: none; this or --omega-range)")
          ->type_name("START:STOP:COUNT");
  sweep->add_option("--omega-range", swopt.omega_range,
                    "rotor speeds [rad/s] from START to STOP, COUNT of them (default: none; "
                    "this or --pitch)")
      ->type_name("START:STOP:COUNT")
      ->excludes(sweep_pitch)
      ->excludes(sweep->get_option("--omega"));
  sweep->add_option("--modes", swopt.mode_count,
                    "also each point's N lowest modes (blade 1), 1 to 200 (default: none)")
      ->type_name("N")
      ->check(Within(1, 200));
  sweep->add_flag("--overlay-shape-functions", swopt.overlay_shape_functions,
                  "also sweep with the other --shape-functions choice and overlay it");

  rotorbeam::StabilityCommandOptions stopt;
  CLI::App* stability = app.add_subcommand(
      "stability", "the whole rotor's modes in the non-rotating frame (blades, hub support, "
                   "force elements) over --omega-range; unstable ranges, table + picture");
  stability->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();
  AddAnalysisOptions(stability, &opt);
  stability->add_option("--omega-range", stopt.omega_range,
                        "rotor speeds [rad/s] from START to STOP (increasing), COUNT of them "
                        "(default 0:omega:11, omega the case's rotor.omega or --omega)")
      ->type_name("START:STOP:COUNT");
  AddChoiceOption<rotorbeam::StabilityMethod>(
      stability, "--method", &stopt.method,
      "multiblade coordinates (mbc: three or more identical blades), Floquet theory (floquet: "
      "any rotor), or the first that applies (default: auto)");
  stability->add_option("--modes", opt.mode_count,
                        fmt::format("modes per blade of the reduced rotor, 1 to 500 (default {})",
                                    opt.mode_count))
      ->type_name("N")
      ->check(Within(1, 500));
  stability->add_option("--threads", stopt.threads,
                        "Floquet: speeds solved at once, 1 to 256 (default: the cores "
                        "available); the results do not depend on it")
      ->type_name("N")
      ->check(Within(1, 256));

  std::string bmi_path, bmodes_output;
  rotorbeam::SimulateOptions sopt;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "time integration (generalized-alpha) to --t-end; time series out");
  simulate->add_option("CASE", path, "case file (YAML)")->type_name("FILE")->required();
  AddAnalysisOptions(simulate, &opt);
  simulate->add_option("--t-end", sopt.t_end,
                       fmt::format("end time [s], 1e-9 to 1e9 (default {:g})", sopt.t_end))
      ->type_name("T")
      ->check(Within(1e-9, 1e9));
  simulate->add_option("--dt", sopt.dt,
                       fmt::format("output interval [s] (the integrator may step finer), 1e-9 "
                                   "to 1e6 (default {:g})",
                                   sopt.dt))
      ->type_name("DT")
      ->check(Within(1e-9, 1e6));
  AddChoiceOption<rotorbeam::InitialState>(
      simulate, "--from", &sopt.from,
                  "initial state: the equilibrium at the initial speed, or undeformed at rest "
                  "(default: equilibrium)");
  simulate->add_option("--rho-inf", sopt.rho_inf,
                       fmt::format("generalized-alpha spectral radius at high frequency "
                                   "(dimensionless, 0 to 1): 1 = no numerical damping, 0 = the most "
                                   "(default {:g})",
                                   sopt.rho_inf))
      ->type_name("RHO")
      ->check(Within(0.0, 1.0));
  simulate->add_option("--substeps", sopt.substeps,
                       fmt::format("integration steps per output interval, 1 to 100000 "
                                   "(default {})",
                                   sopt.substeps))
      ->type_name("N")
      ->check(Within(1, 100000));
  AddChoiceOption<rotorbeam::SimulationModel>(
      simulate, "--model", &sopt.model,
                  "full (nonlinear) or modal (linear, reduced to --modal-modes modes per blade "
                  "about the equilibrium at a constant speed) (default: full)");
  simulate->add_option("--modal-modes", sopt.modal_modes,
                       fmt::format("modes per blade of --model modal, 1 to 1000000 (default {})",
                                   sopt.modal_modes))
      ->type_name("N")
      ->check(Within(1, 1000000));

  CLI::App* import_bmodes = app.add_subcommand(
      "import-bmodes", "write the rotorbeam case of a BModes v3 blade (docs/bmodes.md)");
  import_bmodes->add_option("MAIN.bmi", bmi_path, "BModes main input file")
      ->type_name("FILE")
      ->required();
  import_bmodes->add_option("-o,--output", bmodes_output,
                            "case file to write (default: MAIN with the extension .yaml)")
      ->type_name("FILE");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    if (!app.get_subcommands().empty()) return app.exit(e);
    std::cout << FullHelp(app);
    return 0;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*import_bmodes) return rotorbeam::RunImportBModes(bmi_path, bmodes_output);
    if (*demo) return rotorbeam::RunDemo(opt);
    if (*check) return rotorbeam::RunCheck(path);
    if (*equilibrium) return rotorbeam::RunEquilibrium(path, opt);
    if (*modes) return rotorbeam::RunModes(path, opt);
    if (*campbell) return rotorbeam::RunCampbell(path, opt, copt);
    if (*sweep) return rotorbeam::RunSweep(path, opt, swopt);
    if (*stability) return rotorbeam::RunStability(path, opt, stopt);
    if (*simulate) {
      if (sopt.t_end / sopt.dt > 1e8) {
        throw rotorbeam::InputError("command line", "--t-end / --dt",
                                    "at most 1e8 output intervals");
      }
      return rotorbeam::RunSimulate(path, opt, sopt);
    }
  } catch (const rotorbeam::InputError& e) {
    std::cerr << "rotorbeam: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rotorbeam: failed: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
