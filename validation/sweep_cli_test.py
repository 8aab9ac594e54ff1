"""`rotorbeam sweep` and `rotorbeam campbell --reference` through the binary, as users drive
them (docs/cli.md, "sweep"): each point against an independent reference (separate `equilibrium`
and `modes` runs of the case with the swept value written into it; the analytic propeller
moment, eq. (17)), the JSON keys, the CSV header, the pictures' SVG ids, bad input (exit 2,
the option named, nothing written), failed points (exit 1, marked, the rest kept).

Usage: sweep_cli_test.py ROTORBEAM SOURCE_DIR
"""

import csv
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import tempfile

EXE, SRC = sys.argv[1], sys.argv[2]
CASES = os.path.join(SRC, "cases")
failures = []
passed = 0

# Two solutions of the same equilibrium (different starts, both at the relative residual
# 1e-10 of the solver) agree to about 1e-9 of their scale; the tests hold 1e-7. Where a
# quasi-rigid part sets the load scale (the propeller-moment case, EA 1e12 N) the residual
# left in torsion is up to ~6e-3 N m: there the twists agree to (r_a + r_b) / k.
SAME_SOLUTION_REL = 1e-7
K_PROPELLER = 1.0 / (0.4 / 1100.633 + 0.1 / 1.0e8)  # N m/rad, its torsion spring
# Eq. (17) idealizes the propeller-moment case (a rigid cuboid on a massless spring); the
# discretized case matches it to 6e-6 (docs/verification.md); held to 1e-4.
EQ17_REL = 1e-4


def check(ok, what):
    global passed
    if ok:
        passed += 1
    else:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    p = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def close(a, b, rel, floor):
    return abs(a - b) <= rel * max(abs(a), abs(b)) + floor


def write_case(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def read(name):
    with open(os.path.join(CASES, name), encoding="utf-8") as f:
        return f.read()


def same_equilibrium(a, b, what, k_torsion=None):
    """a, b: equilibrium objects (docs/results.md) of the same point; k_torsion [N m/rad]: the
    twist tolerance is the residuals' twist on it instead of SAME_SOLUTION_REL."""
    check(a["converged"] and b["converged"], f"{what}: converged")
    scale = max(1e-12, max(abs(x) for x in b["tip"]["displacement"]))
    for x, y in zip(a["tip"]["displacement"], b["tip"]["displacement"]):
        check(abs(x - y) <= SAME_SOLUTION_REL * scale, f"{what}: tip displacement {x} vs {y}")
    ta, tb = a["tip"]["elastic_twist_deg"], b["tip"]["elastic_twist_deg"]
    tol = (math.degrees((a["residual"] + b["residual"]) / k_torsion) if k_torsion
           else SAME_SOLUTION_REL * max(abs(ta), abs(tb)))
    check(abs(ta - tb) <= tol + 1e-9, f"{what}: tip twist {ta} vs {tb} (tolerance {tol:.2e})")
    check(set(a["hinges"]) == set(b["hinges"]), f"{what}: hinge names")
    for k in b["hinges"]:
        check(close(a["hinges"][k], b["hinges"][k], SAME_SOLUTION_REL, 1e-9),
              f"{what}: hinge {k} {a['hinges'][k]} vs {b['hinges'][k]}")
    fa, fb = a["root_loads"]["force"], b["root_loads"]["force"]
    fscale = max(abs(x) for x in fb)
    for x, y in zip(fa, fb):
        check(abs(x - y) <= SAME_SOLUTION_REL * fscale, f"{what}: root force {x} vs {y}")


def equilibrium_of(case_path, *extra):
    out = os.path.join(work, "single.json")
    code, _, err = run("equilibrium", case_path, "--json", out, "--quiet", *extra)
    check(code == 0, f"equilibrium {case_path} {extra}: exit {code} {err}")
    with open(out, encoding="utf-8") as f:
        return json.load(f)


def eq17_twist_deg(pitch_deg):
    """k theta_flex = -Omega^2 (I_eta - I_xi) sin(theta) cos(theta), theta = pitch +
    theta_flex, for cases/propeller_moment.yaml (k = 1 / int ds/GJ, I_eta - I_xi =
    int (I20 - I02) ds, Omega = 100 rad/s), solved by Newton's method."""
    k = K_PROPELLER
    d_i = 0.4 * (8.333e-6 - 8.333e-8) + 0.1 * (8.333333333 - 0.083333333)
    w2 = 100.0**2
    t0 = math.radians(pitch_deg)
    x = 0.0
    for _ in range(50):
        g = k * x + w2 * d_i * math.sin(t0 + x) * math.cos(t0 + x)
        dg = k + w2 * d_i * math.cos(2 * (t0 + x))
        x -= g / dg
    return math.degrees(x)


work = tempfile.mkdtemp()

# 1. Pitch through a `rotate: pitch` (the propeller-moment case): every point against eq. (17)
#    and against a separate `equilibrium` run of the case with that angle written into it.
sweep_json = os.path.join(work, "pm.json")
code, out, err = run("sweep", os.path.join(CASES, "propeller_moment.yaml"), "--pitch", "0:30:4",
                     "--json", sweep_json, "--out", os.path.join(work, "pm"),
                     "--overlay-shape-functions")
check(code == 0, f"sweep propeller_moment: exit {code} {err}")
with open(sweep_json, encoding="utf-8") as f:
    pm = json.load(f)
check(pm["sweep"]["parameter"] == "pitch_deg", "sweep.parameter")
check(pm["sweep"]["values"] == [0, 10, 20, 30], f"sweep.values {pm['sweep']['values']}")
check(pm["sweep"]["shape_functions"] == "complemented", "sweep.shape_functions")
check(len(pm["points"]) == 4, "4 points")
# provenance as in every result: the case file's SHA-256 (hashlib, independent of OpenSSL)
with open(os.path.join(CASES, "propeller_moment.yaml"), "rb") as f:
    digest = hashlib.sha256(f.read()).hexdigest()
check(pm.get("provenance", {}).get("inputs", [{}])[0].get("sha256") == digest,
      "provenance.inputs[0].sha256 is the case file's")
for p in pm["points"]:
    for key in ["omega", "converged", "iterations", "residual", "tip", "hinges", "root_loads"]:
        check(key in p, f"point key {key}")
    check(len(p["tip"]["displacement"]) == 3 and "elastic_twist_deg" in p["tip"], "tip keys")
    check(len(p["root_loads"]["force"]) == 3 and len(p["root_loads"]["moment"]) == 3,
          "root_loads keys")
pm_text = read("propeller_moment.yaml")
for pitch, p in zip(pm["sweep"]["values"], pm["points"]):
    ref = eq17_twist_deg(pitch)
    got = p["tip"]["elastic_twist_deg"]
    check(close(got, ref, EQ17_REL, 1e-9), f"pitch {pitch}: twist {got} vs eq. (17) {ref}")
    case = write_case(os.path.join(work, "pm_single.yaml"),
                      pm_text.replace("angle_deg: 1.0", f"angle_deg: {pitch}"))
    same_equilibrium(p, equilibrium_of(case), f"propeller_moment pitch {pitch}", K_PROPELLER)
# the translational S: no propeller moment, no twist (docs/verification.md)
with open(os.path.join(work, "pm", "sweep_translational.json"), encoding="utf-8") as f:
    tra = json.load(f)
check(tra["sweep"]["shape_functions"] == "translational", "overlay run is translational")
for p in tra["points"]:
    check(abs(p["tip"]["elastic_twist_deg"]) < 1e-9, f"S_tra twist {p['tip']['elastic_twist_deg']}")
# the CSV and the pictures
with open(os.path.join(work, "pm", "sweep.csv"), encoding="utf-8") as f:
    rows = list(csv.reader(f))
check(rows[0] == ["pitch_deg", "omega_rad_s", "converged", "iterations", "residual", "tip_ux_m",
                  "tip_uy_m", "tip_uz_m", "tip_elastic_twist_deg", "root_fx_N", "root_fy_N",
                  "root_fz_N", "root_mx_Nm", "root_my_Nm", "root_mz_Nm"], f"CSV header {rows[0]}")
check(len(rows) == 5, f"CSV rows {len(rows)}")
check(all(close(float(r[8]), p["tip"]["elastic_twist_deg"], 1e-9, 1e-12)
          for r, p in zip(rows[1:], pm["points"])), "CSV twist = JSON twist")
for name in ["sweep.png", "sweep.svg", "sweep.json", "sweep_translational.json"]:
    path = os.path.join(work, "pm", name)
    check(os.path.isfile(path) and os.path.getsize(path) > 0, f"{name} written")
with open(os.path.join(work, "pm", "sweep.svg"), encoding="utf-8") as f:
    svg = f.read()
for gid in ["twist-0", "twist-1", "tip-0-uz", "tip-1-uy"]:
    check(f'id="{gid}"' in svg, f"sweep.svg has {gid}")
check(not [n for n in os.listdir(os.path.join(work, "pm")) if ".tmp" in n], "no temporary files")

# 2. Pitch through a pitch hinge's spring (the articulated rotor: 4 blades, gravity, the
#    pitch link 6e4 N m/rad, neutral_deg 8): the sweep sets neutral_deg; forward and reversed
#    sweeps and separate runs give the same points.
ar_text = read("articulated_rotor.yaml")
code, out, err = run("sweep", os.path.join(CASES, "articulated_rotor.yaml"), "--pitch", "0:12:3",
                     "--json", os.path.join(work, "ar.json"), "--quiet")
check(code == 0, f"sweep articulated_rotor: exit {code} {err}")
code2, _, err2 = run("sweep", os.path.join(CASES, "articulated_rotor.yaml"), "--pitch", "12:0:3",
                     "--json", os.path.join(work, "ar_rev.json"), "--quiet")
check(code2 == 0, f"reversed sweep: exit {code2} {err2}")
with open(os.path.join(work, "ar.json"), encoding="utf-8") as f:
    ar = json.load(f)
with open(os.path.join(work, "ar_rev.json"), encoding="utf-8") as f:
    ar_rev = json.load(f)
check("pitch hinge" in ar["sweep"].get("input", ""), f"sweep.input {ar['sweep'].get('input')}")
for pitch, p, q in zip(ar["sweep"]["values"], ar["points"], reversed(ar_rev["points"])):
    single = equilibrium_of(write_case(os.path.join(work, "ar_single.yaml"),
                                       ar_text.replace("neutral_deg: 8.0",
                                                       f"neutral_deg: {pitch}")))
    same_equilibrium(p, single, f"articulated pitch {pitch}")
    same_equilibrium(q, single, f"articulated reversed pitch {pitch}")
    # the pitch link gives: the hinge sits below the control input (the propeller moment is
    # nose down), by less than a degree with 6e4 N m/rad
    dev = p["hinges"]["pitch_deg"] - pitch
    check(-1.0 < dev < 0.1, f"pitch hinge {p['hinges']['pitch_deg']} at control {pitch}")

# 3. Rotor speed: points against separate `equilibrium --omega` runs; --modes against `modes`.
code, out, err = run("sweep", os.path.join(CASES, "twisted_blade.yaml"), "--omega-range",
                     "0:30:4", "--json", os.path.join(work, "tb.json"), "--out",
                     os.path.join(work, "tb"), "--modes", "3")
check(code == 0, f"sweep --omega-range: exit {code} {err}")
with open(os.path.join(work, "tb.json"), encoding="utf-8") as f:
    tb = json.load(f)
check(tb["sweep"]["parameter"] == "omega_rad_s" and tb["sweep"]["values"] == [0, 10, 20, 30],
      "omega sweep values")
with open(os.path.join(work, "tb", "sweep.csv"), encoding="utf-8") as f:
    header = f.readline().strip()
check(header.startswith("omega_rad_s,converged,") and header.endswith(",f1_hz,f2_hz,f3_hz"),
      f"omega sweep CSV header {header}")
for w, p in zip(tb["sweep"]["values"], tb["points"]):
    if w > 0:
        same_equilibrium(p, equilibrium_of(os.path.join(CASES, "twisted_blade.yaml"), "--omega",
                                           str(w)), f"twisted_blade omega {w}")
    check(len(p["modes"]) == 3, "3 modes per point")
    out_m = os.path.join(work, "modes.json")
    # four blades: each blade's modes, blade 1's are the sweep's
    code, _, err = run("modes", os.path.join(CASES, "twisted_blade.yaml"), "--omega", str(w),
                       "--modes", "12", "--json", out_m, "--quiet")
    check(code == 0, f"modes --omega {w}: exit {code} {err}")
    with open(out_m, encoding="utf-8") as f:
        ref = [m for m in json.load(f)["modes"] if m["blade"] == 1][:3]
    for a, b in zip(p["modes"], ref):
        check(close(a["frequency_hz"], b["frequency_hz"], 1e-6, 1e-9),
              f"omega {w}: mode {a['frequency_hz']} vs modes {b['frequency_hz']}")
# the propeller-moment case's torsion frequency at 100 rad/s against eq. (19)
# (docs/verification.md: 18.1958 Hz), through --modes of a speed sweep
code, out, err = run("sweep", os.path.join(CASES, "propeller_moment.yaml"), "--omega-range",
                     "50:100:2", "--modes", "1", "--json", os.path.join(work, "pmw.json"),
                     "--quiet")
with open(os.path.join(work, "pmw.json"), encoding="utf-8") as f:
    f1 = json.load(f)["points"][-1]["modes"][0]["frequency_hz"]
check(close(f1, 18.1958, 1e-4, 0), f"T1 at 100 rad/s {f1} vs eq. (19) 18.1958 Hz")

# 4. Bad input: exit 2, the option (or key) named, no output written.
no_pitch = write_case(os.path.join(work, "no_pitch.yaml"),
                      re.sub(r"root:\n  - rotate: pitch\n    angle_deg: 1.0\n",
                             "root:\n  - offset: [0.1, 0, 0]\n", pm_text))
free_pitch = write_case(os.path.join(work, "free_pitch.yaml"),
                        ar_text.replace("stiffness: 6.0e4", "stiffness: 0.0"))
pm_case = os.path.join(CASES, "propeller_moment.yaml")
bad = [
    (["--pitch", "0:10"], "--pitch"),
    (["--pitch", "0:10:0"], "--pitch"),
    (["--pitch", "0:10:10001"], "--pitch"),
    (["--pitch", "0:10:x"], "--pitch"),
    (["--pitch", "a:10:3"], "--pitch"),
    (["--pitch", "0:10:3:4"], "--pitch"),
    (["--pitch", "-100:0:3"], "--pitch"),
    (["--pitch", "nan:0:3"], "--pitch"),
    (["--pitch", "1:2:1"], "--pitch"),
    (["--omega-range", "-1:5:3"], "--omega-range"),
    (["--omega-range", "0:5:3", "--pitch", "0:1:2"], "--pitch"),
    (["--omega-range", "0:5:3", "--omega", "3"], "--omega"),
    ([], "--pitch / --omega-range"),
    (["--pitch", "0:1:2", "--modes", "0"], "--modes"),
]
for args, named in bad:
    code, _, err = run("sweep", pm_case, *args, "--json", os.path.join(work, "bad.json"),
                       "--out", os.path.join(work, "bad_out"))
    check(code == 2, f"sweep {args}: exit {code}, expected 2")
    check(named in err, f"sweep {args}: message does not name {named}: {err}")
    check(not os.path.exists(os.path.join(work, "bad.json")), f"sweep {args}: wrote the JSON")
    check(not os.path.exists(os.path.join(work, "bad_out")), f"sweep {args}: made --out")
for case, named in [(no_pitch, "no pitch to sweep"), (free_pitch, "root[5].stiffness")]:
    code, _, err = run("sweep", case, "--pitch", "0:10:3", "--json", os.path.join(work, "bad.json"))
    check(code == 2, f"sweep {case}: exit {code}, expected 2")
    check(named in err and os.path.basename(case) in err, f"sweep {case}: message {err}")
    check(not os.path.exists(os.path.join(work, "bad.json")), f"sweep {case}: wrote the JSON")
# a speed sweep needs no pitch
code, _, err = run("sweep", no_pitch, "--omega-range", "0:100:2", "--quiet")
check(code == 0, f"speed sweep of a case without pitch: exit {code} {err}")

# 5. Points that fail: the sweep goes on, marks them and exits 1; the JSON and CSV are
#    complete (the converged points kept).
fail_json = os.path.join(work, "fail.json")
code, out, err = run("sweep", os.path.join(CASES, "twisted_blade.yaml"), "--omega-range",
                     "0:30:3", "--max-iterations", "1", "--json", fail_json, "--out",
                     os.path.join(work, "fail"))
check(code == 1, f"failing sweep: exit {code}, expected 1 ({err})")
check("points failed" in err and "residual" in err, f"failing sweep: message {err}")
with open(fail_json, encoding="utf-8") as f:
    fail = json.load(f)
conv = [p["converged"] for p in fail["points"]]
check(conv[0] and not all(conv), f"failing sweep: converged {conv}")
for p in fail["points"]:
    if not p["converged"]:
        check(p["tip"] is None and "residual" in p["message"], "failed point: tip null, message")
with open(os.path.join(work, "fail", "sweep.csv"), encoding="utf-8") as f:
    rows = list(csv.reader(f))
check([r[1] for r in rows[1:]] == ["1" if c else "0" for c in conv], "CSV converged column")
check(all(len(r) == len(rows[0]) for r in rows), "CSV rows have the header's width")

# 6. campbell --reference: the points on the picture, one SVG element per label with one
#    marker per point; speeds as fractions, frequencies per rev converted; bad files exit 2.
ref = write_case(os.path.join(work, "ref.csv"),
                 "# a comment\nomega_fraction,frequency_per_rev,label\n"
                 "0.5,2.0,A\n1.0,1.0,A\n1.0,0.5,B\n")
cb = os.path.join(work, "cb")
code, out, err = run("campbell", pm_case, "--omega-range", "0:100:3", "--modes", "2", "--out",
                     cb, "--reference", ref, "--quiet")
check(code == 0, f"campbell --reference: exit {code} {err}")
with open(os.path.join(cb, "campbell_reference.csv"), encoding="utf-8") as f:
    pts = list(csv.DictReader(f))
expected = [(50, 2.0 * 50 / (2 * math.pi), "A"), (100, 100 / (2 * math.pi), "A"),
            (100, 0.5 * 100 / (2 * math.pi), "B")]
check(len(pts) == 3 and all(close(float(p["omega_rad_s"]), w, 1e-12, 0) and
                            close(float(p["frequency_hz"]), fz, 1e-12, 0) and p["label"] == lab
                            for p, (w, fz, lab) in zip(pts, expected)),
      f"campbell_reference.csv {pts}")
with open(os.path.join(cb, "campbell.svg"), encoding="utf-8") as f:
    svg = f.read()
for label, n in [("A", 2), ("B", 1)]:
    m = re.search(r'<g id="reference-%s">(.*?)</g>\s*</g>' % label, svg, re.S)
    check(m is not None, f"campbell.svg has reference-{label}")
    if m:
        markers = len(re.findall(r"<use ", m.group(1)))
        check(markers == n, f"reference-{label}: {markers} markers, expected {n}")
check('id="branch-0-' in svg, "campbell.svg still has its branches")
code, _, err = run("campbell", pm_case, "--modes", "2", "--reference", ref)
check(code == 2 and "--out" in err, f"--reference without --out: exit {code} {err}")
bad_refs = [
    ("omega,frequency_hz\n1,2\n", "column 'omega'"),
    ("omega_rad_s,frequency_hz\n1,x\n", "column 'frequency_hz'"),
    ("omega_rad_s,frequency_hz\n1,-2\n", "column 'frequency_hz'"),
    ("omega_rad_s,frequency_hz\n1\n", "fields"),
    ("omega_rad_s,label\n1,A\n", "header"),
    ("omega_rad_s,frequency_per_rev\n0,2\n", "frequency_per_rev"),
    ("omega_rad_s,frequency_hz\n", "at least one point"),
    ("", "header row"),
]
for i, (text, named) in enumerate(bad_refs):
    path = write_case(os.path.join(work, f"bad_ref{i}.csv"), text)
    out_dir = os.path.join(work, f"bad_cb{i}")
    code, _, err = run("campbell", pm_case, "--modes", "2", "--out", out_dir, "--reference", path)
    check(code == 2, f"bad reference {text!r}: exit {code}, expected 2")
    check(named in err and f"bad_ref{i}.csv" in err and "--reference" in err,
          f"bad reference {text!r}: message {err}")
    check(not os.path.exists(os.path.join(out_dir, "campbell.json")),
          f"bad reference {text!r}: wrote results")
code, _, err = run("campbell", pm_case, "--modes", "2", "--out", os.path.join(work, "cbm"),
                   "--reference", os.path.join(work, "does-not-exist.csv"))
check(code == 2, f"missing reference file: exit {code}")

print(f"sweep_cli_test: {passed} checks passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
