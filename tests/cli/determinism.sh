#!/usr/bin/env bash
# Determinism (README "Hostile input and faults"): the same inputs give
# bit-identical plans and frames across runs and thread counts.
#  - CPU (the plan is bit-identical across thread counts: plan_test.cpp
#    Plan.BitIdenticalForEveryThreadCount): two processes give byte-identical frames, glTF (with the packed plan as
#    _MORPH_* attributes, so the plan itself is compared) and report (timings
#    aside), for every method.
#  - GPU (lavapipe): frames are byte-identical for LP_NUM_THREADS = 0 (no
#    worker threads), 1, 2 and 5, and between two runs. Skipped (77) without a
#    Vulkan device unless MORPH_REQUIRE_GPU is set.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"
same_dirs() {  # frames and glTF byte-identical, report.json identical but for timing_ms
  local a=$1 b=$2 f
  for f in "$a"/frame_*.obj; do cmp -s "$f" "$b/${f#$a/}" || return 1; done
  [ "$(ls "$a" | wc -l)" = "$(ls "$b" | wc -l)" ] || return 1
  cmp -s <(sed '/"timing_ms"/,/}/d' "$a/report.json") <(sed '/"timing_ms"/,/}/d' "$b/report.json")
}

# A tube of 24 × 20 quads, twisted by 120° and bent: every vertex moves on an arc.
awk 'BEGIN { pi = atan2(0, -1); n = 24; r = 20
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j / 2 }
  for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > a.obj
awk 'BEGIN { pi = atan2(0, -1) } /^v / { t = 2 * pi / 3 * $4 / 9.5; x = $2 * cos(t) - $3 * sin(t); y = $2 * sin(t) + $3 * cos(t)
  b = $4 / 9.5; printf "v %.6f %.6f %.6f\n", x + 2 * b * b, y, $4; next } { print }' a.obj > b.obj

# Each run in its own directory with the same relative names, so that the
# reports (which name their inputs and outputs) can be compared whole.
mkdir -p r1 r2
for m in paper uniform linear axis; do
  for r in r1 r2; do
    (cd $r && "$morph" run ../a.obj ../b.obj -o "$m" --method $m -n 9 -q --gltf "$m.glb" --gltf-plan)
  done
  check "cpu $m: two runs identical" 'same_dirs "r1/$m" "r2/$m" && cmp -s "r1/$m.glb" "r2/$m.glb"'
done
# The frames really differ between methods (so identical output is not trivially so).
check "methods differ" '! cmp -s r1/paper/frame_0004.obj r1/uniform/frame_0004.obj && ! cmp -s r1/uniform/frame_0004.obj r1/linear/frame_0004.obj'

if ! "$morph" run a.obj b.obj -o gpu-probe --device gpu -n 2 -q 2>err.txt; then
  if [ -z "${MORPH_REQUIRE_GPU:-}" ]; then echo "$pass passed, $fail failed; GPU part skipped: $(cat err.txt)"; [ $fail -eq 0 ] && exit 77; exit 1; fi
  echo "FAIL: MORPH_REQUIRE_GPU is set and the GPU run failed: $(cat err.txt)"; exit 1
fi
for threads in 0 1 2 5; do
  for m in paper uniform; do
    LP_NUM_THREADS=$threads "$morph" run a.obj b.obj -o "gpu-$m-$threads" --method $m -n 9 -q --device gpu
  done
done
LP_NUM_THREADS=2 "$morph" run a.obj b.obj -o gpu-uniform-again --method uniform -n 9 -q --device gpu
for m in paper uniform; do
  for threads in 1 2 5; do
    check "gpu $m: LP_NUM_THREADS=$threads equals 0" 'same_dirs "gpu-$m-0" "gpu-$m-$threads"'
  done
done
check "gpu uniform: two runs identical" 'same_dirs gpu-uniform-2 gpu-uniform-again'
finish
