#!/usr/bin/env bash
# `morph rig` on a weights CSV as Live Link Face writes it (quoted header
# names, CRLF, Timecode and BlendShapeCount, head angles, capitalised ARKit
# names) driving the ICT face kit through a --map file of ARKit names: the
# frames are the targets the map names, the times come from the Timecode, the
# other columns are reported as ignored; bad CSV and map lines are one line,
# no output. Skips (77) without ../shared/data/ict-facekit.
set -u
morph=$1
ict=${MORPH_SHARED_DATA:-$2}/ict-facekit
[ -f "$ict/generic_neutral_mesh.obj" ] || { echo "skipped: no ICT face kit at $ict"; exit 77; }
. "$(dirname "$0")/lib.sh"
verts() { grep "^v " "$1"; }
# Same vertices as an input file, within float rounding (|d| <= 2^-24 (1 + |x|)).
same() { paste -d" " <(verts "$1") <(verts "$2") | awk '{ for (c = 2; c <= 4; c++) { d = $c - $(c + 4); if (d < 0) d = -d; m = ($c < 0 ? -$c : $c); if (d > 5.97e-8 * (1 + m)) bad = 1 } } END { exit bad || NR == 0 }'; }

# Live Link Face's layout at 60 fps: rows 14:05:22:10.123 … with a frame's sub-frame fraction.
{
  printf '"Timecode","BlendShapeCount","EyeBlinkLeft","EyeBlinkRight","JawOpen","MouthSmileLeft","BrowInnerUp","TongueOut","HeadYaw","HeadPitch","HeadRoll"\r\n'
  printf '14:05:22:10.123,61,0,0,0,0,0,0.4,0.01,-0.02,0.03\r\n'       # neutral (tongueOut: no target)
  printf '14:05:22:11.123,61,0,0,1,0,0,0,0.02,-0.02,0.03\r\n'         # jawOpen
  printf '14:05:22:12.623,61,"1",0,0,0,0,0,0.03,-0.02,0.03\r\n'       # eyeBlink_L
  printf '14:05:22:59.123,61,0,0,0,0,1,0,0.04,-0.02,0.03\r\n'         # browInnerUp_L and _R
  printf '14:05:23:00.123,61,0.25,0.5,0.75,0.5,0.25,0,0.05,-0.02,0.03\r\n'  # a mix
} > take.csv
cat > arkit.csv <<'MAP'
# ARKit blend shape names → the ICT face kit's target names
eyeBlinkLeft,eyeBlink_L
eyeBlinkRight,eyeBlink_R
jawOpen,jawOpen
mouthSmileLeft,mouthSmile_L
"browInnerUp",browInnerUp_L,browInnerUp_R
tongueOut
MAP
targets=()
for t in eyeBlink_L eyeBlink_R jawOpen mouthSmile_L browInnerUp_L browInnerUp_R; do targets+=("$ict/$t.obj"); done

check "capture csv through a map" '"$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights take.csv --map arkit.csv --method uniform -o out -q 2>err.txt'
check "one frame per row" '[ -f out/frame_0004.obj ] && [ ! -e out/frame_0005.obj ]'
check "no weight: the neutral face" 'same out/frame_0000.obj "$ict/generic_neutral_mesh.obj"'
check "JawOpen = 1: jawOpen.obj" 'same out/frame_0001.obj "$ict/jawOpen.obj"'
check "EyeBlinkLeft = 1 (quoted): eyeBlink_L.obj" 'same out/frame_0002.obj "$ict/eyeBlink_L.obj" && ! same out/frame_0002.obj "$ict/eyeBlink_R.obj"'
# browInnerUp drives both brows: where one target leaves a vertex at the
# neutral position, the frame has the other target's vertex.
check "BrowInnerUp drives both brows" 'paste -d" " <(verts "$ict/generic_neutral_mesh.obj") <(verts "$ict/browInnerUp_L.obj") <(verts "$ict/browInnerUp_R.obj") <(verts out/frame_0003.obj) |
  awk "function far(a, b) { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); return d > 5.97e-8 * (1 + m) }
    { l = far(\$2, \$6) || far(\$3, \$7) || far(\$4, \$8); r = far(\$2, \$10) || far(\$3, \$11) || far(\$4, \$12)
      if (l) nl++; if (r) nr++
      for (c = 0; c < 3; c++) { if (!l && far(\$(10 + c), \$(14 + c))) bad = 1; if (!r && far(\$(6 + c), \$(14 + c))) bad = 1 } }
    END { exit bad || nl == 0 || nr == 0 }"'
check "mixed frame moves the face" '! same out/frame_0004.obj "$ict/generic_neutral_mesh.obj"'
# Times: frames 10.123, 11.123, 12.623, 59.123 of second 22 and 0.123 of 23, at 60 fps, from the first.
check "report: times from the Timecode" 'grep -q "\"time_column\": \"Timecode\"" out/report.json && tr -d " \n" < out/report.json | grep -q "\"frame_times_s\":\[0.0,0.01666666666[0-9]*,0.04166666666[0-9]*,0.8166666666[0-9]*,0.8333333333[0-9]*\]"'
check "report: ignored columns" 'tr -d " \n" < out/report.json | grep -q "\"ignored_columns\":\[\"BlendShapeCount\",\"TongueOut\",\"HeadYaw\",\"HeadPitch\",\"HeadRoll\"\]"'
check "report: the map" 'grep -q "\"map\": \"arkit.csv\"" out/report.json'
check "frame comment: its time" 'grep -q "^# .*frame 3 of 5.*time 0.816667 s" out/frame_0003.obj'

one_line_no_output() {  # name, expected exit, expected substring, command…
  local name=$1 rc_want=$2 want=$3; shift 3
  "$@" -o bad >out.txt 2>err.txt
  local rc=$?
  check "$name" '[ $rc -eq $rc_want ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -qF -- "$want" err.txt && [ ! -e bad ] && [ ! -s out.txt ]'
}
all=()
for f in "$ict"/*.obj; do [ "$(basename "$f")" = generic_neutral_mesh.obj ] || all+=("$f"); done
one_line_no_output "without the map: the rig's names, cut" 1 "take.csv:1: 'EyeBlinkLeft' is not a target (targets: PupilDilate_L, PupilDilate_R, browDown_L" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${all[@]}" --weights take.csv
check "that line is cut with …" 'grep -q "…)$" err.txt && [ "$(wc -m < err.txt)" -le 320 ] && ! grep -q mouthStretch_R err.txt'
printf 'jawOpen,jawOpen\nJAWOPEN,mouthSmile_L\n' > twice.csv
one_line_no_output "map: a column twice" 1 "twice.csv:2: column 'JAWOPEN' is mapped on line 1 too" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights take.csv --map twice.csv
printf 'jawOpen,jawOpen\neyeBlinkLeft,eyeBlink_X\n' > typo.csv
one_line_no_output "map: a target the rig lacks" 1 "typo.csv:2: 'eyeBlink_X' is not a target (targets: eyeBlink_L" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights take.csv --map typo.csv
printf 'jawOpen,"jaw\n' > open.csv
one_line_no_output "map: a quote not closed" 1 "open.csv:1: a quoted field is not closed" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights take.csv --map open.csv
one_line_no_output "--timecode-fps 30: frame 59 is too many" 1 "take.csv:5: column 1: '14:05:22:59.123': frame 59 is not below the timecode's 30" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights take.csv --map arkit.csv --timecode-fps 30
sed 's/14:05:22:12.623/14:05:22:09.000/' take.csv > back.csv
one_line_no_output "a time going back" 1 "back.csv:4: column 1: time 14:05:22:09.000 is before the previous row's" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --weights back.csv --map arkit.csv
one_line_no_output "--map without --weights: usage" 2 "--map names the columns of a weights CSV" \
  "$morph" rig "$ict/generic_neutral_mesh.obj" "${targets[@]}" --map arkit.csv
finish
