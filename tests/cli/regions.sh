#!/usr/bin/env bash
# `morph run --region-planes`: one closed tube along x whose first half turns
# by 30° about the y axis through its middle (in the XOZ plane) and whose
# second half turns by 30° about the z axis (in the XOY plane), joined
# smoothly; with the 3 basic planes it is two regions, XOZ then XOY, listed in
# report.json, and the volume is kept better than with the one best plane;
# the option is refused where no planes are used and beside --per-part-planes.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

# 12 × 40 quads: rings of 12 on the unit circle in the YZ plane at x = j/4,
# each end closed by a fan to its centre.
awk 'BEGIN { pi = atan2(0, -1); n = 12; r = 41
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", j / 4, cos(a), sin(a) }
  printf "v 0 0 0\nv %.6f 0 0\n", (r - 1) / 4
  for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n }
  for (i = 0; i < n; i++) { printf "f %d %d %d\n", n * r + 1, (i + 1) % n + 1, i + 1
    printf "f %d %d %d\n", n * r + 2, (r - 1) * n + i + 1, (r - 1) * n + (i + 1) % n + 1 } }' > a.obj
# The rotation vector at x: 30°·((1 − s)·y + s·z), s the smoothstep of
# x − 4.5 on [0, 1], about (5, 0, 0) (Rodrigues).
awk 'BEGIN { pi = atan2(0, -1); ang = pi / 6 } /^v / {
  u = $2 - 4.5; if (u < 0) u = 0; if (u > 1) u = 1; s = u * u * (3 - 2 * u)
  wy = ang * (1 - s); wz = ang * s; t = sqrt(wy * wy + wz * wz); ky = wy / t; kz = wz / t
  vx = $2 - 5; vy = $3; vz = $4; c = cos(t); sn = sin(t); d = ky * vy + kz * vz
  cx = ky * vz - kz * vy; cy = kz * vx; cz = -ky * vx
  printf "v %.6f %.6f %.6f\n", 5 + vx * c + cx * sn, vy * c + cy * sn + ky * d * (1 - c), vz * c + cz * sn + kz * d * (1 - c)
  next } { print }' a.obj > b.obj

"$morph" run a.obj b.obj -o out -n 5 --planes 3 --region-planes --method uniform -q 2>err.txt
check "runs" '[ $? -eq 0 ]'
check "two regions: XOZ, then XOY" 'tr -d " \n" < out/report.json | grep -q "\"regions\":{\"count\":2,\"per_region\":\[{\"vertices\":[0-9]*,\"part\":0,\"plane\":\"XOZ\",[^}]*},{\"vertices\":[0-9]*,\"part\":0,\"plane\":\"XOY\""'
check "the regions hold every vertex" '[ "$(tr -d " \n" < out/report.json | grep -o "\"vertices\":[0-9]*,\"part\"" | awk -F "[:,]" "{ s += \$2 } END { print s }")" -eq 494 ]'
"$morph" run a.obj b.obj -o single -n 5 --planes 3 --method uniform -q 2>err.txt
check "without the option: no regions" '! grep -q "\"regions\"" single/report.json'
deviation() { tr -d " \n" < "$1" | grep -o "\"max_volume_deviation\":{\"method\":[^,]*" | cut -d: -f3; }
check "the volume is kept better than with one plane" "awk -v a=$(deviation out/report.json) -v b=$(deviation single/report.json) 'BEGIN { exit !(a < b) }'"
check "the frames differ from one plane's" '! cmp -s out/frame_0002.obj single/frame_0002.obj'
"$morph" run a.obj b.obj -o bad --method axis --region-planes >out.txt 2>err.txt
rc=$?
check "refused with axis" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "region-planes" err.txt && [ ! -e bad ]'
"$morph" run a.obj b.obj -o bad --region-planes --per-part-planes --method uniform >out.txt 2>err.txt
rc=$?
check "refused beside --per-part-planes" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && [ ! -e bad ]'
finish
