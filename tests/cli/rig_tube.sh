#!/usr/bin/env bash
# A small rig for the rig tests (rig.sh, gltf_rig.sh, gltf_validator.sh),
# written with awk, no data files: neutral.obj, a tube of 8 × 6 quads along z
# (radius 1, rings 1 apart), and its targets shapes/twist.obj (the rings
# above z = 2 turned about z, up to 90°) and shapes/lift.obj (the bottom two
# rings widened by 1.5 and moved up by 0.25), into the current folder.
#   rig_tube.sh
set -eu
awk 'BEGIN { pi = atan2(0, -1); n = 8; r = 6
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j }
  for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > neutral.obj
mkdir -p shapes
awk 'BEGIN { pi = atan2(0, -1) } /^v / && $4 > 2 { t = pi / 2 * ($4 - 2) / 3; printf "v %.6f %.6f %.6f\n", $2 * cos(t) - $3 * sin(t), $2 * sin(t) + $3 * cos(t), $4; next } { print }' neutral.obj > shapes/twist.obj
awk '/^v / && $4 < 2 { printf "v %.6f %.6f %.6f\n", $2 * 1.5, $3 * 1.5, $4 + 0.25; next } { print }' neutral.obj > shapes/lift.obj
