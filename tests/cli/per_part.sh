#!/usr/bin/env bash
# `morph run --per-part-planes`: two tubes in one file, one twisted about z,
# the other (along x) twisted about x; with the 3 basic planes each part picks
# the plane of its own turn (XOY and YOZ) and report.json lists them; the
# option is refused where no planes are used.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

# Tube A: 8 × 6 quads along z; tube B: the same along x, 5 units away in y.
# The target turns A's ring at height z by 90°·z/5 about z, and B's ring at x
# by 90°·x/5 about x.
awk 'BEGIN { pi = atan2(0, -1); n = 8; r = 6
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j }
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", j, 5 + cos(a), sin(a) }
  for (k = 0; k < 2; k++) for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) {
    a = k * n * r + j * n + i + 1; b = k * n * r + j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > a.obj
awk 'BEGIN { pi = atan2(0, -1); k = 0 } /^v / { k++; if (k <= 48) { t = pi / 2 * $4 / 5; printf "v %.6f %.6f %.6f\n", $2 * cos(t) - $3 * sin(t), $2 * sin(t) + $3 * cos(t), $4 }
  else { t = pi / 2 * $2 / 5; y = $3 - 5; printf "v %.6f %.6f %.6f\n", $2, 5 + y * cos(t) - $4 * sin(t), y * sin(t) + $4 * cos(t) } next } { print }' a.obj > b.obj

"$morph" run a.obj b.obj -o out -n 5 --planes 3 --per-part-planes --method uniform -q 2>err.txt
check "runs" '[ $? -eq 0 ]'
check "two parts listed" '[ "$(grep -c "\"vertices\": 48," out/report.json)" -eq 2 ]'
check "tube A: XOY, tube B: YOZ" 'tr -d " \n" < out/report.json | grep -q "\"per_part_planes\":\[{\"vertices\":48,\"plane\":\"XOY\",\"deviation\":[^}]*},{\"vertices\":48,\"plane\":\"YOZ\""'
"$morph" run a.obj b.obj -o single -n 5 --planes 3 --method uniform -q 2>err.txt
check "without the option: no per-part list" '! grep -q per_part_planes single/report.json'
check "the frames differ from one plane's" '! cmp -s out/frame_0002.obj single/frame_0002.obj'
"$morph" run a.obj b.obj -o bad --method axis --per-part-planes >out.txt 2>err.txt
rc=$?
check "refused with axis" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "per-part-planes" err.txt && [ ! -e bad ]'
finish
