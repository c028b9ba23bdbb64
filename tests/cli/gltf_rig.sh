#!/usr/bin/env bash
# Rigs to glTF (morph/gltf_rig.h): `morph rig … --gltf OUT` bakes every
# target's arcs as in-between targets and the weights CSV as the animation.
# On a small generated rig (a tube: "twist" turns its top, "lift" moves its
# bottom; uniform and keyed) and the shared ICT face (57 targets; skipped with
# a message when absent): gltf_rig_check.py finds what a viewer blends at
# every keyframe within the chord bound of the rig's frames (and fails on
# the frames in another order); `morph rig OUT --weights same.csv` and `morph
# rig OUT` (its own animation) give the same frames within the bound below;
# the CSV's time column gives the keyframes' times; bad usage is one line.
#   gltf_rig.sh MORPH
set -u
morph=$1
here=$(cd "$(dirname "$0")" && pwd)
data=${MORPH_SHARED_DATA:-$here/../../../shared/data}
. "$here/lib.sh"  # the work folder, check, finish
# The round trip's bound, per vertex: the rig read back has the same neutral
# mesh and targets, bit for bit, except the coordinates where no float delta
# gives base + delta = target exactly (report.json gltf.inexact_positions; one
# ulp off there), and weights recovered within float rounding (its own
# animation). A frame coordinate then moves by a few ulps: allowed, 4 ulps of
# M, the largest |coordinate| (ulp(M) <= 2^-23·M), times sqrt(3).
same_frames() {  # DIR_A DIR_B: every frame_NNNN.obj within the bound
  local a=$1 b=$2 f
  [ -f "$a/frame_0000.obj" ] || return 1
  for f in "$a"/frame_*.obj; do
    [ -f "$b/$(basename "$f")" ] || return 1
    paste -d" " <(grep "^v " "$f") <(grep "^v " "$b/$(basename "$f")") | awk '
      { d = ($2 - $6) ^ 2 + ($3 - $7) ^ 2 + ($4 - $8) ^ 2; if (d > worst) worst = d
        for (c = 2; c <= 4; c++) { x = $c < 0 ? -$c : $c; if (x > m) m = x } }
      END { bound = sqrt(3) * 4 * 2 ^ -23 * m; exit !(NR > 0 && sqrt(worst) <= bound) }' || { echo "  differs: $f"; return 1; }
  done
}
reversed() {  # DIR_A DIR_B: the frames of A in reverse order, as B (a control)
  mkdir -p "$2"
  local files=("$1"/frame_*.obj) n=${#files[@]} i
  for ((i = 0; i < n; i++)); do cp "${files[i]}" "$2/$(basename "${files[n - 1 - i]}")"; done
}

bash "$here/rig_tube.sh"
printf 'time,twist,lift\n0,0,0\n0.5,1,0\n1.25,0,1\n2,0.5,0.25\n2.5,0.3,0.9\n3,0.77,0.61\n' > w.csv
printf 'lift,twist\n0,0.2\n0.4,0.7\n' > untimed.csv

for m in uniform keyed; do
  check "$m: rig --gltf" '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv --method '$m' -o '$m' --gltf '$m'.glb -q'
  python3 "$here/gltf_rig_check.py" $m.glb $m > $m.check.txt
  status=$?
  cat $m.check.txt
  check "$m: a viewer's blend at every keyframe = the rig's frame within the chord bound" '[ $status -eq 0 ]'
  check "$m: the keyframes at the CSV's times" 'grep -qx "times 0 0.5 1.25 2 2.5 3" '$m'.check.txt'
  reversed $m $m.reversed
  check "$m: control: the frames in reverse order fail" '! python3 "$here/gltf_rig_check.py" '$m'.glb '$m'.reversed >/dev/null'
  check "$m: round trip with --weights w.csv" '"$morph" rig '$m'.glb --weights w.csv --method '$m' -o '$m'.back -q && same_frames '$m' '$m'.back'
  check "$m: round trip with its own animation" '"$morph" rig '$m'.glb --method '$m' -o '$m'.own -q && same_frames '$m' '$m'.own'
  check "$m: control: another method's frames differ" '! same_frames '$m' '$([ $m = keyed ] && echo uniform || echo keyed)''
done
check "report.json's gltf section" 'grep -q "\"inbetweens\":" uniform/report.json && grep -q "\"times\": \"the weights'"'"' time column\"" uniform/report.json'
check "--gltf alone, --fps 10 without a time column" \
  '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights untimed.csv --method uniform --gltf fps.gltf --fps 10 -q && python3 "$here/gltf_rig_check.py" fps.gltf --times | grep -qx "times 0 0.100000001"'
check "linear: one in-between per target" \
  '"$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv --method linear --gltf linear.glb -o linear -q && grep -A3 "\"inbetweens\"" linear/report.json | tr -d " \n" | grep -q "\"inbetweens\":\[1,1\]"'

usage_error "neither -o nor --gltf" "give -o DIR" "$morph" rig neutral.obj shapes/twist.obj --weights w.csv
usage_error "a --gltf that is no glTF" "--gltf needs a .glb or .gltf" "$morph" rig neutral.obj shapes/twist.obj --weights w.csv --gltf bad.obj
usage_error "--fps 0" "must be positive numbers" "$morph" rig neutral.obj shapes/twist.obj --weights w.csv --gltf bad.glb --fps 0
"$morph" rig neutral.obj shapes/twist.obj --weights w.csv --gltf nodir/bad.glb -q >out.txt 2>err.txt
check "an unwritable --gltf: one line naming it" '[ $? -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "nodir/bad.glb" err.txt'

ict=$data/ict-facekit
if [ -f "$ict/generic_neutral_mesh.obj" ]; then
  targets=()
  for f in "$ict"/*.obj; do [ "$(basename "$f")" = generic_neutral_mesh.obj ] || targets+=("$f"); done
  names=$(for f in "${targets[@]}"; do basename "$f" .obj; done | paste -sd,)
  # Six frames at 24 fps, every fifth target active in each, weights from a sine.
  awk -v names="$names" 'BEGIN { k = split(names, n, ","); printf "time,%s\n", names
    for (f = 0; f < 6; f++) { printf "%.9g", f / 24
      for (j = 0; j < k; j++) { w = (j + f) % 5 == 0 ? sin(0.7 * f + 0.37 * j) : 0; printf ",%.6f", (w > 0 ? w : 0) }
      printf "\n" } }' > ict.csv
  check "ICT: rig --gltf (57 targets, uniform)" \
    '"$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights ict.csv --method uniform -o ict --gltf ict.glb -q'
  python3 "$here/gltf_rig_check.py" ict.glb ict > ict.check.txt
  status=$?
  cat ict.check.txt
  check "ICT: a viewer's blend = the rig's frames within the chord bound" '[ $status -eq 0 ]'
  check "ICT: round trip with --weights ict.csv" \
    '"$morph" rig ict.glb --weights ict.csv --method uniform -o ict.back -q && same_frames ict ict.back'
else
  echo "SKIP the ICT face: $ict is absent"
fi
finish
