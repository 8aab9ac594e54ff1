#!/usr/bin/env python3
"""CPU time of BModes v3 and `rotorbeam modes --quiet` on the same blade, side by side.

What is measured: the CPU time (user + system) of each program's whole process, start-up,
input reading and output included, solving the ten lowest modes of one blade. The blade is
uniform, derived from BModes' certification test 1 (CertTest/Test01_nonunif_blade.bmi: a
35 m blade, hub radius 1.75 m, 60 rpm): every section has the properties of Test01's row at
sec_loc 0.02105, the first row of the blade proper (the row at 0 is a short hub-fitting
block eight times heavier than any other); an isotropic section without offsets.

How: for each element count the script writes a BModes main file (`.bmi`) and a section-
property file (two identical stations, at span 0 and 1) into a temporary directory, with
BModes' `nselt` set to that count and its `el_loc` uniform. The rotorbeam case is what
`rotorbeam import-bmodes` makes of that `.bmi`, with its mesh then set to the same number
of equal elements (`blade.mesh.elements`). The two programs are run alternately, BModes
first, N times each, in that directory; a child's CPU time is the growth of
getrusage(RUSAGE_CHILDREN) over its run, and the table shows the medians. One more,
untimed, rotorbeam run writes `--json` for the frequency check.

BModes v3's eigensolver takes at most 1000 unknowns, 9 per element (111 elements); larger
blades are not given to it, and its column says "(cannot)", as it does where a BModes run
fails. BModes reports a failure on stdout with exit status 0, so a run counts as
successful only if its `.out` file lists frequencies.

The frequencies are a check that both programs solve the same blade, not a validation:
rotorbeam includes the sections' rotary inertia (flp_iner, edge_iner) in bending and the
Coriolis coupling of lag and axial motion, BModes v3 neither, so rotorbeam's converged
frequencies are lower, by up to about 0.8% on this blade's lowest three.

Output (stdout, Markdown): the timing table, then the three lowest frequencies of both
programs per element count, with a warning where the lowest differ by more than 1% at 12
or more elements. Progress goes to stderr. Exit status 2 for bad arguments, 1 where
rotorbeam failed, else 0.

Usage: bench/bmodes_side_by_side.py [--rotorbeam PATH] [--bmodes PATH] [--runs N]
                                    [--elements 12,50,100,1000,2000]
(BModes defaults to the environment variable BMODES; without it only rotorbeam is timed.)
"""

import argparse
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
MODES = 10  # modes asked of both programs
FREQUENCIES_SHOWN = 3
WARN_RELATIVE_DIFFERENCE = 0.01
WARN_MIN_ELEMENTS = 12
BMI_NAME = "uniform_blade.bmi"
SECTIONS_NAME = "uniform_blade_sections.dat"
BMODES_OUT_NAME = "uniform_blade.out"  # BModes names its output after the .bmi
# BModes v3's eigensolver refuses more than NMAX = 1000 unknowns (eigsolver.f, eig_gb), but
# only after building and inverting the full mass matrix: at 2000 elements that takes hours
# and 5 GB, so larger blades are not run at all.
BMODES_MAX_DOFS = 1000

# One section row of Test01's blade_sec_props.dat (sec_loc 0.02105), in BModes' column
# order and units: deg, kg/m, kg m, N m^2, N, m.
SECTION = {
    "str_tw": 11.1,
    "tw_iner": 11.1,
    "mass_den": 180.333,
    "flp_iner": 80.480,
    "edge_iner": 80.480,
    "flp_stff": 1169.87e6,
    "edge_stff": 1169.87e6,
    "tor_stff": 408.80e6,
    "axial_stff": 2640.8e6,
    "cg_offst": 0.0,
    "sc_offst": 0.0,
    "tc_offst": 0.0,
}
SECTION_UNITS = ["(-)", "(deg)", "(deg)", "(kg/m)", "(kg-m)", "(kg-m)", "(Nm^2)",
                 "(Nm^2)", "(Nm^2)", "(N)", "(m)", "(m)", "(m)"]


def positive_int(text):
    """argparse type: an integer >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got '{text}'")
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


def element_counts(text):
    """argparse type: a comma-separated list of positive integers."""
    return [positive_int(item.strip()) for item in text.split(",") if item.strip()]


def executable(parser, path, what):
    """The absolute path of an executable, or exit 2 naming what is missing."""
    found = shutil.which(path)
    if found is None:
        parser.error(f"{what} '{path}' is not an executable file")
    return os.path.abspath(found)


def parse_args():
    """The command line, with both executables resolved to absolute paths."""
    parser = argparse.ArgumentParser(
        description="CPU time of BModes v3 and `rotorbeam modes --quiet` on a uniform "
                    "blade derived from BModes' CertTest 1.")
    parser.add_argument("--rotorbeam", metavar="PATH", default=str(REPO_ROOT / "build" / "rotorbeam"),
                        help="the rotorbeam executable (default: build/rotorbeam of the "
                             "repository)")
    parser.add_argument("--bmodes", metavar="PATH", default=os.environ.get("BMODES") or None,
                        help="the BModes v3 executable (default: $BMODES; none: only "
                             "rotorbeam is timed)")
    parser.add_argument("--runs", metavar="N", type=positive_int, default=5,
                        help="timed runs of each program per element count (default 5)")
    parser.add_argument("--elements", metavar="LIST", type=element_counts,
                        default=[12, 50, 100, 1000, 2000],
                        help="comma-separated element counts (default 12,50,100,1000,2000)")
    args = parser.parse_args()
    if not args.elements:
        parser.error("--elements: expected at least one element count")
    args.rotorbeam = executable(parser, args.rotorbeam, "--rotorbeam")
    if args.bmodes is not None:
        args.bmodes = executable(parser, args.bmodes, "--bmodes (or $BMODES)")
    return args


def section_file_text():
    """BModes' section-property file: the same section at span 0 and span 1."""
    columns = ["sec_loc"] + list(SECTION)
    lines = [
        "Uniform blade: one section of BModes CertTest 1, repeated",
        "2         n_secs:     number of stations below (-)",
        "",
        "  ".join(columns),
        "  ".join(SECTION_UNITS),
    ]
    for span in (0.0, 1.0):
        lines.append("  ".join(f"{value:.6g}" for value in [span] + list(SECTION.values())))
    return "\n".join(lines) + "\n"


def el_loc_lines(nselt):
    """The element boundaries 0, 1/nselt, ..., 1, ten to a line."""
    points = ["0"] + [f"{i / nselt:.12g}" for i in range(1, nselt)] + ["1"]
    return ["  ".join(points[i:i + 10]) for i in range(0, len(points), 10)]


def bmi_text(nselt):
    """BModes' main input file of the uniform blade with nselt elements.

    BModes reads it by position (the header, the title, then each block after a blank line
    and a comment line, one value per line); rotorbeam's import by the label after each
    value. Both are therefore kept: values in BModes' order, each followed by its name.
    """
    general = [
        ("false", "Echo", "no echo file"),
        ("1", "beam_type", "1 = blade"),
        ("60.0", "rot_rpm", "rotor speed (rpm)"),
        ("1.0", "rpm_mult", "factor on rot_rpm (-)"),
        ("35.0", "radius", "tip radius along the coned axis (m)"),
        ("1.75", "hub_rad", "hub radius along the coned axis (m)"),
        ("0.", "precone", "precone (deg)"),
        ("0.", "bl_thp", "blade pitch (deg)"),
        ("1", "hub_conn", "1 = root clamped"),
        (str(MODES), "modepr", "modes written to the .out file (-)"),
        ("t", "TabDelim", "tab-separated tables"),
        ("f", "mid_node_tw", "no mid-element twist output"),
    ]
    tip = [(value, name, "no tip mass") for value, name in [
        ("0.", "tip_mass"), ("0.", "cm_loc"), ("0.", "cm_axial"), ("0.", "ixx_tip"),
        ("0.", "iyy_tip"), ("0.", "izz_tip"), ("0.", "ixy_tip"), ("0.", "izx_tip"),
        ("0.", "iyz_tip")]]
    properties = [
        ("1", "id_mat", "1 = isotropic"),
        (f"'{SECTIONS_NAME}'", "sec_props_file", "section properties, next to this file"),
    ]
    multipliers = [("1.0", name, "factor (-)") for name in [
        "sec_mass_mult", "flp_iner_mult", "lag_iner_mult", "flp_stff_mult", "edge_stff_mult",
        "tor_stff_mult", "axial_stff_mult", "cg_offst_mult", "sc_offst_mult",
        "tc_offst_mult"]]

    def block(title, fields):
        return ["", f"--- {title} ---"] + [
            f"{value:<20} {name}: {note}" for value, name, note in fields]

    lines = ["=== BModes v3.00 main input file (bench/bmodes_side_by_side.py) ===",
             f"Uniform blade from BModes CertTest 1, {nselt} elements"]
    lines += block("General parameters", general)
    lines += block("Blade-tip mass properties", tip)
    lines += block("Distributed properties", properties)
    lines += block("Property multipliers", multipliers)
    lines += block("Finite elements", [(str(nselt), "nselt", "number of elements (-)")])
    lines.append("el_loc: element boundaries, fractions of the flexible length from the root")
    lines += el_loc_lines(nselt)
    return "\n".join(lines) + "\n"


def write_bmodes_inputs(directory, nselt):
    """Write the .bmi and section-property files into directory; return the .bmi path."""
    (directory / SECTIONS_NAME).write_text(section_file_text())
    bmi = directory / BMI_NAME
    bmi.write_text(bmi_text(nselt))
    return bmi


def first_line(text):
    """The first non-empty line of a program's message, for an error report."""
    return next((line.strip() for line in text.splitlines() if line.strip()), "(no message)")


def make_rotorbeam_case(rotorbeam, bmi, elements):
    """Import the .bmi and set its mesh to `elements` equal elements; return the case path.

    Raises RuntimeError with rotorbeam's message where the import fails.
    """
    case = bmi.with_suffix(".yaml")
    result = subprocess.run([rotorbeam, "import-bmodes", str(bmi), "-o", str(case)],
                            stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"import-bmodes: {first_line(result.stderr)}")
    text, count = re.subn(r"^(\s*)nodes_s:.*$",
                          rf"\g<1>elements: {elements}  # set by bmodes_side_by_side.py",
                          case.read_text(), flags=re.MULTILINE)
    if count != 1:
        raise RuntimeError(f"import-bmodes: expected one blade.mesh.nodes_s line in {case}")
    case.write_text(text)
    return case


def timed_run(command, cwd):
    """Run command in cwd; return (CompletedProcess, CPU seconds of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = subprocess.run(command, cwd=cwd, stdin=subprocess.DEVNULL,
                            capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return result, cpu


def bmodes_frequencies(out_file):
    """The frequencies [Hz] BModes wrote into its .out file ("Mode No. k (freq = f Hz)")."""
    if not out_file.exists():
        return []
    pattern = re.compile(r"Mode No\.\s*\d+\s*\(freq\s*=\s*([-+0-9.EeDd]+)\s*Hz\)")
    return [float(value.replace("D", "E").replace("d", "e"))
            for value in pattern.findall(out_file.read_text(errors="replace"))]


def bmodes_dofs(nselt):
    """The size of BModes' eigenproblem: 9 unknowns per element (BModes.f90 has 9 nselt + 6,
    less the clamped root's 6)."""
    return 9 * nselt


def last_line(text):
    """The last non-empty line of BModes' console output, its Fortran '\\n' removed."""
    lines = [line.replace("\\n", " ").strip() for line in text.splitlines()]
    return next((line for line in reversed(lines) if line), "(no message)")


def run_bmodes(bmodes, bmi):
    """One timed BModes run in the .bmi's directory; return (CPU seconds, error or None)."""
    out_file = bmi.parent / BMODES_OUT_NAME
    out_file.unlink(missing_ok=True)
    result, cpu = timed_run([bmodes, bmi.name], bmi.parent)
    if result.returncode != 0 or not bmodes_frequencies(out_file):
        return cpu, (f"exit status {result.returncode}, no frequencies in {out_file.name}: "
                     f"{last_line(result.stdout)}")
    return cpu, None


def modes_command(rotorbeam, case, *options):
    """The command line of `rotorbeam modes --quiet` on the case, run in its directory."""
    return [rotorbeam, "modes", case.name, "--quiet", "--modes", str(MODES), *options]


def run_rotorbeam(rotorbeam, case):
    """One timed `rotorbeam modes --quiet` run; return (CPU seconds, error or None)."""
    result, cpu = timed_run(modes_command(rotorbeam, case), case.parent)
    if result.returncode != 0:
        return cpu, f"exit status {result.returncode}: {first_line(result.stderr)}"
    return cpu, None


def rotorbeam_frequencies(rotorbeam, case):
    """The frequencies [Hz] of an untimed `modes --json` run (docs/results.md, `modes`).

    Raises RuntimeError with rotorbeam's message where the run fails.
    """
    json_file = case.with_suffix(".json")
    result = subprocess.run(modes_command(rotorbeam, case, "--json", json_file.name),
                            cwd=case.parent, stdin=subprocess.DEVNULL, capture_output=True,
                            text=True)
    if result.returncode != 0:
        raise RuntimeError(f"modes --json: {first_line(result.stderr)}")
    modes = json.loads(json_file.read_text())["modes"]
    return sorted(mode["frequency_hz"] for mode in modes if not mode["overdamped"])


def alternate(runners, runs):
    """Call each runner in turn, `runs` rounds; a runner that fails is dropped.

    runners: program name -> callable returning (CPU seconds, error or None), in the order
    to run them. Returns (name -> CPU seconds of its runs, name -> error of a failed one).
    """
    times = {name: [] for name in runners}
    errors = {}
    for _ in range(runs):
        for name, run in runners.items():
            if name in errors:
                continue
            cpu, error = run()
            if error is None:
                times[name].append(cpu)
            else:
                errors[name] = error
                times[name] = []
    return times, errors


def timed_runners(args, bmi, elements):
    """The programs to time on this blade, BModes first, and why any cannot run.

    Returns (name -> callable returning (CPU seconds, error or None), name -> error, the
    rotorbeam case or None where the import failed).
    """
    runners, errors, case = {}, {}, None
    if args.bmodes is not None:
        if bmodes_dofs(elements) > BMODES_MAX_DOFS:
            errors["BModes"] = (f"not run: {bmodes_dofs(elements)} degrees of freedom, above "
                                f"the {BMODES_MAX_DOFS} of its eigensolver")
        else:
            runners["BModes"] = lambda: run_bmodes(args.bmodes, bmi)
    try:
        case = make_rotorbeam_case(args.rotorbeam, bmi, elements)
        runners["rotorbeam"] = lambda: run_rotorbeam(args.rotorbeam, case)
    except RuntimeError as error:
        errors["rotorbeam"] = str(error)
    return runners, errors, case


def measure(args, elements):
    """Time both programs on the blade of `elements` elements.

    Returns a dict: "cpu", program name -> median CPU seconds; "hz", program name -> its
    frequencies [Hz], lowest first; "errors", program name -> why it did not run. A program
    not given appears in none of them.
    """
    with tempfile.TemporaryDirectory(prefix="bmodes_side_by_side_") as tmp:
        bmi = write_bmodes_inputs(Path(tmp), elements)
        runners, errors, case = timed_runners(args, bmi, elements)
        times, failures = alternate(runners, args.runs)
        errors.update(failures)
        hz = {}
        if "BModes" in runners and "BModes" not in errors:
            hz["BModes"] = bmodes_frequencies(bmi.parent / BMODES_OUT_NAME)
        if "rotorbeam" in runners and "rotorbeam" not in errors:
            try:
                hz["rotorbeam"] = rotorbeam_frequencies(args.rotorbeam, case)
            except RuntimeError as error:
                errors["rotorbeam"] = str(error)
    cpu = {name: statistics.median(values) for name, values in times.items()
           if values and name not in errors}
    return {"cpu": cpu, "hz": hz, "errors": errors}


def seconds(value, missing):
    """A time or ratio to 3 significant digits, or `missing`."""
    return missing if value is None else f"{value:.3g}"


def timing_table(rows, bmodes_given):
    """The Markdown table of median CPU times, one line per element count."""
    bmodes_missing = "(cannot)" if bmodes_given else "(not given)"
    lines = ["| elements | BModes | rotorbeam `modes --quiet` | BModes / rotorbeam |",
             "|---:|---:|---:|---:|"]
    for elements, row in rows:
        bm, rb = row["cpu"].get("BModes"), row["cpu"].get("rotorbeam")
        ratio = bm / rb if bm is not None and rb else None
        lines.append(f"| {elements} | {seconds(bm, bmodes_missing)} "
                     f"| {seconds(rb, '(cannot)')} | {seconds(ratio, '-')} |")
    return lines


def nth(frequencies, k):
    """The k-th frequency (0-based) of a list, or None."""
    return frequencies[k] if k < len(frequencies) else None


def hertz(value):
    """A frequency to 5 significant digits (BModes' .out has 5), or '-'."""
    return "-" if value is None else f"{value:.5g}"


def relative_difference(rotorbeam, bmodes):
    """(rotorbeam - BModes) / BModes, or None where either is missing."""
    return None if rotorbeam is None or not bmodes else (rotorbeam - bmodes) / bmodes


def frequency_table(rows):
    """The Markdown table of the lowest frequencies of both programs, side by side."""
    lines = ["| elements | mode | BModes [Hz] | rotorbeam [Hz] | rotorbeam - BModes |",
             "|---:|---:|---:|---:|---:|"]
    for elements, row in rows:
        for k in range(FREQUENCIES_SHOWN):
            bm = nth(row["hz"].get("BModes", []), k)
            rb = nth(row["hz"].get("rotorbeam", []), k)
            difference = relative_difference(rb, bm)
            shown = "-" if difference is None else f"{100 * difference:+.2f}%"
            lines.append(f"| {elements} | {k + 1} | {hertz(bm)} | {hertz(rb)} | {shown} |")
    return lines


def warnings(rows):
    """A line per element count (12 or more) where the lowest frequencies differ by >1%."""
    lines = []
    for elements, row in rows:
        bm = nth(row["hz"].get("BModes", []), 0)
        rb = nth(row["hz"].get("rotorbeam", []), 0)
        difference = relative_difference(rb, bm)
        if (elements >= WARN_MIN_ELEMENTS and difference is not None
                and abs(difference) > WARN_RELATIVE_DIFFERENCE):
            lines.append(f"warning: {elements} elements: the lowest frequencies differ by "
                         f"{100 * difference:+.2f}% (BModes {hertz(bm)} Hz, rotorbeam "
                         f"{hertz(rb)} Hz)")
    return lines


def main():
    args = parse_args()
    rows = []
    for elements in args.elements:
        print(f"timing {elements} elements, {args.runs} runs ...", file=sys.stderr, flush=True)
        row = measure(args, elements)
        for program, error in row["errors"].items():
            print(f"  {program} at {elements} elements: {error}", file=sys.stderr)
        rows.append((elements, row))

    print(f"CPU time (user + system) of the whole process [s], median of {args.runs} "
          f"alternated runs; uniform blade from BModes CertTest 1, {MODES} modes.")
    print()
    print("\n".join(timing_table(rows, args.bmodes is not None)))
    print()
    print(f"Lowest {FREQUENCIES_SHOWN} frequencies:")
    print()
    print("\n".join(frequency_table(rows)))
    for line in warnings(rows):
        print(line)
    return 1 if any("rotorbeam" in row["errors"] for _, row in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
