#!/usr/bin/env bash
# `rotorbeam import-bmodes` as users drive it: every malformed or unmappable file of
# bmodes_bad_input/ exits 2 with a message naming the file, the line and the field, and
# leaves no output file (nor a temporary one); a good import exits 0 and writes a case that
# `rotorbeam check` accepts, by default next to the .bmi file with the extension .yaml.
set -u
exe=$1
dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
passed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }

# 1. Bad input: exit 2, file/line/field in the message, nothing written.
while IFS=$'\t' read -r file text named; do
  case "$file" in ''|\#*) continue ;; esac
  out="$work/out.yaml"
  "$exe" import-bmodes "$dir/bmodes_bad_input/$file" -o "$out" >"$work/stdout" 2>"$work/err"
  code=$?
  if [ "$code" -ne 2 ]; then fail "$file: exit $code, expected 2 ($(head -c 300 "$work/err"))"; continue; fi
  grep -qF -- "$text" "$work/err" || fail "$file: message lacks '$text': $(cat "$work/err")"
  grep -qF -- "$named" "$work/err" || fail "$file: message does not name $named: $(cat "$work/err")"
  [ -e "$out" ] && fail "$file: wrote $out"
  ls "$work" | grep -q '\.tmp\.' && fail "$file: left a temporary file"
  pass
done <"$dir/bmodes_bad_input/expectations.txt"

# 2. Test02's tip inertia is not a rigid body's (ixx 10 > iyy 1.75 + izz 2.5): exit 2.
"$exe" import-bmodes "$dir/bmodes_certtest/Test02_blade_with_tip_mass.bmi" -o "$work/t02.yaml" \
  >/dev/null 2>"$work/err"
code=$?
if [ "$code" -eq 2 ] && grep -qF "Test02_blade_with_tip_mass.bmi:22: ixx_tip: the tip-mass inertia is not physical" "$work/err" \
   && [ ! -e "$work/t02.yaml" ]; then pass; else fail "Test02: exit $code: $(cat "$work/err")"; fi

# 3. Usage: no file, unknown option.
"$exe" import-bmodes >/dev/null 2>&1; [ $? -eq 2 ] && pass || fail "no MAIN.bmi: not exit 2"
"$exe" import-bmodes "$dir/bmodes_bad_input/good.bmi" --frobnicate >/dev/null 2>&1
[ $? -eq 2 ] && pass || fail "unknown option: not exit 2"

# 4. Good imports: exit 0, a case `check` accepts; the default output name.
for bmi in "$dir/bmodes_certtest/Test01_nonunif_blade.bmi" "$dir/bmodes_bad_input/good.bmi"; do
  name=$(basename "$bmi" .bmi)
  if "$exe" import-bmodes "$bmi" -o "$work/$name.yaml" >"$work/stdout" 2>"$work/err"; then
    if "$exe" check "$work/$name.yaml" >"$work/check" 2>&1; then pass; else fail "$name: check: $(cat "$work/check")"; fi
    grep -q "rot_rpm 60 rpm" "$work/$name.yaml" || fail "$name: no provenance comment for omega"
  else
    fail "$name: import exit $?: $(cat "$work/err")"
  fi
done
cp "$dir/bmodes_bad_input/good.bmi" "$dir/bmodes_bad_input/good.dat" "$work/"
if "$exe" import-bmodes "$work/good.bmi" >/dev/null 2>"$work/err" && [ -s "$work/good.yaml" ]; then
  pass
else
  fail "default output: $work/good.yaml not written: $(cat "$work/err")"
fi

echo "bmodes_cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
