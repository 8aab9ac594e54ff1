#!/usr/bin/env bash
# The command line as users and outside test suites drive it (docs/cli.md): every bad-input case
# of bad_input/ exits 2 with a message naming the file and the key path, for `check` and for
# the analysis commands, and writes no output file; usage errors exit 2; a failed
# computation exits 1 and says why; results are complete JSON with the keys of docs/results.md.
set -u
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
passed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }

expect_exit() {  # expected_code description command...
  local want=$1 what=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then fail "$what: exit $got, expected $want ($(head -c 300 "$work/err"))"; return 1; fi
  pass
}

# 1. Every bad-input class, through check and modes: exit 2, file and key path named, no JSON.
while IFS=$'\t' read -r file text; do
  case "$file" in ''|\#*) continue ;; esac
  for cmd in check modes; do
    json="$work/result.json"
    rm -f "$json"
    if [ "$cmd" = check ]; then
      expect_exit 2 "$cmd $file" "$exe" check "$src/validation/bad_input/$file" || continue
    else
      expect_exit 2 "$cmd $file" "$exe" modes "$src/validation/bad_input/$file" --json "$json" || continue
    fi
    grep -qF -- "$text" "$work/err" || fail "$cmd $file: message lacks '$text': $(cat "$work/err")"
    grep -qF -- "$file" "$work/err" || fail "$cmd $file: message does not name the file"
    [ -e "$json" ] && fail "$cmd $file: wrote $json"
    ls "$work" | grep -q '\.tmp\.' && fail "$cmd $file: left a temporary file"
  done
done <"$src/validation/bad_input/expectations.txt"

# 2. Usage errors: exit 2.
expect_exit 2 "no command" "$exe"
expect_exit 2 "unknown command" "$exe" frobnicate
expect_exit 2 "missing case" "$exe" modes
expect_exit 2 "missing file" "$exe" modes "$work/does-not-exist.yaml"
expect_exit 2 "negative omega" "$exe" modes "$src/cases/propeller_moment.yaml" --omega -3
expect_exit 2 "bad shape functions" "$exe" modes "$src/cases/propeller_moment.yaml" --shape-functions cubic
expect_exit 2 "unknown option" "$exe" equilibrium "$src/cases/propeller_moment.yaml" --frobnicate
expect_exit 0 "help" "$exe" --help
expect_exit 0 "command help" "$exe" modes --help

# 3. A computation that fails: exit 1, the residual said, no result written.
rm -f "$work/fail.json"
if expect_exit 1 "non-converged equilibrium" "$exe" equilibrium "$src/cases/twisted_blade.yaml" \
    --max-iterations 1 --json "$work/fail.json"; then
  grep -q "residual" "$work/err" || fail "non-converged: message lacks the residual"
  [ -e "$work/fail.json" ] && fail "non-converged: wrote a result"
fi

# campbell takes --max-iterations for each speed's equilibrium: too few fail at the speed that
# needs more (exit 1, the speed and the residual said, nothing written); enough change nothing.
rm -f "$work/fail.json"
if expect_exit 1 "campbell --max-iterations 1" "$exe" campbell "$src/cases/twisted_blade.yaml" \
    --omega-range 0:30:4 --modes 2 --max-iterations 1 --json "$work/fail.json"; then
  grep -q "at omega = 10 rad/s: .*residual" "$work/err" ||
    fail "campbell --max-iterations 1: message lacks the speed or the residual: $(cat "$work/err")"
  [ -e "$work/fail.json" ] && fail "campbell --max-iterations 1: wrote a result"
fi
if expect_exit 0 "campbell --max-iterations 40" "$exe" campbell "$src/cases/twisted_blade.yaml" \
    --omega-range 0:30:4 --modes 2 --max-iterations 40 --json "$work/cb40.json" --quiet &&
   expect_exit 0 "campbell" "$exe" campbell "$src/cases/twisted_blade.yaml" \
    --omega-range 0:30:4 --modes 2 --json "$work/cb.json" --quiet; then
  cmp -s "$work/cb40.json" "$work/cb.json" || fail "campbell --max-iterations 40 (the default) changed the result"
fi

# An articulated blade at rest under gravity hangs from its free flap hinge (the angle
# reported in (-180, 180]); its modes and a Campbell sweep say the equilibrium is stable. A
# state beyond the beam's small strains is a failed computation: exit 1, the element named.
cat >"$work/hanging.yaml" <<'EOF_CASE'
name: hanging-blade
rotor: { omega: 0.0, blades: 1, gravity: [0, 0, -9.81] }
root:
  - offset: [0.3, 0, 0]
  - hinge: flap
    stiffness: 0
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0, twist_deg: 0.0 }
    - { x: 5.0, y: 0.0, z: 0.0, twist_deg: 0.0 }
  sections:
    - { s: 0.0, I00: 10.0, I20: 0.25, I02: 0.01, EA: 4.0e8, EI_flap: 2.0e5, EI_lag: 4.0e6, GJ: 1.5e5 }
    - { s: 5.0, I00: 10.0, I20: 0.25, I02: 0.01, EA: 4.0e8, EI_flap: 2.0e5, EI_lag: 4.0e6, GJ: 1.5e5 }
  mesh: { elements: 20 }
EOF_CASE
if expect_exit 0 "equilibrium of a hanging blade" "$exe" equilibrium "$work/hanging.yaml" \
    --json "$work/hang.json" --quiet; then
  python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['hinges']['flap_deg']; assert abs(f + 90) < 1e-6, f" \
      "$work/hang.json" || fail "hanging blade: flap angle not -90 deg"
fi
if expect_exit 0 "modes of a hanging blade" "$exe" modes "$work/hanging.yaml" --modes 3 \
    --json "$work/hang_modes.json" --quiet; then
  python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['stable'] is True" \
      "$work/hang_modes.json" || fail "hanging blade: modes JSON lacks \"stable\": true"
  grep -q "warning" "$work/err" && fail "hanging blade: a warning for a stable equilibrium"
fi
if expect_exit 0 "campbell of a hanging blade" "$exe" campbell "$work/hanging.yaml" \
    --omega-range 2:20:10 --modes 3 --json "$work/hang_cb.json" --quiet; then
  python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['stable'] == [True] * 10" \
      "$work/hang_cb.json" || fail "hanging blade: campbell JSON \"stable\" is not ten times true"
fi
sed -e 's/EA: 4.0e8/EA: 1.5e7/g' -e 's/omega: 0.0/omega: 60.0/' "$work/hanging.yaml" >"$work/soft.yaml"
rm -f "$work/soft.json"
if expect_exit 1 "equilibrium beyond small strains" "$exe" equilibrium "$work/soft.yaml" \
    --json "$work/soft.json"; then
  grep -q "element 1 (s = 0 to 0.25 m) has the axial strain" "$work/err" ||
    fail "strain beyond the model: message lacks the element or the strain: $(cat "$work/err")"
  [ -e "$work/soft.json" ] && fail "strain beyond the model: wrote a result"
fi

# 4. Results: the keys of docs/results.md, complete JSON.
if expect_exit 0 "modes --json" "$exe" modes "$src/cases/propeller_moment.yaml" --json "$work/m.json" --quiet; then
  python3 - "$work/m.json" <<'PY' || fail "modes JSON keys"
import json, sys
r = json.load(open(sys.argv[1]))
assert set(["omega", "equilibrium", "modes"]) <= set(r)
e = r["equilibrium"]
for k in ["omega", "converged", "iterations", "residual", "tip", "hinges", "root_loads"]:
    assert k in e, k
assert len(e["tip"]["displacement"]) == 3 and "elastic_twist_deg" in e["tip"]
assert len(e["root_loads"]["force"]) == 3 and len(e["root_loads"]["moment"]) == 3
m = r["modes"][0]
for k in ["frequency_hz", "frequency_per_rev", "damping_ratio", "type", "energy_fractions"]:
    assert k in m, k
assert set(m["energy_fractions"]) == {"flap", "lag", "torsion", "axial"}
f = [x["frequency_hz"] for x in r["modes"]]
assert f == sorted(f)
PY
fi
if expect_exit 0 "equilibrium --json -" "$exe" equilibrium "$src/cases/propeller_moment.yaml" --json -; then
  python3 -c "import json,sys; json.load(open('$work/out'))" || fail "equilibrium --json - is not pure JSON on stdout"
fi
# 5. Campbell: table, CSV with a header, JSON, and pictures (PNG, SVG) with one line per branch.
if expect_exit 0 "campbell --out" "$exe" campbell "$src/cases/propeller_moment.yaml" \
    --omega-range 0:100:6 --modes 3 --out "$work/cb" --overlay-shape-functions --quiet; then
  for f in campbell.csv campbell.json campbell_translational.json campbell.png campbell.svg; do
    [ -s "$work/cb/$f" ] || fail "campbell: $f missing or empty"
  done
  head -1 "$work/cb/campbell.csv" | grep -q '^omega_rad_s,T1_hz' || fail "campbell.csv header"
  [ "$(wc -l <"$work/cb/campbell.csv")" -eq 7 ] || fail "campbell.csv: expected 6 speeds"
  n=$(grep -o 'id="branch-0-[^"]*"' "$work/cb/campbell.svg" | sort -u | wc -l)
  [ "$n" -eq 3 ] || fail "campbell.svg: $n branches of the first sweep, expected 3"
  n=$(grep -o 'id="branch-1-[^"]*"' "$work/cb/campbell.svg" | sort -u | wc -l)
  [ "$n" -eq 3 ] || fail "campbell.svg: $n branches of the overlaid sweep, expected 3"
fi
# 6. Mode shapes of one speed: table and picture.
if expect_exit 0 "modes --out" "$exe" modes "$src/cases/propeller_moment.yaml" --modes 3 \
    --out "$work/ms" --quiet; then
  [ "$(wc -l <"$work/ms/mode_shapes.csv")" -eq $((1 + 3 * 6)) ] || fail "mode_shapes.csv rows"
  [ -s "$work/ms/mode_shapes.png" ] && [ -s "$work/ms/mode_shapes.svg" ] || fail "mode shape pictures"
fi
# 6b. The deformed blade of an equilibrium: table (a row per node) and picture of the axis.
if expect_exit 0 "equilibrium --out" "$exe" equilibrium "$src/cases/articulated_rotor.yaml" \
    --out "$work/eq" --quiet; then
  head -1 "$work/eq/deflection.csv" | grep -q '^s_m,x0_m,y0_m,z0_m,x_m,y_m,z_m,' ||
    fail "deflection.csv header"
  [ "$(wc -l <"$work/eq/deflection.csv")" -eq $((1 + 17)) ] || fail "deflection.csv: 17 nodes"
  grep -q 'id="axis-side"' "$work/eq/deflection.svg" || fail "deflection.svg: no side view"
  [ -s "$work/eq/deflection.png" ] || fail "deflection.png missing"
fi
expect_exit 2 "bad omega range" "$exe" campbell "$src/cases/propeller_moment.yaml" --omega-range 5:1:3
expect_exit 2 "omega range count" "$exe" campbell "$src/cases/propeller_moment.yaml" --omega-range 0:1:x
# START:STOP:COUNT options (one parser, app/value_range.cc): each option's limits and wording.
while IFS='|' read -r cmd option value why; do
  case "$cmd" in ''|\#*) continue ;; esac
  if expect_exit 2 "$cmd $option $value" "$exe" "$cmd" "$src/cases/propeller_moment.yaml" \
      "$option" "$value"; then
    unit="rad/s, COUNT >= 2"
    [ "$cmd" = sweep ] && unit=rad/s
    [ "$option" = --pitch ] && unit=degrees
    want="rotorbeam: error: command line: $option: expected START:STOP:COUNT ($unit), $why, got '$value'"
    [ "$(cat "$work/err")" = "$want" ] || fail "$cmd $option $value: '$(cat "$work/err")', expected '$want'"
  fi
done <<'EOF'
campbell|--omega-range|5:1:3|0 <= START <= STOP <= 1e+06
campbell|--omega-range|-1:5:3|0 <= START <= STOP <= 1e+06
campbell|--omega-range|nan:1:3|0 <= START <= STOP <= 1e+06
campbell|--omega-range|0:2e6:3|0 <= START <= STOP <= 1e+06
campbell|--omega-range|0:1:x|numbers
campbell|--omega-range|0:1|three fields
campbell|--omega-range|0:1:2:3|three fields
campbell|--omega-range|0:5:1|COUNT from 2 to 100000
campbell|--omega-range|0:5:100001|COUNT from 2 to 100000
sweep|--pitch|0:10|three fields separated by ':'
sweep|--pitch|0:10:3:4|three fields separated by ':'
sweep|--pitch|a:10:3|numbers
sweep|--pitch|0:10:0|COUNT from 1 to 10000
sweep|--pitch|0:10:10001|COUNT from 1 to 10000
sweep|--pitch|-100:0:3|START and STOP from -90 to 90
sweep|--pitch|1:2:1|COUNT 1 needs START = STOP
sweep|--omega-range|-1:5:3|START and STOP from 0 to 1e+06
sweep|--omega-range|0:2e6:3|START and STOP from 0 to 1e+06
sweep|--omega-range|5:1:1|COUNT 1 needs START = STOP
EOF
# Accepted: the last speed is STOP exactly (0.1 + (0.3 - 0.1) is not 0.3 in doubles).
if expect_exit 0 "campbell --omega-range ends at STOP" "$exe" campbell \
    "$src/cases/propeller_moment.yaml" --omega-range 0.1:0.3:3 --modes 1 --json "$work/w.json" --quiet; then
  python3 -c "import json; w = json.load(open('$work/w.json'))['omega']; assert w == [0.1, 0.2, 0.3], w" ||
    fail "campbell --omega-range 0.1:0.3:3: not [0.1, 0.2, 0.3]"
fi

# 7. Hinges: the equilibrium reports the hinge angles; modes of N blades carry their blade.
if expect_exit 0 "modes articulated" "$exe" modes "$src/cases/articulated_rotor.yaml" --modes 2 \
    --json "$work/art.json" --quiet; then
  python3 - "$work/art.json" <<'PY' || fail "modes articulated: JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert set(j["equilibrium"]["hinges"]) == {"flap_deg", "lag_deg", "pitch_deg"}, j["equilibrium"]["hinges"]
assert len(j["modes"]) == 8 and {m["blade"] for m in j["modes"]} == {1, 2, 3, 4}
PY
fi
# The console table of N > 1 blades says each mode's blade, as the JSON does (--json -: the
# JSON on stdout, the table on stderr); one blade: no blade column.
if expect_exit 0 "modes articulated, console" "$exe" modes "$src/cases/articulated_rotor.yaml" \
    --modes 2 --json -; then
  python3 - "$work/out" "$work/err" <<'PY' || fail "modes articulated: console blade column"
import json, sys
modes = json.load(open(sys.argv[1]))["modes"]
lines = open(sys.argv[2]).read().splitlines()
header = next(i for i, l in enumerate(lines) if l.split()[:4] == ["#", "blade", "x", "f"])
# the four identical blades' modes once each, blade 1's, with the multiplicity 4; `#` is the
# mode's place in the JSON's list of every blade's modes
distinct = [i for i, m in enumerate(modes) if m["blade"] == 1]
rows = [l.split() for l in lines[header + 1:header + 1 + len(distinct)]]
assert [int(r[0]) - 1 for r in rows] == distinct, rows
assert all(r[1] == "1" and r[2] == "4" for r in rows), rows
assert all(abs(float(r[3]) - modes[i]["frequency_hz"]) <= 1e-5 * max(1, modes[i]["frequency_hz"])
           for r, i in zip(rows, distinct)), rows
assert len(modes) == 4 * len(distinct)
PY
fi
if expect_exit 0 "modes one blade, console" "$exe" modes "$src/cases/propeller_moment.yaml" --modes 2; then
  grep -q '^ *# *f \[Hz\]' "$work/out" || fail "modes one blade: table header without blade column"
  grep '^ *# ' "$work/out" | grep -q 'blade' && fail "modes one blade: a blade column"
fi
# 8. simulate: JSON with the documented keys, a CSV time series with a header, no temporary file.
if expect_exit 0 "simulate" "$exe" simulate "$src/cases/spin_up.yaml" --from undeformed \
    --t-end 0.5 --dt 0.05 --out "$work/sim" --json "$work/sim.json" --quiet; then
  python3 - "$work/sim.json" <<'PY' || fail "simulate: JSON"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("t", "tip_displacement", "tip_elastic_twist_deg", "energy"):
    assert k in j, k
assert len(j["t"]) == 11 and len(j["tip_displacement"]) == 11 and j["completed"]
assert j["model"] == "full"
PY
  head -1 "$work/sim/time_series.csv" | grep -q '^t_s,psi_deg,omega_rad_s,tip_ux_m' || fail "time_series.csv header"
  [ "$(wc -l <"$work/sim/time_series.csv")" -eq 12 ] || fail "time_series.csv: expected 11 rows"
  ls "$work/sim" | grep -q '\.tmp\.' && fail "simulate: left a temporary file"
fi
expect_exit 2 "simulate bad --dt" "$exe" simulate "$src/cases/spin_up.yaml" --dt -1
expect_exit 2 "simulate bad --from" "$exe" simulate "$src/cases/spin_up.yaml" --from nowhere
expect_exit 2 "simulate bad --rho-inf" "$exe" simulate "$src/cases/spin_up.yaml" --rho-inf 2
# 8b. simulate --model modal: the same JSON and CSV from the reduced model (a constant speed:
# the articulated rotor without its spin-up); a varying speed, --from undeformed and more
# modes than a blade has DOFs are refused (exit 2).
sed '/omega_profile/d' "$src/cases/articulated_rotor.yaml" >"$work/constant_speed.yaml"
if expect_exit 0 "simulate --model modal" "$exe" simulate "$work/constant_speed.yaml" \
    --model modal --modal-modes 6 --t-end 0.1 --dt 0.01 --out "$work/modal" \
    --json "$work/modal.json" --quiet; then
  python3 - "$work/modal.json" <<'PY' || fail "simulate --model modal: JSON"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("t", "psi_deg", "omega", "tip_displacement", "tip_elastic_twist_deg", "hinges_deg",
          "energy", "root_loads", "blades"):
    assert k in j, k
assert len(j["t"]) == 11 and len(j["blades"]) == 4 and j["completed"] and j["model"] == "modal"
PY
  head -1 "$work/modal/time_series.csv" | grep -q '^t_s,psi_deg,omega_rad_s,flap_deg' ||
    fail "simulate --model modal: time_series.csv header"
  [ "$(wc -l <"$work/modal/time_series.csv")" -eq 12 ] || fail "modal time_series.csv: 11 rows"
fi
if expect_exit 2 "simulate --model modal, spin-up" "$exe" simulate "$src/cases/spin_up.yaml" \
    --model modal; then
  grep -qF "rotor.omega_profile" "$work/err" || fail "modal spin-up: message lacks the key"
fi
if expect_exit 2 "simulate --modal-modes above the DOFs" "$exe" simulate \
    "$work/constant_speed.yaml" --model modal --modal-modes 100000; then
  grep -qF -- "--modal-modes" "$work/err" || fail "--modal-modes: message lacks the option"
fi
expect_exit 2 "simulate --model modal --from undeformed" "$exe" simulate \
    "$work/constant_speed.yaml" --model modal --from undeformed
expect_exit 2 "simulate bad --model" "$exe" simulate "$src/cases/spin_up.yaml" --model reduced

# 8c. A rotor on a hub support: simulate integrates blades and support (the support's series
# and the energy balance in the JSON and the CSV); equilibrium reports the support's static
# deflection; the analyses of blades on a fixed hub and the modal model refuse it (exit 2,
# hub.support named).
if expect_exit 0 "simulate on a hub support" "$exe" simulate "$src/cases/hub_support.yaml" \
    --t-end 0.4 --dt 0.01 --out "$work/hs" --json "$work/hs.json" --quiet; then
  python3 - "$work/hs.json" <<'PY' || fail "simulate on a hub support: JSON"
import json, sys
j = json.load(open(sys.argv[1]))
s = j["support"]
assert set(s) == {"x_m", "y_m", "z_m", "energy"}, set(s)
assert len(s["z_m"]) == 41 and len(j["energy_less_drive_work"]) == 41
assert max(abs(z) for z in s["z_m"]) > 1e-3  # the hub sags on its vertical spring
assert "drive_torque_Nm" in j and "drive_work" in j["energy"] and len(j["blades"]) == 4
PY
  head -1 "$work/hs/time_series.csv" | grep -q ',support_x_m,support_y_m,support_z_m,support_kinetic_J,support_potential_J,energy_less_drive_work_J$' ||
    fail "simulate on a hub support: time_series.csv header"
fi
if expect_exit 0 "equilibrium on a hub support" "$exe" equilibrium "$src/cases/hub_support.yaml" \
    --json "$work/hs_eq.json" --quiet; then
  python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['support']; assert s['z_m'] < -1e-3 and abs(s['x_m']) < 1e-12, s" \
      "$work/hs_eq.json" || fail "equilibrium on a hub support: support deflection"
fi
for cmd in "modes" "campbell --omega-range 0:20:3" "sweep --omega-range 0:20:3" "simulate --model modal"; do
  # shellcheck disable=SC2086
  if expect_exit 2 "$cmd on a hub support" "$exe" $cmd "$src/cases/hub_support.yaml"; then
    grep -qF "hub.support" "$work/err" || fail "$cmd on a hub support: message lacks hub.support"
  fi
done

# 8d. stability: the rotor's modes in the non-rotating frame over speed. The example's four
# identical blades take multiblade coordinates (auto) and are stable; with blade 4's lag damper
# inoperative Floquet theory applies and the rotor is unstable near the crossings. The table,
# the JSON of docs/results.md, the CSV and the pictures. (The example's blades on 6 elements:
# the same modes to the plot's eye, a third of the time in the sanitized build.)
sed -e 's/elements: 20/elements: 6/' "$src/cases/ground_resonance.yaml" >"$work/gr.yaml"
if expect_exit 0 "stability --out" "$exe" stability "$work/gr.yaml" \
    --omega-range 10:30:5 --modes 4 --out "$work/st" --json "$work/st.json"; then
  grep -q "stable at every speed solved" "$work/out" || fail "stability: the table's verdict"
  python3 - "$work/st.json" <<'PY' || fail "stability: JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["method"] == "mbc" and j["modes_per_blade"] == 4 and j["omega"] == [10, 15, 20, 25, 30], j["omega"]
assert j["unstable"] == [] and j["stable"] == [True] * 5 and j["failed"] == [], j["unstable"]
labels = {m["label"] for m in j["modes"]}
assert {"L1 regressing", "L1 progressing", "support x", "support y"} <= labels, labels
for m in j["modes"]:
    assert set(m) == {"label", "frequency_hz", "damping_ratio", "real_part"} and len(m["real_part"]) == 5, m
assert j["completed"] and "provenance" in j and j["warnings"] == []
PY
  head -1 "$work/st/stability.csv" | grep -qx 'omega_rad_s,label,frequency_hz,damping_ratio,real_part_1_s' ||
    fail "stability: CSV header"
  grep -q 'id="frequency-support x"' "$work/st/stability.svg" && [ -s "$work/st/stability.png" ] ||
    fail "stability: picture"
fi
# The default range starts at rest, where the blades hang from their flap hinges: the next
# speeds' states continue from there onto the stable branch (the extrapolation alone landed
# on the inverted one, statically unstable: reported as unstable from 2.7 rad/s).
if expect_exit 0 "stability from rest" "$exe" stability "$work/gr.yaml" --modes 4; then
  grep -q "stable at every speed solved" "$work/out" || fail "stability from rest: $(tail -2 "$work/out")"
fi
sed -e 's/^  # blade_changes:/  blade_changes:/' -e 's/^  #   - { blade: 4/    - { blade: 4/' \
    "$work/gr.yaml" >"$work/gr_off.yaml"
if expect_exit 0 "stability, one damper off" "$exe" stability "$work/gr_off.yaml" \
    --omega-range 20:30:3 --modes 2 --json "$work/st_off.json" --quiet; then
  python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
assert j['method'] == 'floquet' and len(j['unstable']) == 1 and j['unstable'][0]['max_real_part'] > 0.1, j['unstable']
" "$work/st_off.json" || fail "stability, one damper off: JSON"
  # Floquet's speeds solved at once or in turn: the same modes
  if expect_exit 0 "stability --threads 1" "$exe" stability "$work/gr_off.yaml" \
      --omega-range 20:30:3 --modes 2 --threads 1 --json "$work/st_off1.json" --quiet; then
    python3 -c "
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a['modes'] == b['modes'] and a['unstable'] == b['unstable']
" "$work/st_off.json" "$work/st_off1.json" || fail "stability --threads 1: other modes than on every core"
  fi
fi
# Bad requests: exit 2 naming the option or key; a speed without a steady state fails alone
# (exit 1, the others kept in the JSON).
for args in "--method mbc:--method" "--omega-range 30:10:5:--omega-range" \
            "--omega-range 10:10:3:--omega-range" "--modes 300:--modes" "--threads 0:--threads"; do
  option=${args##*:}
  # shellcheck disable=SC2086
  if expect_exit 2 "stability ${args%:*}" "$exe" stability "$work/gr_off.yaml" ${args%:*} --json "$work/bad.json"; then
    grep -qF -- "$option" "$work/err" || fail "stability ${args%:*}: message lacks $option"
    [ ! -e "$work/bad.json" ] || fail "stability ${args%:*}: wrote a result"
  fi
done
sed -e 's/blades: 4/blades: 2/' "$work/gr.yaml" >"$work/gr_two.yaml"
if expect_exit 2 "stability --method mbc, two blades" "$exe" stability "$work/gr_two.yaml" --method mbc; then
  grep -qF "three blades" "$work/err" || fail "stability two blades: message"
fi
sed -e 's/gravity: \[0, 0, -9.81\]/gravity: [9.81, 0, 0]/' "$work/gr.yaml" >"$work/gr_g.yaml"
if expect_exit 2 "stability, gravity in the rotor plane" "$exe" stability "$work/gr_g.yaml"; then
  grep -qF "rotor.gravity" "$work/err" || fail "stability gravity: message lacks rotor.gravity"
fi
sed -e 's/EA: 1.0e9/EA: 1.4e7/g' "$work/gr.yaml" >"$work/gr_soft.yaml"
if expect_exit 1 "stability, a speed beyond small strains" "$exe" stability "$work/gr_soft.yaml" \
    --omega-range 5:25:3 --modes 2 --json "$work/st_soft.json" --quiet; then
  grep -q "stability at omega = 25 rad/s failed" "$work/err" || fail "stability soft: the failed speed said"
  python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
assert [f['omega'] for f in j['failed']] == [25] and j['stable'][2] is None and j['stable'][0] is True, j['failed']
assert all(m['frequency_hz'][2] is None for m in j['modes'])
" "$work/st_soft.json" || fail "stability soft: JSON"
fi

expect_exit 0 "check" "$exe" check "$src/cases/propeller_moment.yaml"
expect_exit 0 "demo" "$exe" demo --quiet

# 9. Choices by name only: CLI11 would read an enum's number (`--shape-functions 1` was
# translational).
expect_exit 2 "--shape-functions 1" "$exe" modes "$src/cases/propeller_moment.yaml" --shape-functions 1
expect_exit 2 "--from 0" "$exe" simulate "$src/cases/spin_up.yaml" --from 0
expect_exit 2 "--model 1" "$exe" simulate "$src/cases/spin_up.yaml" --model 1
expect_exit 0 "--shape-functions translational" "$exe" equilibrium \
    "$src/cases/propeller_moment.yaml" --shape-functions translational --quiet

# 10. --help is the manual: each command's help names every option, a number's unit or
# default, choices by name, nothing of the parser's (`ENUM:value in {complemented->0,...}`);
# `rotorbeam --help` holds every command's.
"$exe" --help >"$work/help_all" 2>&1 || fail "--help: exit status"
while read -r cmd options; do
  [ -z "$cmd" ] && continue
  if ! "$exe" "$cmd" --help >"$work/help" 2>&1; then fail "$cmd --help: exit status"; continue; fi
  pass
  python3 - "$work/help" "$work/help_all" "$cmd" $options <<'PY' || fail "$cmd --help"
import re, sys
text, full, cmd, options = open(sys.argv[1]).read(), open(sys.argv[2]).read(), sys.argv[3], sys.argv[4:]
for bad in ("->", "ENUM", "TEXT", "FLOAT", "INT", " in [", " in {"):
    assert bad not in text, f"{cmd} --help shows '{bad}':\n{text}"
# An option's line: its names, one space and its value (a metavariable: W, N, FILE,
# START:STOP:COUNT, a|b) if it takes one, CLI11's Needs: or Excludes:, then its description
# after the padding (on the next line when all that is too long).
lines, rows = {}, text.splitlines()
for i, line in enumerate(rows):
    m = re.match(r"^  (-\S+)(?: (\S+))?(?: (?:Needs|Excludes): -\S+(?: -\S+)*)?(?:\s{2,}(.*))?$",
                 line)
    if m:
        description = m.group(3) if m.group(3) is not None else rows[i + 1].strip()
        for name in m.group(1).split(","):
            lines[name] = (m.group(2), description)
for option in options:
    assert option in lines, f"{cmd} --help lacks {option}:\n{text}"
    value, description = lines[option]
    if value is None:
        continue  # a flag
    if value in ("W", "N", "T", "DT", "RHO", "START:STOP:COUNT"):  # a number
        assert re.search(r"\[[^\]]+\]|default", description), \
            f"{cmd} {option}: no unit or default: {description}"
    else:  # a file, a folder, a choice
        assert "default" in description, f"{cmd} {option}: no default: {description}"
    assert option in full, f"rotorbeam --help lacks {cmd} {option}"
assert f"rotorbeam {cmd}" in full, f"rotorbeam --help lacks the command {cmd}"
PY
done <<'EOF'
demo --out --quiet
check
equilibrium --omega --shape-functions --json --out --quiet --max-iterations
modes --omega --shape-functions --json --out --quiet --max-iterations --modes
campbell --omega --shape-functions --json --out --quiet --max-iterations --modes --omega-range --per-rev --overlay-shape-functions --reference
sweep --omega --shape-functions --json --out --quiet --max-iterations --pitch --omega-range --modes --overlay-shape-functions
simulate --omega --shape-functions --json --out --quiet --max-iterations --t-end --dt --from --rho-inf --substeps --model --modal-modes
import-bmodes --output
EOF
grep -q "complemented|translational" "$work/help_all" || fail "--help: the shape-function choices by name"

# 11. Plausibility warnings: on stderr and in the JSON's `warnings`, the analysis still run;
# none for the example cases.
python3 - "$exe" "$src" "$work" <<'PY' || fail "plausibility warnings"
import json, pathlib, subprocess, sys
exe, src, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
base = (src / "cases/twisted_blade.yaml").read_text()

def edit(text, old, new):
    assert old in text, old
    return text.replace(old, new)

def run(name, text, *args):
    case = work / f"{name}.yaml"
    case.write_text(text)
    out = work / f"{name}.json"
    p = subprocess.run([exe, "equilibrium", str(case), "--json", str(out), "--quiet", *args],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, (name, p.stderr)
    return p.stderr, json.loads(out.read_text())["warnings"]

cases = {
    "angle": (edit(base, "angle_deg: 6.0", "angle_deg: 400.0"), [],
              "root[1].angle_deg = 400 degrees is more than a full turn"),
    "mach": (base, ["--omega", "70"], "an rpm entered as rad/s?"),
    "torsion": (edit(base, "I10: 0.05, I20: 0.25, I02: 0.01", "I10: 0, I20: 0, I02: 0"), [],
                "no torsional inertia"),
    "jump": (edit(base, "s: 5.0, I00: 10.0, I10: 0.05, I20: 0.25, I02: 0.01, EA: 4.0e8",
                  "s: 5.0, I00: 10.0, I10: 0.05, I20: 0.25, I02: 0.01, EA: 1.0e12"), [],
             "blade.sections[1].EA = 1e+12 and blade.sections[0].EA = 4e+08 differ"),
}
for name, (text, args, message) in cases.items():
    stderr, warnings = run(name, text, *args)
    assert "rotorbeam: warning: " in stderr and message in stderr, (name, stderr)
    assert any(message in w for w in warnings), (name, warnings)
for case in sorted((src / "cases").glob("*.yaml")):
    out = work / "example.json"
    p = subprocess.run([exe, "equilibrium", str(case), "--json", str(out), "--quiet"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0 and "warning" not in p.stderr, (case, p.stderr)
    assert json.loads(out.read_text())["warnings"] == [], case
PY

echo "cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
