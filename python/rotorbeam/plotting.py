"""Pictures of rotorbeam results, drawn with matplotlib.

Used by the command line (``rotorbeam campbell``, ``rotorbeam demo``) through
``python3 -m rotorbeam.plotting campbell ...``, and usable from Python::

    from rotorbeam import plotting
    plotting.campbell([("campbell.json", "complemented")], "campbell", per_rev=False)
    plotting.campbell([(rotorbeam.campbell(case), "S complemented")], "campbell")
    plotting.campbell(rotorbeam.campbell(case), "campbell")
    plotting.modeshapes(rotorbeam.modes(case), "mode_shapes")
    plotting.deflection("out/deflection.csv", "deflection")
    plotting.plot_time_series(rotorbeam.simulate(case, 1.0, 1e-3), "time_series")
    plotting.sweep([("sweep.json", "S complemented")], "sweep")
    plotting.stability("out/stability.json", "stability")

Each input may be a result file, its JSON as a dict (``to_dict()``) or the result object.
"""

import argparse
import csv
import json
import math
import os
import sys

TYPE_COLORS = {
    "flap": "tab:blue",
    "lag": "tab:green",
    "torsion": "tab:red",
    "axial": "tab:purple",
}
STYLES = ["-", "--", ":", "-."]


def _load(source):
    """A result as its JSON dict: from a file path, a dict, or an object with to_dict()."""
    if isinstance(source, dict):
        return source
    if hasattr(source, "to_dict"):
        return source.to_dict()
    with open(source, encoding="utf-8") as f:
        return json.load(f)


def _save(fig, out_stem, dpi):
    """out_stem.png and out_stem.svg, each written to a temporary name and renamed."""
    for ext in ("png", "svg"):
        path = f"{out_stem}.{ext}"
        tmp = f"{path}.tmp.{os.getpid()}"
        try:
            fig.savefig(tmp, format=ext, dpi=dpi)
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)


REFERENCE_MARKERS = ["s", "^", "v", "D", "<", ">", "p", "h", "*", "X", "P", "o"]


def read_reference(source):
    """Reference points as a list of (omega [rad/s], frequency [Hz], label): from the CSV
    ``omega_rad_s,frequency_hz,label`` that ``rotorbeam campbell --reference`` writes
    (campbell_reference.csv), or a list of such tuples."""
    if not isinstance(source, (str, os.PathLike)):
        return [(float(w), float(f), str(label)) for w, f, label in source]
    with open(source, encoding="utf-8", newline="") as f:
        return [(float(r["omega_rad_s"]), float(r["frequency_hz"]), r.get("label") or "")
                for r in csv.DictReader(f)]


def campbell(inputs, out_stem, per_rev=False, title=None, max_rays=8, reference=None):
    """Campbell diagram of one or more `campbell` JSON results.

    inputs: one result, or a list of (source, label) pairs; a source is a `campbell` JSON
    file, its dict or a rotorbeam.Campbell; the first is drawn solid, others dashed.
    reference: optional points to draw as markers (see read_reference), one marker per
    label; each label's points are one SVG element with the id ``reference-<label>``.
    Writes out_stem.png and out_stem.svg; each branch line has the SVG id
    ``branch-<input index>-<label>``. Returns the number of branches drawn.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if isinstance(inputs, (str, os.PathLike, dict)) or hasattr(inputs, "to_dict"):
        inputs = [(inputs, "")]  # one result
    fig, ax = plt.subplots(figsize=(8, 6))
    drawn = 0
    types = set()
    fmax = 0.0
    omega_max = 0.0
    end_labels = []  # (frequency, speed, label) at each branch's last point
    for i, (path, label) in enumerate(inputs):
        data = _load(path)
        omega = data["omega"]
        omega_max = max(omega_max, max(omega))
        w_last = max(omega)
        for branch in data["modes"]:
            # no frequency where the branch is an overdamped root (a decay rate, no oscillation)
            overdamped = branch.get("overdamped") or [False] * len(omega)
            if per_rev:
                pts = [(w, f) for w, f, od in zip(omega, branch["frequency_per_rev"], overdamped)
                       if f is not None and not od]
            else:
                pts = [(w, f) for w, f, od in zip(omega, branch["frequency_hz"], overdamped)
                       if not od]
            if not pts:
                continue
            xs, ys = zip(*pts)
            # per rev grows without bound towards rest: the scale from the speeds of at least
            # 10% of the last one
            scaled = [f for w, f in pts if not per_rev or w >= 0.1 * w_last]
            fmax = max([fmax] + scaled)
            types.add(branch["type"])
            (line,) = ax.plot(
                xs,
                ys,
                STYLES[i % len(STYLES)],
                color=TYPE_COLORS.get(branch["type"], "black"),
                marker="o" if i == 0 else None,
                markersize=3,
                label=f'{branch["label"]}' + (f" ({label})" if len(inputs) > 1 else ""),
            )
            line.set_gid(f'branch-{i}-{branch["label"]}')
            drawn += 1
            if i == 0:
                end_labels.append((ys[-1], xs[-1], branch["label"]))
    ref_handles = []
    if reference is not None:
        groups = {}
        for w, f, label in read_reference(reference):
            if per_rev:
                if w <= 0:
                    continue
                f = f / (w / (2 * math.pi))
            groups.setdefault(label, []).append((w, f))
            omega_max = max(omega_max, w)
        for k, (label, pts) in enumerate(groups.items()):
            xs, ys = zip(*pts)
            fmax = max(fmax, max(ys))
            (line,) = ax.plot(xs, ys, ls="none", marker=REFERENCE_MARKERS[k % len(REFERENCE_MARKERS)],
                              markersize=5, markerfacecolor="none", color="black", zorder=3)
            line.set_gid(f"reference-{label or 'points'}")
            ref_handles.append(plt.Line2D([], [], ls="none", color="black", markerfacecolor="none",
                                          marker=REFERENCE_MARKERS[k % len(REFERENCE_MARKERS)],
                                          label=f"{label} (reference)" if label else "reference"))
    # per-rev excitation: f = n Omega / (2 pi), or the horizontal lines n/rev
    if per_rev:
        top = fmax * 1.1 if fmax > 0 else 1
        for n in range(1, max_rays + 1):
            if n <= top:
                ax.axhline(n, color="0.8", lw=0.8, zorder=0)
                ax.text(omega_max, n, f"{n}P", fontsize=7, color="0.5", va="bottom", ha="right")
        ax.set_ylim(0, top)
    else:
        top = fmax * 1.1 if fmax > 0 else 1
        for n in range(1, max_rays + 1):
            f_end = n * omega_max / (2 * math.pi)
            ax.plot([0, omega_max], [0, f_end], color="0.8", lw=0.8, zorder=0)
            # label each ray where it leaves the picture
            x, y = (omega_max, f_end) if f_end <= top else (omega_max * top / f_end, top)
            ax.text(x, y, f"{n}P", fontsize=7, color="0.5", va="top", ha="right")
        ax.set_ylim(0, top)
    _label_ends(ax, end_labels)
    ax.set_xlabel("rotor speed Omega [rad/s]")
    ax.set_ylabel("frequency [per rev]" if per_rev else "frequency [Hz]")
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    handles = [plt.Line2D([], [], color=c, label=t) for t, c in TYPE_COLORS.items() if t in types]
    if len(inputs) > 1:
        handles += [plt.Line2D([], [], color="black", ls=STYLES[i % len(STYLES)], label=label)
                    for i, (_, label) in enumerate(inputs)]
    handles += ref_handles
    ax.legend(handles=handles, fontsize=8, loc="upper left", ncol=2 if len(handles) > 10 else 1)
    fig.tight_layout()
    _save(fig, out_stem, 120)
    plt.close(fig)
    return drawn


def _label_ends(ax, end_labels):
    """Each branch's label beside its last point, moved apart vertically (at least 3% of the
    axis height between neighbours, within the axes) so that close branches' labels do not
    overlap."""
    bottom, top = ax.get_ylim()
    left, right = ax.get_xlim()
    gap = 0.03 * (top - bottom)
    heights = []
    for y, _, _ in sorted(end_labels):
        heights.append(max(min(y, top), heights[-1] + gap) if heights else min(y, top))
    # a stack pushed past the top moves down as a whole (not below the axis)
    excess = max(0.0, heights[-1] - (top - gap / 2)) if heights else 0.0
    heights = [max(h - excess, bottom) for h in heights]
    for h, (y, x, label) in zip(heights, sorted(end_labels)):
        ax.annotate(label, (x, min(y, top)), xytext=(x + 0.01 * (right - left), h),
                    textcoords="data", fontsize=8, va="center", annotation_clip=False)


SWEEP_AXES = {"pitch_deg": "collective pitch [deg]", "omega_rad_s": "rotor speed Omega [rad/s]"}


def sweep(inputs, out_stem, title=None):
    """The results of `rotorbeam sweep` over its parameter: the tip's elastic twist, the tip
    displacement (ux, uy, uz, floating frame) and the hinge angles (if any), one panel each.

    inputs: list of (source, label) pairs, source a `sweep` JSON file or its dict; the first
    drawn solid with markers, others dashed. Points that did not converge are gaps.
    SVG ids: ``twist-<input index>``, ``tip-<input index>-<ux|uy|uz>``,
    ``hinge-<input index>-<name>``. Writes out_stem.png and out_stem.svg; returns the number
    of panels.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = [(_load(src), label) for src, label in inputs]
    hinges = []
    for d, _ in data:
        for p in d["points"]:
            for name in (p.get("hinges") or {}):
                if name not in hinges:
                    hinges.append(name)
    panels = ["twist", "tip"] + (["hinges"] if hinges else [])
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.6 * len(panels) + 1), sharex=True)
    nan = float("nan")
    for i, (d, label) in enumerate(data):
        x = d["sweep"]["values"]
        pts = d["points"]
        ok = [p.get("tip") is not None for p in pts]
        style = dict(ls=STYLES[i % len(STYLES)], marker="o" if i == 0 else None, markersize=3)
        suffix = f" ({label})" if len(data) > 1 else ""
        for ax, panel in zip(axes, panels):
            if panel == "twist":
                y = [p["tip"]["elastic_twist_deg"] if good else nan for p, good in zip(pts, ok)]
                (line,) = ax.plot(x, y, color="tab:red", label=label, **style)
                line.set_gid(f"twist-{i}")
            elif panel == "tip":
                for k, (name, color) in enumerate(
                        [("ux", "tab:purple"), ("uy", "tab:green"), ("uz", "tab:blue")]):
                    y = [p["tip"]["displacement"][k] if good else nan for p, good in zip(pts, ok)]
                    (line,) = ax.plot(x, y, color=color, label=name + suffix, **style)
                    line.set_gid(f"tip-{i}-{name}")
            else:
                for name in hinges:
                    y = [(p["hinges"] or {}).get(name, nan) if good else nan
                         for p, good in zip(pts, ok)]
                    (line,) = ax.plot(x, y, label=name + suffix, **style)
                    line.set_gid(f"hinge-{i}-{name}")
    names = {"twist": "tip elastic twist [deg]", "tip": "tip displacement [m]",
             "hinges": "hinge angle [deg]"}
    for ax, panel in zip(axes, panels):
        ax.set_ylabel(names[panel], fontsize=8)
        ax.grid(True, alpha=0.3)
        if panel != "twist" or len(data) > 1:
            ax.legend(fontsize=7, loc="best")
    parameter = data[0][0]["sweep"]["parameter"]
    axes[-1].set_xlabel(SWEEP_AXES.get(parameter, parameter))
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    _save(fig, out_stem, 110)
    plt.close(fig)
    return len(panels)


FAMILY_COLORS = {"F": "tab:blue", "L": "tab:green", "T": "tab:red", "A": "tab:purple"}
FORM_STYLES = {"collective": "-", "progressing": "--", "regressing": "-.", "differential": ":"}


def stability(source, out_stem, title=None, max_frequency=None):
    """The rotor's modes from `rotorbeam stability` over rotor speed: the frequency in the
    non-rotating frame [Hz] (top) and the real part [1/s] (bottom), the unstable ranges shaded.

    source: a `stability` JSON file, its dict or a rotorbeam.Stability. Drawn: the support's
    modes, every mode unstable somewhere, and the others below max_frequency [Hz] (default:
    three times the highest speed in rev/s, where ground and air resonance happen). Colours
    by the blade mode's type (the label's letter; the support's black), line styles by the
    multiblade form. SVG ids: ``frequency-<label>``, ``real-<label>``, ``unstable-<k>``.
    Writes out_stem.png and out_stem.svg; returns the number of modes drawn.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = _load(source)
    omega = data["omega"]
    if max_frequency is None:
        max_frequency = 3 * max(omega) / (2 * math.pi)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
    drawn = 0
    for mode in data["modes"]:
        label = mode["label"]
        freq = [f if f is not None else float("nan") for f in mode["frequency_hz"]]
        real = [r if r is not None else float("nan") for r in mode["real_part"]]
        support = label.startswith("support")
        # growing beyond round-off (the analysis' own test: a damping ratio below -1e-6)
        unstable = any(d is not None and d < -1e-6 for d in mode["damping_ratio"])
        present = [f for f in freq if f == f]
        if not present:
            continue
        if not (support or unstable or max(present) <= max_frequency):
            continue
        if support:
            color, style = "black", "-"
        else:
            color = FAMILY_COLORS.get(label[:1], "tab:gray")
            form = label.split()[1] if len(label.split()) > 1 else "collective"
            style = FORM_STYLES.get(form, "-")
        width = 2.0 if support or "regressing" in label else 1.2
        (line,) = top.plot(omega, freq, style, color=color, lw=width, label=label)
        line.set_gid(f"frequency-{label}")
        (line,) = bottom.plot(omega, real, style, color=color, lw=width, label=label)
        line.set_gid(f"real-{label}")
        drawn += 1
    for k, u in enumerate(data.get("unstable", [])):
        for ax in (top, bottom):
            patch = ax.axvspan(u["from"], u["to"], color="tab:red", alpha=0.15, lw=0)
            patch.set_gid(f"unstable-{k}")
    top.set_ylim(0, max_frequency)
    top.set_ylabel("frequency, non-rotating frame [Hz]")
    bottom.set_ylabel("real part [1/s] (> 0: unstable)")
    bottom.axhline(0.0, color="black", lw=0.8)
    bottom.set_xlabel("rotor speed Omega [rad/s]")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.legend(fontsize=7, loc="upper left", ncol=2)
    method = {"mbc": "multiblade coordinates", "floquet": "Floquet"}.get(data.get("method"), "")
    top.set_title((title + ": " if title else "") + f"rotor stability ({method})"
                  + ("; unstable ranges shaded" if data.get("unstable") else ""))
    fig.tight_layout()
    _save(fig, out_stem, 110)
    plt.close(fig)
    return drawn


def modeshapes(csv_path, out_stem, title=None):
    """Mode shapes from `rotorbeam modes --out` (mode_shapes.csv, or a rotorbeam.Modes):
    the flap, lag and axial translation and the torsion rotation along the span, the hinges'
    motion included (a rigid flap hinge mode is a straight line), one line per distinct mode
    (identical blades' modes once, with their multiplicity). A panel whose values are all
    round-off beside the largest of the mode set is drawn on the common scale, not
    magnified. Writes out_stem.png and out_stem.svg; returns the number of modes drawn."""
    import csv
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    modes = {}
    if hasattr(csv_path, "mode_shapes_csv"):
        f = io.StringIO(csv_path.mode_shapes_csv())
    else:
        f = open(csv_path, encoding="utf-8")
    with f:
        for row in csv.DictReader(f):
            modes.setdefault(int(row["mode"]), []).append(row)
    panels = [("u_flap", "flap translation"), ("u_lag", "lag translation"),
              ("u_axial", "axial translation"), ("rot_torsion", "torsion rotation [rad]")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 9), sharex=True)
    largest = {key: 0.0 for key, _ in panels}
    for k, rows in sorted(modes.items()):
        s = [float(r["s_m"]) for r in rows]
        first = rows[0]
        label = f'{k}: {float(first["frequency_hz"]):.4g} Hz {first["type"]}'
        if first.get("rigid") == "1":
            label += " (rigid)"
        if int(first.get("multiplicity", "1")) > 1:
            label += f' x{first["multiplicity"]}'
        for ax, (key, _) in zip(axes, panels):
            y = [float(r[key]) for r in rows]
            largest[key] = max(largest[key], max(abs(v) for v in y))
            (line,) = ax.plot(s, y, marker=".", label=label)
            line.set_gid(f"mode-{k}-{key}")
    # The translations share one scale, the torsion rotation has its own; a panel below 1e-6
    # of its scale holds round-off only.
    translation = max(largest[key] for key in ("u_flap", "u_lag", "u_axial")) or 1.0
    for ax, (key, name) in zip(axes, panels):
        scale = largest[key] if key == "rot_torsion" else translation
        if largest[key] <= 1e-6 * scale or scale == 0:
            ax.set_ylim(-1.05 * (scale or 1.0), 1.05 * (scale or 1.0))
        ax.set_ylabel(name, fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("arc length s [m]")
    axes[0].legend(fontsize=7, ncol=2)
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    _save(fig, out_stem, 110)
    plt.close(fig)
    return len(modes)


def deflection(csv_path, out_stem, title=None):
    """The deformed blade from `rotorbeam equilibrium --out` (deflection.csv): the axis in the
    hub frame seen from the side (z over x: flap) and from above (y over x: lag), undeformed
    dashed and deformed solid, and the elastic twist along the span. Writes out_stem.png and
    out_stem.svg (SVG ids ``axis-side``, ``axis-top``, ``twist``); returns the number of nodes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(csv_path, encoding="utf-8", newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    col = lambda key: [r[key] for r in rows]
    fig, axes = plt.subplots(3, 1, figsize=(8, 8))
    for ax, (vertical, name, gid) in zip(axes[:2], [("z", "flap: z [m]", "axis-side"),
                                                    ("y", "lag: y [m]", "axis-top")]):
        ax.plot(col("x0_m"), col(f"{vertical}0_m"), "--", color="0.6", label="undeformed")
        (line,) = ax.plot(col("x_m"), col(f"{vertical}_m"), "-o", markersize=3,
                          color="tab:blue", label="deformed")
        line.set_gid(gid)
        ax.set_ylabel(name, fontsize=8)
        ax.set_xlabel("x [m] (hub frame, radial)", fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    (line,) = axes[2].plot(col("s_m"), col("elastic_twist_deg"), "-o", markersize=3,
                           color="tab:red")
    line.set_gid("twist")
    axes[2].set_ylabel("elastic twist [deg]", fontsize=8)
    axes[2].set_xlabel("arc length s [m]")
    axes[2].grid(True, alpha=0.3)
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    _save(fig, out_stem, 110)
    plt.close(fig)
    return len(rows)


ENERGY_KEYS = ["kinetic", "strain", "potential", "jacobi"]


def plot_time_series(result_or_dict, out_stem=None, blade=1, title=None,
                     energies=ENERGY_KEYS):
    """Time series of a `simulate` result: the tip displacement (ux, uy, uz), the tip's
    elastic twist, the hinge angles (if any) and the energies over time, one panel each.

    result_or_dict: a rotorbeam.Simulation, its to_dict() (the JSON of
    ``rotorbeam simulate --json``) or the path of that JSON file. blade: 1-based.
    With out_stem, writes out_stem.png and out_stem.svg and returns the number of panels;
    without, returns the matplotlib Figure (the caller shows or saves it).
    """
    import matplotlib

    if out_stem is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = _load(result_or_dict)
    blades = data.get("blades") or [data]
    if not 1 <= blade <= len(blades):
        raise ValueError(f"blade: expected 1 to {len(blades)}, got {blade}")
    b = blades[blade - 1]
    t = data["t"]
    panels = ["tip", "twist"] + (["hinges"] if b.get("hinges_deg") else []) + ["energy"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.4 * len(panels) + 1), sharex=True)
    for ax, panel in zip(axes, panels):
        if panel == "tip":
            for k, name in enumerate(["ux", "uy", "uz"]):
                (line,) = ax.plot(t, [u[k] for u in b["tip_displacement"]], label=name)
                line.set_gid(f"tip-{name}")
            ax.set_ylabel("tip displacement [m]", fontsize=8)
        elif panel == "twist":
            (line,) = ax.plot(t, b["tip_elastic_twist_deg"], color="tab:red")
            line.set_gid("tip-elastic-twist")
            ax.set_ylabel("tip elastic twist [deg]", fontsize=8)
        elif panel == "hinges":
            for name, values in b["hinges_deg"].items():
                (line,) = ax.plot(t, values, label=name)
                line.set_gid(f"hinge-{name}")
            ax.set_ylabel("hinge angle [deg]", fontsize=8)
        else:
            for name in energies:
                if name in b["energy"]:
                    (line,) = ax.plot(t, b["energy"][name], label=name)
                    line.set_gid(f"energy-{name}")
            ax.set_ylabel("energy [J]", fontsize=8)
        if panel != "twist":
            ax.legend(fontsize=7, loc="best")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time t [s]")
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    if out_stem is None:
        return fig
    _save(fig, out_stem, 110)
    plt.close(fig)
    return len(panels)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m rotorbeam.plotting")
    sub = parser.add_subparsers(dest="what", required=True)
    c = sub.add_parser("campbell", help="Campbell diagram from campbell JSON results")
    c.add_argument("--input", action="append", required=True, help="campbell JSON file")
    c.add_argument("--label", action="append", default=[], help="label of each input")
    c.add_argument("--out", required=True, help="output file stem (.png and .svg)")
    c.add_argument("--per-rev", action="store_true", help="frequencies normalized per rev")
    c.add_argument("--title")
    c.add_argument("--reference", help="reference points: CSV omega_rad_s,frequency_hz,label")
    w = sub.add_parser("sweep", help="tip twist, displacement and hinges from sweep JSON")
    w.add_argument("--input", action="append", required=True, help="sweep JSON file")
    w.add_argument("--label", action="append", default=[], help="label of each input")
    w.add_argument("--out", required=True, help="output file stem (.png and .svg)")
    w.add_argument("--title")
    m = sub.add_parser("modeshapes", help="mode shapes from mode_shapes.csv")
    m.add_argument("--input", required=True, help="mode_shapes.csv")
    m.add_argument("--out", required=True, help="output file stem (.png and .svg)")
    m.add_argument("--title")
    d = sub.add_parser("deflection", help="the deformed blade from deflection.csv")
    d.add_argument("--input", required=True, help="deflection.csv")
    d.add_argument("--out", required=True, help="output file stem (.png and .svg)")
    d.add_argument("--title")
    s = sub.add_parser("stability", help="rotor modes and unstable ranges from stability JSON")
    s.add_argument("--input", required=True, help="stability JSON file")
    s.add_argument("--out", required=True, help="output file stem (.png and .svg)")
    s.add_argument("--max-frequency", type=float, help="[Hz] highest mode drawn")
    s.add_argument("--title")
    t = sub.add_parser("timeseries", help="time series from simulate JSON")
    t.add_argument("--input", required=True, help="simulate JSON file")
    t.add_argument("--out", required=True, help="output file stem (.png and .svg)")
    t.add_argument("--blade", type=int, default=1, help="which blade (1-based)")
    t.add_argument("--title")
    args = parser.parse_args(argv)
    if args.what == "timeseries":
        plot_time_series(args.input, args.out, blade=args.blade, title=args.title)
        return 0
    if args.what == "stability":
        stability(args.input, args.out, title=args.title, max_frequency=args.max_frequency)
        return 0
    if args.what == "modeshapes":
        modeshapes(args.input, args.out, title=args.title)
        return 0
    if args.what == "deflection":
        deflection(args.input, args.out, title=args.title)
        return 0
    labels = args.label + [f"case {i + 1}" for i in range(len(args.label), len(args.input))]
    if args.what == "sweep":
        sweep(list(zip(args.input, labels)), args.out, title=args.title)
        return 0
    campbell(list(zip(args.input, labels)), args.out, per_rev=args.per_rev, title=args.title,
             reference=args.reference)
    return 0


if __name__ == "__main__":
    sys.exit(main())
