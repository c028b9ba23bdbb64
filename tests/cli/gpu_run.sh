#!/usr/bin/env bash
# `morph run --device gpu` writes the same frames as the CPU path, within the
# GPU tolerance (morph/vk/tolerance.h: 2^-16 of the records' magnitude for the
# default uniform method; a looser 1e-5 relative check is used here on the
# printed values), and a device
# that does not exist gets a one-line error and no output. Exit 77 (skip) when
# there is no Vulkan device, unless MORPH_REQUIRE_GPU is set.
set -u
morph=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1"; fi; }
# close_frames DIR_A DIR_B FRAME: every coordinate within 1e-5 · (1 + |value|).
close_frames() {
  paste -d" " <(grep "^v " "$1/$3") <(grep "^v " "$2/$3") | awk '{ for (c = 2; c <= 4; c++) { d = $c - $(c + 4);
    if (d < 0) d = -d; m = ($c < 0 ? -$c : $c); if (d > 1e-5 * (1 + m)) bad = 1 } } END { exit bad }'
}

# A tube of 8 × 6 quads twisted by 90° (written with awk, no data files).
awk 'BEGIN { pi = atan2(0, -1); n = 8; r = 6
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j }
  for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > a.obj
awk 'BEGIN { pi = atan2(0, -1) } /^v / { t = pi / 2 * $4 / 5; printf "v %.6f %.6f %.6f\n", $2 * cos(t) - $3 * sin(t), $2 * sin(t) + $3 * cos(t), $4; next } { print }' a.obj > b.obj

if ! "$morph" run a.obj b.obj -o gpu --device gpu -n 7 -q 2>err.txt; then
  if grep -qE "no Vulkan (device|driver)|cannot create a Vulkan instance" err.txt && [ -z "${MORPH_REQUIRE_GPU:-}" ]; then echo "skipped: $(cat err.txt)"; exit 77; fi
  echo "FAIL gpu run: $(cat err.txt)"; exit 1
fi
check "cpu run" '"$morph" run a.obj b.obj -o cpu --device cpu -n 7 -q'
for k in 0 1 2 3 4 5 6; do
  f=frame_000$k.obj
  check "frame $k within tolerance" 'close_frames cpu gpu $f'
done
check "endpoints bit-exact" 'cmp -s <(grep "^v " cpu/frame_0000.obj) <(grep "^v " gpu/frame_0000.obj) && cmp -s <(grep "^v " cpu/frame_0006.obj) <(grep "^v " gpu/frame_0006.obj)'
# The midpoint arcs are an ordinary plan: the same kernel, the same tolerance.
check "midpoint runs on the gpu" '"$morph" run a.obj b.obj -o gpu_mid --device gpu -n 7 --method midpoint -q && "$morph" run a.obj b.obj -o cpu_mid --device cpu -n 7 --method midpoint -q'
for k in 1 3 5; do
  f=frame_000$k.obj
  check "midpoint frame $k within tolerance" 'close_frames cpu_mid gpu_mid $f'
done
check "report names the gpu" 'grep -q "\"device\": \"gpu: " gpu/report.json'
"$morph" run a.obj b.obj -o none --device gpu --vk-device no-such-device-xyz >out.txt 2>err.txt
rc=$?
check "missing device: one line, no output" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "no-such-device-xyz" err.txt && [ ! -e none ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
