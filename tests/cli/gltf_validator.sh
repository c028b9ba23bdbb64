#!/usr/bin/env bash
# `morph run … --gltf` checked by the tool others use: the Khronos glTF
# Validator (npm package gltf-validator, installed into BUILD/npm by
# `scripts/dev.sh test`). Any error fails; warnings are reported. Without node
# or the validator this test skips (exit 77) — but under CI=true (or
# MORPH_REQUIRE_NPM=1) it fails instead.
#   gltf_validator.sh MORPH NPM_DIR
set -u
morph=$1
npm_dir=$2
here=$(cd "$(dirname "$0")" && pwd)

. "$here/missing_tool.sh"
command -v node >/dev/null 2>&1 || missing "node is not installed"
[ -f "$npm_dir/node_modules/gltf-validator/package.json" ] ||
  missing "the glTF validator is not in $npm_dir (scripts/dev.sh test installs it: npm install --prefix $npm_dir gltf-validator)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1"; fi; }
validate() { node "$here/gltf_validate.js" "$npm_dir/node_modules" "$@"; }

# A rod of 8 sides and 9 rings along z, capped, twisted by 90° (non-rigid).
rod() {
  awk -v twist="$1" 'BEGIN {
    pi = 3.14159265358979; sides = 8; rings = 9; len = 4
    for (r = 0; r < rings; r++) {
      z = len * r / (rings - 1); a0 = twist * pi / 180 * z / len
      for (s = 0; s < sides; s++) { a = a0 + 2 * pi * s / sides; printf "v %.9g %.9g %.9g\n", 0.5 * cos(a), 0.5 * sin(a), z }
    }
    for (r = 0; r < rings - 1; r++) for (s = 0; s < sides; s++) {
      i = r * sides + s + 1; j = r * sides + (s + 1) % sides + 1
      printf "f %d %d %d %d\n", i, j, j + sides, i + sides
    }
    printf "f"; for (s = sides; s >= 1; s--) printf " %d", s; printf "\n"
    printf "f"; for (s = 1; s <= sides; s++) printf " %d", (rings - 1) * sides + s; printf "\n"
  }'
}
rod 0 > rod.obj
rod 90 > rod_twisted.obj
# One triangle turned by 60° about z.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > tri.obj
printf 'v 0 0 0\nv 0.5 0.866025404 0\nv -0.866025404 0.5 0\nf 1 2 3\n' > tri_turned.obj
# A 260 × 260 grid (67600 vertices: 32-bit indices) turned by 90° about z.
awk 'BEGIN { n = 260
  for (y = 0; y < n; y++) for (x = 0; x < n; x++) printf "v %.9g %.9g 0\n", x / (n - 1), y / (n - 1)
  for (y = 0; y < n - 1; y++) for (x = 0; x < n - 1; x++) { i = y * n + x + 1; printf "f %d %d %d %d\n", i, i + 1, i + n + 1, i + n }
}' > grid.obj
awk '/^v /{print "v", -$3, $2, $4; next} {print}' grid.obj > grid_turned.obj

check "run --gltf writes a GLB" '"$morph" run rod.obj rod_twisted.obj -o out -n 3 --gltf rod.glb >stdout 2>stderr && [ -s rod.glb ]'
check "the summary names the file" '[ "$(wc -l < stdout)" -eq 2 ] && grep -q "rod.glb with [0-9]* morph targets" stdout'
check "report.json has the glTF section" 'grep -q "\"gltf\":" out/report.json && grep -q "\"targets\":" out/report.json'
check "a .gltf with the plan attributes and a finer tolerance" \
  '"$morph" run rod.obj rod_twisted.obj -o out2 -n 3 --method uniform --gltf rod.gltf --gltf-plan --gltf-tolerance 1e-4 -q && grep -q _MORPH_AXIS rod.gltf'
check "the paper method" '"$morph" run rod.obj rod_twisted.obj -o out3 -n 3 --method paper --gltf rod_paper.glb -q'
check "the axis method" '"$morph" run rod.obj rod_twisted.obj -o out4 -n 3 --method axis --gltf rod_axis.glb -q'
check "the linear method: one target" \
  '"$morph" run rod.obj rod_twisted.obj -o out5 -n 3 --method linear --gltf rod_linear.glb | grep -q "with 1 morph target "'
check "one triangle" '"$morph" run tri.obj tri_turned.obj -o out6 -n 3 --gltf tri.glb -q'
check "67600 vertices (32-bit indices)" \
  '"$morph" run grid.obj grid_turned.obj -o out7 -n 2 --planes 3 --gltf grid.glb --gltf-tolerance 1e-2 -q'
check "--gltf-quantize (KHR_mesh_quantization)" '"$morph" run rod.obj rod_twisted.obj --gltf rod_q.glb --gltf-quantize -q'
check "--gltf-quantize, 67600 vertices" \
  '"$morph" run grid.obj grid_turned.obj -n 2 --planes 3 --gltf grid_q.glb --gltf-tolerance 1e-2 --gltf-quantize -q'
check "quantised files are smaller (rod, grid)" \
  '[ "$(stat -c %s rod_q.glb)" -lt "$(stat -c %s rod.glb)" ] && [ "$(stat -c %s grid_q.glb)" -lt "$(stat -c %s grid.glb)" ]'
echo "sizes: rod.glb $(stat -c %s rod.glb), rod_q.glb $(stat -c %s rod_q.glb), grid.glb $(stat -c %s grid.glb), grid_q.glb $(stat -c %s grid_q.glb) bytes"
check "the arap method (its own frames baked)" '"$morph" run rod.obj rod_twisted.obj --method arap --gltf rod_arap.glb -q'
# glTF in -> glTF out: gltf_asset_make.py's textured asset with nodes, as a
# GLB (keyed) and as a .gltf (arap); the input itself is valid too.
python3 "$here/gltf_asset_make.py" asset.gltf
check "glTF in, glTF out (keyed)" '"$morph" run asset.gltf --target bend --gltf asset_out.glb -q'
check "glTF in, glTF out (arap, .gltf)" '"$morph" run asset.gltf --target bend --method arap --gltf asset_arap.gltf -q'
# A rig: a tube whose top turns ("twist") and bottom widens ("lift").
bash "$here/rig_tube.sh"
printf 'twist,lift\n0,0\n1,0\n0.3,0.9\n' > w.csv
check "rig --gltf (keyed)" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv --gltf rig.glb -q'
check "rig --gltf (uniform, .gltf)" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv --method uniform --gltf rig.gltf -q'
check "the engine reads its own export back" '"$morph" run rod.glb --target 0 -o back -n 2 -q'
check "a bad --gltf path fails naming it, leaving nothing" \
  '! "$morph" run rod.obj rod_twisted.obj -o out8 --gltf nodir/x.glb 2>err && grep -q "nodir/x.glb" err && [ "$(wc -l < err)" -eq 1 ] && [ ! -e out8 ]'
check "a bad --gltf extension fails before any work" \
  '! "$morph" run rod.obj rod_twisted.obj -o out9 --gltf x.obj 2>err && grep -q "x.obj" err && [ ! -e out9 ]'

files="rod.glb rod.gltf rod_paper.glb rod_axis.glb rod_linear.glb tri.glb grid.glb rod_arap.glb asset.gltf asset_out.glb asset_arap.gltf rig.glb rig.gltf rod_q.glb grid_q.glb"
echo "--- glTF Validator"
validate $files > validator.txt 2>&1
status=$?
cat validator.txt
check "the validator reports no errors and no warnings" \
  '[ $status -eq 0 ] && [ "$(grep -c ": 0 errors, 0 warnings," validator.txt)" -eq 15 ]'
# The shared robot (skipped when absent) is not clean itself (752 errors:
# skin weights that do not sum to 1; 4 warnings: skinned meshes below the
# root): its export must have exactly the input's issues, nothing new.
robot=${MORPH_SHARED_DATA:-$here/../../../shared/data}/robot-expressive/RobotExpressive.glb
if [ -f "$robot" ]; then
  check "the robot: glTF in, glTF out" '"$morph" run "$robot" --target Surprised --gltf robot.glb -q'
  check "the robot with arap" '"$morph" run "$robot" --target Angry --method arap --gltf robot_arap.glb -q'
  for f in robot.glb robot_arap.glb; do
    node "$here/gltf_validate.js" "$npm_dir/node_modules" --issues "$robot" > robot_in.txt 2>&1
    node "$here/gltf_validate.js" "$npm_dir/node_modules" --issues "$f" > robot_out.txt 2>&1
    check "$f: the validator's issues are exactly the input's ($(wc -l < robot_in.txt) of them)" \
      '[ -s robot_in.txt ] && cmp -s robot_in.txt robot_out.txt'
    diff robot_in.txt robot_out.txt | head -5
  done
else
  echo "SKIP the robot: $robot is absent"
fi
# The shared ICT face as a rig (57 targets, 26,719 vertices; skipped when absent).
ict=${MORPH_SHARED_DATA:-$here/../../../shared/data}/ict-facekit
if [ -f "$ict/generic_neutral_mesh.obj" ]; then
  targets=()
  for f in "$ict"/*.obj; do [ "$(basename "$f")" = generic_neutral_mesh.obj ] || targets+=("$f"); done
  { basename -a "${targets[@]}" | sed 's/\.obj$//' | paste -sd,; basename -a "${targets[@]}" | sed 's/.*/0.5/' | paste -sd,; } > ict.csv
  check "the ICT rig: rig --gltf" '"$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights ict.csv --method uniform --gltf ict.glb -q'
  validate ict.glb > ict.txt 2>&1
  check "the ICT rig: 0 errors, 0 warnings" 'grep -q "ict.glb: 0 errors, 0 warnings," ict.txt'
  tail -1 ict.txt
else
  echo "SKIP the ICT rig: $ict is absent"
fi
# The validator really checks: a broken copy (a count past its bufferView) is an error.
sed '0,/"count": /s/"count": \([0-9]*\)/"count": 1\1/' rod.gltf > broken.gltf
check "the validator catches a broken file" '! validate broken.gltf > broken.txt 2>&1 && grep -q "error" broken.txt'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
