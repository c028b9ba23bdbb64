#!/usr/bin/env bash
# glTF in -> glTF out (morph/gltf_asset.h): `morph run ASSET --target T --gltf
# OUT` writes ASSET with the morph added. On gltf_asset_make.py's asset (two
# nodes under a root, a textured two-primitive mesh with normals, texcoords,
# colours, two targets and its own animation) and on the shared robot glTF
# (skipped with a message when absent: 14 meshes, 74 nodes, 2 skins, 14
# animations): gltf_asset_check.py finds everything kept and the morph added
# (and fails on the input against itself); the baked targets read back by the
# engine are its frames; every method bakes (arap, keyed, paper, linear);
# --duration and --fps set the clip; bad input and usage errors are one line.
#   gltf_asset.sh MORPH
set -u
morph=$1
here=$(cd "$(dirname "$0")" && pwd)
data=${MORPH_SHARED_DATA:-$here/../../../shared/data}
. "$here/lib.sh"  # the work folder, check, finish
asset_check() { python3 "$here/gltf_asset_check.py" "$@"; }
# The largest distance between corresponding vertices of two OBJ files.
distance() {
  paste -d" " <(grep "^v " "$1") <(grep "^v " "$2") |
    awk '{ d = ($2 - $6) ^ 2 + ($3 - $7) ^ 2 + ($4 - $8) ^ 2; if (d > m) m = d } END { printf "%.9g\n", sqrt(m) }'
}
# Within float rounding of coordinates up to 10: the base and a delta, each a
# float, summed in float (a few ulps of 10, 2^-20 ≈ 9.5e-7).
close() { awk -v d="$(distance "$1" "$2")" 'BEGIN { exit !(d <= 1e-6) }'; }

python3 "$here/gltf_asset_make.py" asset.gltf || { echo "FAIL gltf_asset_make.py"; exit 1; }
check "run --gltf from a glTF input" '"$morph" run asset.gltf --target bend --gltf out.glb -o frames -n 3 >run.txt 2>&1'
cat run.txt
asset_check asset.gltf out.glb > check.txt
status=$?
cat check.txt
check "gltf_asset_check.py: the asset kept, the morph added" '[ $status -eq 0 ]'
check "control: the input against itself fails the check" '! asset_check asset.gltf asset.gltf >/dev/null 2>&1'
check "report.json names the asset" 'grep -q "\"asset\": \"asset.gltf with the morph added\"" frames/report.json'
# The baked target at t = 0.5, read back as a pair (linear: its own shape at
# t = 1), is the engine's t = 0.5 frame; the old target "bend" is unchanged.
check "read back: baked t=0.5 = the engine's frame" \
  '"$morph" run out.glb --target "morph t=0.5" --method linear -o back -n 2 -q && close back/frame_0001.obj frames/frame_0001.obj'
check "read back: the old target is the same shape" \
  '"$morph" run out.glb --target bend --method linear -o back2 -n 2 -q && close back2/frame_0001.obj frames/frame_0002.obj'
check "control: t=0.5 is not the t = 1 frame" '! close back/frame_0001.obj frames/frame_0002.obj'
check "a .gltf output, --method arap" '"$morph" run asset.gltf --target bend --method arap --gltf arap.gltf -q && asset_check asset.gltf arap.gltf >/dev/null'
# arap's first baked target (t = 1/K) is its own frame at 1/K, not its
# midpoint plan's arcs.
k=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["meshes"][0]["extras"]["morph"]["targets"])' arap.gltf)
first=$(python3 -c 'import sys; print("morph t=%g" % (1 / int(sys.argv[1])))' "$k")
echo "arap: $k targets, the first \"$first\""
check "arap bakes its own frames" \
  '"$morph" run asset.gltf --target bend --method arap -o arap_frames -n $((k + 1)) -q && "$morph" run arap.gltf --target "$first" --method linear -o arap_back -n 2 -q && close arap_back/frame_0001.obj arap_frames/frame_0001.obj'
check "control: not the midpoint arcs" \
  '"$morph" run asset.gltf --target bend --method midpoint -o mid_frames -n $((k + 1)) -q && ! close arap_back/frame_0001.obj mid_frames/frame_0001.obj'
for m in paper linear uniform; do
  check "--method $m bakes into the asset" '"$morph" run asset.gltf --target bend --method '$m' --gltf '$m'.glb -q && asset_check asset.gltf '$m'.glb >/dev/null'
done
check "--duration 5: a 5 s clip" '"$morph" run asset.gltf --target bend --gltf d5.glb --duration 5 -q && asset_check asset.gltf d5.glb | grep -qx "duration 5"'
check "--fps 30 -n 61: a 2 s clip" '"$morph" run asset.gltf --target bend --gltf f30.glb --fps 30 -n 61 -q && asset_check asset.gltf f30.glb | grep -qx "duration 2"'
# An external image (its name with a blank: "%20" in the URI) stays the same
# file when the output is written into another folder: its URI is made
# relative to the output's folder.
mkdir -p ext/tex out/sub
python3 - asset.gltf ext/asset.gltf ext/tex <<'PY'
import base64, json, sys
asset = json.load(open(sys.argv[1]))
uri = asset["images"][0]["uri"]
open(sys.argv[3] + "/checker image.png", "wb").write(base64.b64decode(uri.split(",", 1)[1]))
asset["images"][0]["uri"] = "tex/checker%20image.png"
json.dump(asset, open(sys.argv[2], "w"))
PY
"$morph" run ext/asset.gltf --target bend --gltf out/sub/moved.gltf -q 2>err.txt
moved_uri=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["images"][0]["uri"])' out/sub/moved.gltf 2>/dev/null)
check "an external image's URI relative to the output's folder ($moved_uri)" \
  '[ "$moved_uri" = "../../ext/tex/checker%20image.png" ] && [ -f "out/sub/../../ext/tex/checker image.png" ]'
"$morph" run ext/asset.gltf --target bend --gltf ext/beside.gltf -q 2>err.txt
check "written beside the input: the URI as it was" \
  '[ "$(python3 -c "import json; print(json.load(open(\"ext/beside.gltf\"))[\"images\"][0][\"uri\"])")" = "tex/checker%20image.png" ]'
check "an OBJ pair still gives a minimal asset" \
  '"$morph" run frames/frame_0000.obj frames/frame_0002.obj --method arap --gltf minimal.glb -q && [ "$(grep -c "\"nodes\"" <(strings minimal.glb))" -ge 1 ]'

usage_error "--gltf-plan into an asset" "--gltf-plan writes a minimal asset" \
  "$morph" run asset.gltf --target bend --gltf bad.glb --gltf-plan
usage_error "--gltf-quantize into an asset" "--gltf-quantize writes a minimal asset" \
  "$morph" run asset.gltf --target bend --gltf bad.glb --gltf-quantize
usage_error "--gltf-plan with arap" "--gltf-plan stores a plan's records" \
  "$morph" run frames/frame_0000.obj frames/frame_0002.obj --method arap --gltf bad.glb --gltf-plan
usage_error "--duration and --fps" "give --duration or --fps, not both" \
  "$morph" run asset.gltf --target bend --gltf bad.glb --duration 1 --fps 30
usage_error "--duration without --gltf" "give --gltf FILE too" "$morph" run asset.gltf --target bend -o bad --duration 1
usage_error "--fps -1" "--fps must be a positive number" "$morph" run asset.gltf --target bend --gltf bad.glb --fps -1
# Bad input: the morphed mesh shown by no node (one line, exit 1, nothing written).
sed 's/"mesh": 0/"mesh": 1/' asset.gltf > hidden.gltf
"$morph" run hidden.gltf --target bend --gltf bad.glb -q >out.txt 2>err.txt
rc=$?
check "a morphed mesh shown by no node: one line, exit 1, no file" \
  '[ $rc -eq 1 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "hidden.gltf: mesh 0 (the morphed one) is shown by no node" err.txt && [ ! -e bad.glb ]'
cat err.txt
cp asset.gltf same.gltf
"$morph" run same.gltf --target bend --gltf same.gltf -q >out.txt 2>err.txt
rc=$?
check "the output may not replace the input" '[ $rc -ne 0 ] && cmp -s asset.gltf same.gltf && [ "$(wc -l < err.txt)" -eq 1 ]'

robot=$data/robot-expressive/RobotExpressive.glb
if [ -f "$robot" ]; then
  check "the robot: run --gltf" '"$morph" run "$robot" --target Surprised --gltf robot.glb -o robot_frames -n 3 -q'
  asset_check "$robot" robot.glb > robot_check.txt
  status=$?
  cat robot_check.txt
  check "the robot keeps its nodes, materials, skins and animations" '[ $status -eq 0 ]'
  check "the robot: baked t=0.5 = the engine's frame" \
    '"$morph" run robot.glb --target "morph t=0.5" --method linear -o robot_back -n 2 -q && close robot_back/frame_0001.obj robot_frames/frame_0001.obj'
  check "the robot, --method arap" '"$morph" run "$robot" --target Angry --method arap --gltf robot_arap.glb -q && asset_check "$robot" robot_arap.glb >/dev/null'
else
  echo "SKIP the robot: $robot is absent"
fi
finish
