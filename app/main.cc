// rotorbeam: the command line (docs/cli.md). Thin: parse, dispatch, and map
// errors to exit codes (2 bad input or usage, 1 failed computation).

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <malloc.h>
#include <map>

#include "commands.h"
#include "import_bmodes.h"
#include "rotorbeam/mbs/input_error.h"

namespace {

void AddAnalysisOptions(CLI::App* cmd, rotorbeam::AnalysisOptions* opt) {
  static const std::map<std::string, rotorbeam::ShapeFunctions> kShapeFunctions = {
      {"complemented", rotorbeam::ShapeFunctions::complemented},
      {"translational", rotorbeam::ShapeFunctions::translational}};
  cmd->add_option("--omega", opt->omega, "rotor speed [rad/s] (overrides rotor.omega)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--shape-functions", opt->shape_functions,
                  "S projecting Q_v^f: complemented | translational")
      ->transform(CLI::CheckedTransformer(kShapeFunctions, CLI::ignore_case));
  cmd->add_option("--json", opt->json, "write the machine-readable result to FILE (- = stdout)");
  cmd->add_option("--out", opt->out, "directory for output files");
  cmd->add_flag("--quiet", opt->quiet, "no console output");
  cmd->add_option("--max-iterations", opt->max_iterations,
                  "Newton iterations per continuation step of the equilibrium")
      ->check(CLI::Range(1, 1000));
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
  demo->add_option("--out", opt.out, "directory for output files");
  demo->add_flag("--quiet", opt.quiet, "no console output");

  CLI::App* check = app.add_subcommand("check", "validate a case file and print a summary");
  check->add_option("CASE", path, "case file (YAML)")->required();

  CLI::App* equilibrium =
      app.add_subcommand("equilibrium", "static equilibrium in the rotating frame at --omega");
  equilibrium->add_option("CASE", path, "case file (YAML)")->required();
  AddAnalysisOptions(equilibrium, &opt);

  CLI::App* modes = app.add_subcommand(
      "modes", "equilibrium, then the linearized eigen-analysis about it at --omega");
  modes->add_option("CASE", path, "case file (YAML)")->required();
  AddAnalysisOptions(modes, &opt);
  modes->add_option("--modes", opt.mode_count, "number of modes (lowest first)")
      ->check(CLI::Range(1, 500));

  rotorbeam::CampbellOptions copt;
  CLI::App* campbell = app.add_subcommand(
      "campbell", "modes over --omega-range START:STOP:COUNT, tracked by MAC; table + picture");
  campbell->add_option("CASE", path, "case file (YAML)")->required();
  AddAnalysisOptions(campbell, &opt);
  campbell->add_option("--modes", opt.mode_count, "number of branches (lowest at the first speed)")
      ->check(CLI::Range(1, 200));
  campbell->add_option("--omega-range", copt.omega_range,
                       "START:STOP:COUNT rotor speeds [rad/s] (default 0:omega:11)");
  campbell->add_flag("--per-rev", copt.per_rev, "picture in frequency per rev");
  campbell->add_flag("--overlay-shape-functions", copt.overlay_shape_functions,
                     "also sweep with the other --shape-functions choice and overlay it");
  campbell->add_option("--reference", copt.reference,
                       "CSV of reference points drawn on the picture: a header row naming "
                       "omega_rad_s or omega_fraction, frequency_hz or frequency_per_rev, "
                       "and optionally label")
      ->needs(campbell->get_option("--out"));

  rotorbeam::SweepOptions swopt;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "equilibrium over collective pitch (--pitch) or rotor speed (--omega-range), "
               "each point started from the previous one; one table");
  sweep->add_option("CASE", path, "case file (YAML)")->required();
  AddAnalysisOptions(sweep, &opt);
  CLI::Option* sweep_pitch = sweep->add_option(
      "--pitch", swopt.pitch,
      "START:STOP:COUNT collective pitch [deg]: the pitch hinge spring's neutral_deg, else "
      "the angle of the root's rotate: pitch");
  sweep->add_option("--omega-range", swopt.omega_range, "START:STOP:COUNT rotor speeds [rad/s]")
      ->excludes(sweep_pitch)
      ->excludes(sweep->get_option("--omega"));
  sweep->add_option("--modes", swopt.mode_count, "also each point's N lowest modes (blade 1)")
      ->check(CLI::Range(1, 200));
  sweep->add_flag("--overlay-shape-functions", swopt.overlay_shape_functions,
                  "also sweep with the other --shape-functions choice and overlay it");

  std::string bmi_path, bmodes_output;
  rotorbeam::SimulateOptions sopt;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "time integration (generalized-alpha) to --t-end; time series out");
  simulate->add_option("CASE", path, "case file (YAML)")->required();
  AddAnalysisOptions(simulate, &opt);
  simulate->add_option("--t-end", sopt.t_end, "end time [s]")->check(CLI::Range(1e-9, 1e9));
  simulate->add_option("--dt", sopt.dt, "output interval [s] (the integrator may step finer)")
      ->check(CLI::Range(1e-9, 1e6));
  simulate->add_option("--from", sopt.from, "initial state: equilibrium (at the initial speed) | undeformed")
      ->check(CLI::IsMember({"equilibrium", "undeformed"}));
  simulate->add_option("--rho-inf", sopt.rho_inf,
                       "generalized-alpha spectral radius at high frequency: 1 = no numerical "
                       "damping, 0 = the most")
      ->check(CLI::Range(0.0, 1.0));
  simulate->add_option("--substeps", sopt.substeps, "integration steps per output interval")
      ->check(CLI::Range(1, 100000));
  simulate->add_option("--model", sopt.model,
                       "full (nonlinear) | modal (linear, reduced to --modal-modes modes per "
                       "blade about the equilibrium at a constant speed)")
      ->check(CLI::IsMember({"full", "modal"}));
  simulate->add_option("--modal-modes", sopt.modal_modes, "modes per blade of --model modal")
      ->check(CLI::Range(1, 1000000));

  CLI::App* import_bmodes = app.add_subcommand(
      "import-bmodes", "write the rotorbeam case of a BModes v3 blade (docs/bmodes.md)");
  import_bmodes->add_option("MAIN.bmi", bmi_path, "BModes main input file")->required();
  import_bmodes->add_option("-o,--output", bmodes_output,
                            "case file to write (default: MAIN with the extension .yaml)");

  try {
    app.parse(argc, argv);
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
