#!/usr/bin/env bash
# The GPU check: what to run, once, on a machine with a real GPU (the device
# machine of /work/.library/device, or your own). In a few minutes it records
# what no CI machine here can: the conformance suite with validation on, the
# kernels' frame times (arc, keyed, lerp, copy, interleaved, instances) and one picture, all from the
# device the standalone context prefers (a discrete GPU when there is one;
# MORPH_DEVICE or --vk-device choose another).
#
#   scripts/gpu-check.sh [OUT_DIR]        (default: gpu-check; $OUT on the device machine)
#
# Uses ./build (MORPH_BUILD_DIR) when it has build/tools/morph, else builds it
# (Release; the packages of packages.txt must be there). Writes into OUT_DIR:
#   device.txt        the device and driver the run used (and vulkaninfo --summary)
#   gpu-tests.txt     ctest -L gpu with MORPH_REQUIRE_GPU=1 (validation layers on)
#   conformance.json  morph conformance --cases tests/cases --validation
#   bench.json/.csv   morph bench (MORPH_GPU_CHECK_SIZES, default 1M and 4M vertices; the
#                     instance kernel: 1,000 characters of 1k and of 10k vertices)
#   limb.png          morph render of the demo's folded limb on the GPU
# Exit status: 0 when every step passed, else 1 (the steps after a failure still run).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-${OUT:-gpu-check}}
build=${MORPH_BUILD_DIR:-$root/build}
sizes=${MORPH_GPU_CHECK_SIZES:-1000000,4000000}
mkdir -p "$out"
failed=0
step() {  # NAME COMMAND…: runs it, says how it went and how long it took
  local name=$1 start=$SECONDS; shift
  if "$@"; then echo "ok   $name ($((SECONDS - start)) s)"; else echo "FAIL $name ($((SECONDS - start)) s)"; failed=1; fi
}

if [ ! -x "$build/tools/morph" ]; then
  step build bash -c "cmake -S '$root' -B '$build' -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null && cmake --build '$build'"
fi
morph=$build/tools/morph
[ -x "$morph" ] || { echo "FAIL no $morph"; exit 1; }

{ "$morph" bench --sizes 1000 --frames 2 --warmup 0 --no-face 2>/dev/null | head -n 1
  command -v vulkaninfo >/dev/null && vulkaninfo --summary 2>/dev/null; } > "$out/device.txt"
step "gpu tests" bash -c "MORPH_REQUIRE_GPU=1 ctest --test-dir '$build' -L gpu -j4 --output-on-failure > '$out/gpu-tests.txt' 2>&1"
step conformance "$morph" conformance --cases "$root/tests/cases" --validation --json "$out/conformance.json"
step bench "$morph" bench --sizes "$sizes" --no-face --instances 1000 --instance-vertices 1000,10000 \
  --json "$out/bench.json" --csv "$out/bench.csv"
"$morph" demo -o "$out/demo" -q >/dev/null 2>&1
# The demo's linear frames 0 and 29 are its limb's inputs, bit for bit.
step render "$morph" render "$out/demo/limb/linear/frame_0000.obj" "$out/demo/limb/linear/frame_0029.obj" -o "$out/limb.png" \
  --method linear,keyed,arap --title "gpu-check: limb folded by 150 degrees" -q
rm -rf "$out/demo"
echo "written to $out: $(ls "$out" | tr '\n' ' ')"
exit $failed
