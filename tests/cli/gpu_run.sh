#!/usr/bin/env bash
# `morph run --device gpu` writes the same frames as the CPU path, within the
# GPU tolerance (morph/vk/tolerance.h: 2^-16 of the records' magnitude for the
# default uniform method; a looser 1e-5 relative check is used here on the
# printed values), and a device
# that does not exist gets a one-line error and no output. Exit 77 (skip) when
# there is no Vulkan device, unless MORPH_REQUIRE_GPU is set.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"
# close_frames DIR_A DIR_B FRAME: every coordinate within 1e-5 · (1 + |value|).
close_frames() {
  paste -d" " <(grep "^v " "$1/$3") <(grep "^v " "$2/$3") | awk '{ for (c = 2; c <= 4; c++) { d = $c - $(c + 4);
    if (d < 0) d = -d; m = ($c < 0 ? -$c : $c); if (d > 1e-5 * (1 + m)) bad = 1 } } END { exit bad }'
}

# A tube of 8 × 6 quads twisted by 90° (written with awk, no data files).
twisted_tube 8 6 1 0.5 5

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
finish
