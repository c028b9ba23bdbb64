#!/usr/bin/env bash
# `morph rig`: frames from a weights CSV, all-zero weights give the neutral
# mesh and a single weight of 1 its target (within float rounding of the
# 6-decimal inputs; bit-exactness is tested in tests/rig_test.cpp); bad input
# gets one line naming the file (and line), a non-zero exit and no output;
# --device gpu writes the CPU's frames within tolerance (skipped without a
# Vulkan device unless MORPH_REQUIRE_GPU is set).
set -u
morph=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1"; fi; }
verts() { grep "^v " "$1"; }
# Same vertices as a 6-decimal input file: each coordinate within float's
# rounding of the input (|d| <= 2^-24 (1 + |x|)); frames print 9 digits.
same() { paste -d" " <(verts "$1") <(verts "$2") | awk '{ for (c = 2; c <= 4; c++) { d = $c - $(c + 4); if (d < 0) d = -d; m = ($c < 0 ? -$c : $c); if (d > 5.97e-8 * (1 + m)) bad = 1 } } END { exit bad || NR == 0 }'; }

# A tube of 8 × 6 quads; "twist" turns its top, "lift" moves its bottom (rig_tube.sh).
bash "$here/rig_tube.sh"
printf 'twist,lift\n0,0\n1,0\n0,1\n0.5,0.25\n' > w.csv

check "cpu run" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o cpu --method uniform -q'
check "4 frames and a report" '[ -f cpu/frame_0003.obj ] && [ ! -e cpu/frame_0004.obj ] && [ -f cpu/report.json ]'
check "zero weights: the neutral mesh" 'same cpu/frame_0000.obj neutral.obj'
check "twist = 1: the twist target" 'same cpu/frame_0001.obj shapes/twist.obj'
check "lift = 1: the lift target" 'same cpu/frame_0002.obj shapes/lift.obj'
check "and not the other" '! same cpu/frame_0001.obj shapes/lift.obj && ! same cpu/frame_0002.obj neutral.obj'
check "report counts moved vertices" 'grep -q "\"moved_vertices\": 24" cpu/report.json && grep -q "\"moved_vertices\": 16" cpu/report.json'
check "mixed frame moves both parts" '! cmp -s <(verts cpu/frame_0003.obj) <(verts neutral.obj)'

one_line_no_output() {  # name, expected substring, command…
  local name=$1 want=$2; shift 2
  "$@" -o bad >out.txt 2>err.txt
  local rc=$?
  check "$name" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -qF -- "$want" err.txt && [ ! -e bad ] && [ ! -s out.txt ]'
  [ "$(wc -l < err.txt)" -eq 1 ] || cat err.txt
}
printf 'twist,smile\n0,0\n' > unknown.csv
one_line_no_output "unknown target in csv" "unknown.csv:1: 'smile' is not a target" \
  "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights unknown.csv
printf 'twist,lift\n0,0\n0.5\n' > short.csv
one_line_no_output "short row" "short.csv:3: 1 fields, the header has 2" \
  "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights short.csv
printf 'twist\n2\n' > range.csv
one_line_no_output "weight out of range" "range.csv:2: column 1: weight 2 is outside [0, 1]" \
  "$morph" rig neutral.obj shapes/twist.obj --weights range.csv
one_line_no_output "missing csv" "nope.csv: cannot open" "$morph" rig neutral.obj shapes/twist.obj --weights nope.csv
head -n 40 shapes/twist.obj > shapes/broken.obj
printf 'broken\n0\n' > broken.csv
one_line_no_output "target with other vertices" "shapes/broken.obj: " \
  "$morph" rig neutral.obj shapes/broken.obj --weights broken.csv
one_line_no_output "same stem twice" "target name 'twist' is also shapes/twist.obj's" \
  "$morph" rig neutral.obj shapes/twist.obj shapes/../shapes/twist.obj --weights w.csv
one_line_no_output "bad method" "--method: must be keyed, paper, uniform, linear or axis" \
  "$morph" rig neutral.obj shapes/twist.obj --weights w.csv --method curvy
one_line_no_output "midpoint is not a rig method" "--method: must be keyed" \
  "$morph" rig neutral.obj shapes/twist.obj --weights w.csv --method midpoint
one_line_no_output "bad segments" "--segments: must be a whole number from 1 to 16 (got '17')" \
  "$morph" rig neutral.obj shapes/twist.obj --weights w.csv --segments 17

# keyed, the default: its endpoints are the targets; ARAP moves more of the
# tube than the target does (the bottom rings bend on the way), so the report
# counts more than the 24 vertices twist moves.
check "keyed is the default" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o keyed -q && grep -q "\"method\": \"keyed\"" keyed/report.json && grep -q "\"segments\": 2" keyed/report.json'
check "keyed endpoints" 'same keyed/frame_0000.obj neutral.obj && same keyed/frame_0001.obj shapes/twist.obj && same keyed/frame_0002.obj shapes/lift.obj'
check "keyed stores what ARAP moves" '[ "$(grep -o "\"moved_vertices\": [0-9]*" keyed/report.json | head -1 | grep -o "[0-9]*$")" -gt 24 ]'
check "keyed --segments 3" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o keyed3 --segments 3 -q && grep -q "\"segments\": 3" keyed3/report.json && same keyed3/frame_0001.obj shapes/twist.obj && ! cmp -s <(verts keyed3/frame_0003.obj) <(verts keyed/frame_0003.obj)'

for method in paper linear axis; do
  check "method $method" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o m_$method --method $method -q && same m_$method/frame_0001.obj shapes/twist.obj'
done

if "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o gpu --method uniform --device gpu -q 2>err.txt; then
  check "gpu endpoints bit-exact" 'cmp -s <(verts gpu/frame_0000.obj) <(verts cpu/frame_0000.obj) && cmp -s <(verts gpu/frame_0001.obj) <(verts cpu/frame_0001.obj) && cmp -s <(verts gpu/frame_0002.obj) <(verts cpu/frame_0002.obj)'
  check "gpu mixed frame within tolerance" 'paste -d" " <(verts cpu/frame_0003.obj) <(verts gpu/frame_0003.obj) | awk "{ for (c = 2; c <= 4; c++) { d = \$c - \$(c + 4); if (d < 0) d = -d; m = (\$c < 0 ? -\$c : \$c); if (d > 1e-5 * (1 + m)) bad = 1 } } END { exit bad }"'
  check "report names the gpu" 'grep -q "\"device\": \"gpu: " gpu/report.json'
  check "keyed gpu run" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o kgpu --device gpu -q'
  check "keyed gpu endpoints bit-exact" 'for f in 0 1 2; do cmp -s <(verts kgpu/frame_000$f.obj) <(verts keyed/frame_000$f.obj) || exit 1; done'
  check "keyed gpu mixed frame within tolerance" 'paste -d" " <(verts keyed/frame_0003.obj) <(verts kgpu/frame_0003.obj) | awk "{ for (c = 2; c <= 4; c++) { d = \$c - \$(c + 4); if (d < 0) d = -d; m = (\$c < 0 ? -\$c : \$c); if (d > 1e-5 * (1 + m)) bad = 1 } } END { exit bad }"'
  # --device auto: the GPU when it works; a device lost after two frames, or
  # no driver at all, gives one line and the CPU's frames, bit for bit.
  "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o auto --device auto -q 2>err.txt
  check "auto: on the gpu when it works" '[ ! -s err.txt ] && grep -q "\"device\": \"gpu: " auto/report.json'
  MORPH_VK_FAULT=device-lost:2 "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o lost \
    --device auto -q 2>err.txt
  check "auto: device lost, one line, the CPU's frames" \
    '[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "device auto: .*DEVICE_LOST.*evaluating on the CPU" err.txt && grep -q "\"device\": \"cpu\"" lost/report.json && for f in 0 1 2 3; do cmp -s keyed/frame_000$f.obj lost/frame_000$f.obj || exit 1; done'
  VK_DRIVER_FILES=/nonexistent.json "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv \
    -o nodriver --device auto -q 2>err.txt
  check "auto: no driver, one line, the CPU" \
    '[ $? -eq 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "evaluating on the CPU" err.txt && [ -e nodriver/frame_0003.obj ]'
  MORPH_VK_FAULT=device-lost:2 "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o lostgpu \
    --device gpu -q 2>err.txt
  check "gpu: device lost fails the run, nothing written" '[ $? -eq 1 ] && [ ! -e lostgpu ] && grep -q DEVICE_LOST err.txt'
elif grep -q "no Vulkan device" err.txt && [ -z "${MORPH_REQUIRE_GPU:-}" ]; then
  echo "gpu part skipped: $(cat err.txt)"
else
  fail=$((fail + 1)); echo "FAIL gpu run: $(cat err.txt)"
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
