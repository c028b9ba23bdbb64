#!/usr/bin/env bash
# A good run writes N frames and a report with the documented fields; the demo
# runs from nothing and prints its table.
set -u
morph=$1
sliver="$(cd "$(dirname "$0")/../bad_input" && pwd)/obj_arap_sliver.obj"  # before the cd into the work folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1"; fi; }

cat > a.obj <<'OBJ'
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
OBJ
# The same cube turned by 90° about z: (x, y) → (−y, x).
awk '/^v /{print "v", -$3, $2, $4; next} {print}' a.obj > b.obj

check "run exits 0" '"$morph" run a.obj b.obj -o out -n 5 --planes 3 --method uniform >stdout 2>stderr'
check "five frames" '[ "$(ls out | grep -c "^frame_000[0-4].obj$")" -eq 5 ]'
check "nothing else but the report" '[ "$(ls -A out | wc -l)" -eq 6 ] && [ -f out/report.json ]'
check "frame 0 is the input" 'diff <(grep "^v " out/frame_0000.obj) <(awk "/^v /{printf \"v %.9g %.9g %.9g\\n\", \$2, \$3, \$4}" a.obj)'
check "frame 4 is the target" 'diff <(grep "^v " out/frame_0004.obj) <(awk "/^v /{printf \"v %.9g %.9g %.9g\\n\", \$2, \$3, \$4}" b.obj)'
check "report names the plane XOY" 'grep -q "\"chosen_plane\": \"XOY\"" out/report.json'
check "report has per-frame volumes" '[ "$(grep -c "\"linear\":" out/report.json)" -ge 5 ]'
check "one-line summary" '[ "$(wc -l < stdout)" -eq 2 ] && grep -q "plane XOY" stdout'
check "rerun replaces" '"$morph" run a.obj b.obj -o out -n 5 --method paper -q && grep -q "\"method\": \"paper\"" out/report.json'
check "demo runs" '"$morph" demo -o demo >demo.txt 2>&1 && grep -q "^rod " demo.txt && grep -q "^cube " demo.txt && grep -q "^tongue " demo.txt && grep -q "^tilted " demo.txt && grep -q "^limb " demo.txt && [ -f demo/limb/keyed/frame_0029.obj ]'
check "demo frames" '[ -f demo/tongue/uniform/frame_0029.obj ] && [ -f demo/cube/linear/report.json ] && [ -f demo/tilted/axis/report.json ]'
check "run --method axis" '"$morph" run a.obj b.obj -o axis -n 3 --method axis -q && grep -q "\"method\": \"axis\"" axis/report.json'
check "run --method midpoint" '"$morph" run a.obj b.obj -o mid -n 3 --method midpoint -q && grep -q "\"method\": \"midpoint\"" mid/report.json && grep -q "\"residual_max\"" mid/report.json'
check "run --method arap" '"$morph" run a.obj b.obj -o arap -n 3 --method arap -q && grep -q "\"method\": \"arap\"" arap/report.json && grep -q "\"arap_solve_per_frame_mean\"" arap/report.json && grep -q "\"midpoint_arcs_per_frame_mean\"" arap/report.json'
# At t = 0.5 both follow the quarter turn: vertex (-1, -1, -1) is at (0, -sqrt 2, -1).
for m in mid arap; do
  check "$m: half turn of vertex 1" 'awk "/^v /{d = (\$2)^2 + (\$3 + sqrt(2))^2 + (\$4 + 1)^2; exit !(d < 1e-10)}" $m/frame_0001.obj'
  check "$m: frame 2 is the target" 'diff <(grep "^v " $m/frame_0002.obj) <(awk "/^v /{printf \"v %.9g %.9g %.9g\\n\", \$2, \$3, \$4}" b.obj)'
done
check "help lists options" '"$morph" run --help | grep -q -- "--planes"'
# The default method (keyed) solves ARAP: a pair it cannot solve gets arap's
# one line, exit 1, and no output folder.
"$morph" run "$sliver" "$sliver" -o sliver_out >out.txt 2>err.txt
rc=$?
check "default method on an unsolvable pair: one line, nothing written" '[ $rc -eq 1 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "obj_arap_sliver.obj: ARAP preprocessing (--method keyed, midpoint, arap): the system matrix is not positive definite" err.txt && [ ! -e sliver_out ] && [ ! -s out.txt ]'
check "--segments out of range is a usage error" '"$morph" run a.obj b.obj -o seg -n 3 --segments 17 2>err.txt; [ $? -eq 2 ] && grep -q "segments: must be a whole number from 1 to 16 (got .17.)" err.txt && [ ! -e seg ]'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
