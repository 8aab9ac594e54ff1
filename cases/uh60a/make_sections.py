"""Writes yeo_sections.csv, the UH-60A blade's sections in rotorbeam's keys (the CSV table of
`blade.sections_file`), from the DYMORE/Yeo property set in source/ (see source/ORIGIN.md).

Mapping (DYMORE beam: axis 1 along the span, 2 chordwise, 3 normal; SI units):
  s       <- s_m (arc length from the beam root at r = 0.81787 m), stretched along the
             swept tip (arc_length below)
  EA      <- EA_N
  EI_flap <- EI2_Nm2 (bending about the chordwise axis 2: 6.4e4 N m^2 at mid-span, the flap
             value; EI3 is 2.4e6, the lag value)
  EI_lag  <- EI3_Nm2;  EI_cross <- EI23_Nm2 (zero in this set);  GJ <- GJ_Nm2
  I00     <- m_kg_per_m
  I02     <- I_mom2_kgm (int rho x3^2: about the chordwise axis, = int rho eta^2)
  I20     <- I_mom3_kgm (int rho x2^2, = int rho xi^2). In this set I_mom2 and I_mom3 are
             25% and 75% of the polar I_mom1 at every station but the first (a fixed split
             of one polar value, not two measured ones): the torsional inertia is the data's,
             its split between flap and lag rotary inertia is not.
  I10     <- m * xcm2 with the chordwise c.g. offset measured from this blade's reference
             axis, the swept quarter-chord line (case file): the DYMORE beam is straight, so
             its xcm2 (negative aft: it grows aft along the swept tip, as the tip's mass
             moves aft) is taken relative to the straight line and the quarter-chord line's
             own aft shift y_qc(r) is removed: xi_cg = xcm2 - y_qc(r). Along the straight
             part y_qc = 0 and xi_cg = xcm2.
  shear_center, tension_center: xsc/xct are zero in this set (the reference line is the
             elastic axis).
Run: python3 make_sections.py  (writes yeo_sections.csv beside it)
"""

import csv
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
R0 = 0.81786984  # beam root radius [m]


def quarter_line():
    pts = []
    for line in (HERE / "source" / "quarter_line.dat").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        x, y, _ = (float(v) for v in line.split())
        pts.append((x / 1000, y / 1000))
    return pts


def y_qc(r, pts):
    """The quarter-chord line's chordwise position [m] at radius r (linear, held at the ends)."""
    if r <= pts[0][0]:
        return 0.0 if pts[0][0] > r else pts[0][1]
    for (r0, y0), (r1, y1) in zip(pts, pts[1:]):
        if r <= r1:
            return y0 + (y1 - y0) * (r - r0) / (r1 - r0)
    return pts[-1][1]


def arc_length(s, pts):
    """The DYMORE beam is straight; this blade's axis follows the quarter-chord line, whose
    swept tip is longer by 1/cos(sweep): s beyond the kink is stretched by that factor, so
    that the stations keep their radial positions."""
    # the kink and the tip as the case file's axis has them (the tip at the beam's end,
    # r = R0 + 7.36083 m, the quarter line's sweep continued to it)
    (rk, yk), (rt, yt) = (R0 + 6.78767, 0.0), (R0 + 7.36083, -0.19603)
    s_kink = rk - R0
    if s <= s_kink:
        return s
    return s_kink + (s - s_kink) * ((rt - rk) ** 2 + (yt - yk) ** 2) ** 0.5 / (rt - rk)


def main():
    pts = quarter_line()
    src = (HERE / "source" / "dymore_uh60a_sectional_properties_extracted.csv").read_text()
    rows = [r for r in src.splitlines() if r and not r.startswith("#")]
    reader = csv.DictReader(rows)
    out = ["# UH-60A blade, the Yeo property set of a DYMORE model (source/ORIGIN.md), in",
           "# rotorbeam's section keys; written by make_sections.py (its docstring: the mapping).",
           "s, I00, I10, I20, I02, EA, EI_flap, EI_lag, EI_cross, GJ"]
    for r in reader:
        s = float(r["s_m"])
        m = float(r["m_kg_per_m"])
        # the inboard end (r < 1.99 m) of the quarter-chord line is the root fairing: the
        # blade's reference line there is the straight beam (y_qc taken as 0)
        shift = y_qc(R0 + s, pts) if R0 + s > 1.98839 else 0.0
        xi_cg = float(r["xcm2_m"]) - shift
        out.append(", ".join(f"{v:.9g}" for v in (
            arc_length(s, pts), m, m * xi_cg, float(r["I_mom3_kgm"]), float(r["I_mom2_kgm"]), float(r["EA_N"]),
            float(r["EI2_Nm2"]), float(r["EI3_Nm2"]), float(r["EI23_Nm2"]), float(r["GJ_Nm2"]))))
    (HERE / "yeo_sections.csv").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
