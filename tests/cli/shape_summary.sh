#!/usr/bin/env bash
# `morph run` tells the truth about shape: its summary and report.json give
# the edge-length distortion and the area deviation beside the volume, for
# the method and for linear; when the method stretches edges more than linear
# does, one line says so and names a better method. The case is the lesson of
# real characters in miniature: a tube bent by 90° at a joint, where the
# paper's single plane (uniform) keeps the volume better than linear but
# stretches the edges twice as much, and midpoint stretches them least.
set -u
morph=$1
. "$(dirname "$0")/lib.sh"

# A tube of 12 × 16 quads along z; b.obj bends everything above z = 4 by 90°
# about y, the turn ramping up over one unit (the joint).
awk 'BEGIN { pi = atan2(0, -1); n = 12; r = 17
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j * 0.5 }
  for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > a.obj
awk 'BEGIN { pi = atan2(0, -1) } /^v / { z = $4 - 4; if (z > 0) { t = pi / 2 * (z > 1 ? 1 : z)
    printf "v %.6f %.6f %.6f\n", $2 * cos(t) + z * sin(t), $3, 4 - $2 * sin(t) + z * cos(t) } else print; next } { print }' a.obj > b.obj

field() {  # report.json FIELD KEY: the number
  tr -d " \n" < "$1" | grep -o "\"$2\":{\"method\":[^,]*,\"linear\":[^}]*" | sed "s/.*\"method\":\([^,]*\),\"linear\":\(.*\)/\1 \2/"
}
"$morph" run a.obj b.obj -o uniform -n 21 --method uniform > uniform.txt 2> err.txt
check "uniform runs" '[ $? -eq 0 ] && [ -f uniform/report.json ]'
check "summary gives edges, volume and area" \
  'grep -q "^morph run: max over t, uniform / linear: edge-length distortion [0-9.]* % / [0-9.]* %, volume deviation [0-9.]* % / [0-9.]* %, area deviation" uniform.txt'
check "uniform is said to stretch edges more than linear, keyed named" \
  'grep -q "^morph run: uniform stretches edges more than linear does (.*): try --method keyed" uniform.txt'
read -r um ul <<< "$(field uniform/report.json max_edge_distortion)"
check "report.json: uniform's edges stretch more than linear's" 'awk -v m="$um" -v l="$ul" "BEGIN { exit !(m > 1.5 * l && l > 0.05) }"'
read -r vm vl <<< "$(field uniform/report.json max_volume_deviation)"
check "…while its volume looks better than linear's" 'awk -v m="$vm" -v l="$vl" "BEGIN { exit !(m < l) }"'
check "report.json: area deviation of both" '[ -n "$(field uniform/report.json max_area_deviation)" ]'

"$morph" run a.obj b.obj -o midpoint -n 21 --method midpoint > midpoint.txt 2> err.txt
check "midpoint: no such line" '! grep -q "stretches edges" midpoint.txt'
read -r mm ml <<< "$(field midpoint/report.json max_edge_distortion)"
check "midpoint stretches edges less than linear" 'awk -v m="$mm" -v l="$ml" "BEGIN { exit !(m < 0.5 * l) }"'
"$morph" run a.obj b.obj -o keyed -n 21 > keyed.txt 2> err.txt
check "the default (keyed): no such line" '[ -f keyed/report.json ] && grep -q "^morph run: max over t, keyed / linear" keyed.txt && ! grep -q "stretches edges" keyed.txt'
read -r km kl <<< "$(field keyed/report.json max_edge_distortion)"
check "keyed stretches edges less than a fifth of linear" 'awk -v m="$km" -v l="$kl" "BEGIN { exit !(m < 0.2 * l) }"'
"$morph" run a.obj b.obj -o linear -n 21 --method linear > linear.txt 2> err.txt
check "linear: never compared with itself" '! grep -q "stretches edges" linear.txt'

# Collapse is reported (issue 13, item 7): the tube turned by exactly 180°
# about x through its middle sends the paper's arcs straight; the default
# follows a rigid path.
awk '/^v / { printf "v %.6f %.6f %.6f\n", $2, -$3, 8 - $4; next } { print }' a.obj > half.obj
"$morph" run a.obj half.obj -o half_uniform -n 11 --method uniform > half_uniform.txt 2> err.txt
check "half turn, uniform: one line names the cause and keyed" \
  'grep -q "^morph run: uniform sends [0-9]* of 202 moving vertices ([0-9]* %) along straight lines.*: the pair turns by 180 degrees as a whole, where uniform.s circles are undefined; try --method keyed$" half_uniform.txt'
check "half turn, uniform: report.json says half_turn" 'tr -d " \n" < half_uniform/report.json | grep -q "\"cause\":\"half_turn\""'
"$morph" run a.obj half.obj -o half_keyed -n 11 > half_keyed.txt 2> err.txt
check "half turn, the default: no collapse line" '[ -f half_keyed/report.json ] && ! grep -q "sends" half_keyed.txt'
check "half turn, the default: report.json cause none, 0 straight" \
  'tr -d " \n" < half_keyed/report.json | grep -q "\"straight_paths\":{\"moving\":202,\"straight\":0,\"fallback\":0,\"turn_degrees\":180[.0-9]*,\"cause\":\"none\"}"'
read -r hm hl <<< "$(field half_keyed/report.json max_edge_distortion)"
check "half turn, the default: rigid (edges within 1e-4)" 'awk -v m="$hm" "BEGIN { exit !(m < 1e-4) }"'
"$morph" run a.obj b.obj -o quiet -n 5 -q > quiet.txt 2> err.txt
check "-q prints nothing" '[ ! -s quiet.txt ]'
finish
