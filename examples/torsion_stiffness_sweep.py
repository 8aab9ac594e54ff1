#!/usr/bin/env python3
"""Sweep the torsion stiffness GJ of a blade and see how its first torsion frequency moves.

Every section station's GJ is scaled by each factor in turn; the first torsion mode is found
by its energy fractions (the mode type `torsion`), with both shape-function choices: the
complemented S (which has the propeller moment, paper section 3.1) and S = S_tra (which has
not). With the default case, the paper's propeller-moment blade at 100 rad/s, the complemented
curve lies above: sqrt((k + k_p) / I) against the frequency at rest sqrt(k / I).

    PYTHONPATH=build/python /usr/bin/python3 examples/torsion_stiffness_sweep.py --out sweep

writes sweep/torsion_stiffness_sweep.png and .csv. With --check, it fails unless the picture
exists and the frequency rises with GJ on every curve, and, for the paper's case, unless
f_complemented^2 - f_tra^2 (the propeller-moment stiffness k_p / I of eq. 19, which does not
depend on GJ) is the same for every GJ (the test run by CTest).
"""

import argparse
import pathlib
import sys

import numpy as np

import rotorbeam

ROOT = pathlib.Path(__file__).resolve().parents[1]


def first_torsion_frequency(case, shape_functions, omega):
    """[Hz] of the lowest mode of type torsion, asking for more modes until there is one."""
    for count in (6, 12, 24, 48):
        modes = rotorbeam.modes(case, omega=omega, shape_functions=shape_functions, count=count)
        torsion = modes.frequencies_of_type("torsion")
        if torsion:
            return torsion[0]
    raise RuntimeError(f"no torsion mode among the lowest {count} modes")


def sweep(case, factors, omega):
    """GJ of station 0 [N m^2] and the first torsion frequency [Hz] per shape-function choice."""
    base = case.to_dict()
    gj0 = base["blade"]["sections"][0]["GJ"]
    curves = {"complemented": [], "translational": []}
    for factor in factors:
        data = case.to_dict()
        for station in data["blade"]["sections"]:
            station["GJ"] *= factor
        scaled = rotorbeam.case_from_dict(data, source=f"{case.source} (GJ x {factor:g})")
        for choice, frequencies in curves.items():
            frequencies.append(first_torsion_frequency(scaled, choice, omega))
    return gj0 * np.asarray(factors), {k: np.asarray(v) for k, v in curves.items()}


def plot(gj, curves, omega, title, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    labels = {"complemented": "S complemented (propeller moment)",
              "translational": "S = S_tra (no propeller moment)"}
    for (choice, f), style in zip(curves.items(), ["o-", "s--"]):
        ax.plot(gj, f, style, label=f"{labels[choice]}, {omega:g} rad/s")
    ax.set_xscale("log")
    ax.set_xlabel("GJ at the root station [N m^2]")
    ax.set_ylabel("first torsion frequency [Hz]")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--case", default=str(ROOT / "cases" / "propeller_moment.yaml"),
                        help="case file (default: the paper's propeller-moment case)")
    parser.add_argument("--out", required=True, help="output directory")
    parser.add_argument("--omega", type=float, help="rotor speed [rad/s] (default rotor.omega)")
    parser.add_argument("--factors", type=float, nargs="+",
                        default=list(np.geomspace(0.25, 4.0, 9)),
                        help="factors on GJ (default 0.25 ... 4, geometric)")
    parser.add_argument("--check", action="store_true",
                        help="fail unless the PNG exists and the frequency rises with GJ")
    args = parser.parse_args(argv)

    case = rotorbeam.load_case(args.case)
    omega = case.omega if args.omega is None else args.omega
    factors = sorted(args.factors)
    gj, curves = sweep(case, factors, omega)

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    png = out / "torsion_stiffness_sweep.png"
    plot(gj, curves, omega, f"{case.name}: first torsion frequency over GJ", png)
    rows = ["GJ_root_Nm2,f_T1_complemented_hz,f_T1_translational_hz"]
    rows += [f"{g:.10g},{a:.10g},{b:.10g}"
             for g, a, b in zip(gj, curves["complemented"], curves["translational"])]
    (out / "torsion_stiffness_sweep.csv").write_text("\n".join(rows) + "\n", encoding="utf-8")
    print("\n".join(rows))
    print(f"wrote {png}")

    if args.check:
        problems = []
        if not png.is_file() or png.stat().st_size == 0:
            problems.append(f"{png} was not written")
        for choice, f in curves.items():
            if not np.all(np.diff(f) > 0):
                problems.append(f"S {choice}: the frequency does not rise with GJ: {f}")
        # The paper's case is a rigid cuboid on a torsion spring, where eq. (19) holds:
        # (2 pi f)^2 I = k + k_p with S complemented, k alone with S = S_tra; k_p does not
        # depend on k, so f_c^2 - f_t^2 is the same for every GJ (and positive when turning).
        gap = curves["complemented"] ** 2 - curves["translational"] ** 2
        if (case.name == "propeller-moment" and omega > 0
                and not (np.all(gap > 0) and np.ptp(gap) <= 1e-3 * gap.mean())):
            problems.append(f"f_c^2 - f_t^2 should be positive and the same for every GJ: {gap}")
        for p in problems:
            print(f"check failed: {p}", file=sys.stderr)
        return 1 if problems else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
