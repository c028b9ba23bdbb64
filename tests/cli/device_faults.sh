#!/usr/bin/env bash
# Device faults through the command line (README "Devices and faults"):
#   --device gpu fails with one line naming the device and the fault, exit ≠ 0,
#     no output; it never falls back;
#   --device auto evaluates on the CPU after a one-line notice, and its frames
#     are the CPU run's, byte for byte, also when the device is lost mid-run.
# Faults: no driver (the loader pointed at a driver file that does not exist),
# an injected device loss (MORPH_VK_FAULT, morph/vk/context.h), a device
# without a compute queue (injected likewise), a device name that matches
# nothing. Exit 77 (skip) when there is no Vulkan device at all, unless
# MORPH_REQUIRE_GPU is set.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

# A tube of 8 × 6 quads twisted by 90°.
twisted_tube 8 6 1 0.5 5

if ! "$morph" run a.obj b.obj -o probe --device gpu -n 2 -q 2>err.txt; then
  if [ -z "${MORPH_REQUIRE_GPU:-}" ]; then echo "skipped: no working Vulkan device: $(cat err.txt)"; exit 77; fi
  echo "FAIL: MORPH_REQUIRE_GPU is set and the GPU run failed: $(cat err.txt)"; exit 1
fi
"$morph" run a.obj b.obj -o cpu --device cpu -n 6 -q || { echo "FAIL cpu run"; exit 1; }

# gpu_fails NAME WANT ENV... : --device gpu with the fault fails cleanly.
gpu_fails() {
  local name=$1 want=$2; shift 2
  rm -rf out
  env "$@" "$morph" run a.obj b.obj -o out --device gpu -n 6 -q >out.txt 2>err.txt
  local rc=$?
  check "$name: gpu fails in one line naming '$want'" \
    '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q -- "$want" err.txt && [ ! -s out.txt ] && [ ! -e out ]'
}
# auto_falls_back NAME ENV... : --device auto with the fault writes the CPU's frames.
auto_falls_back() {
  local name=$1; shift
  rm -rf out
  env "$@" "$morph" run a.obj b.obj -o out --device auto -n 6 -q >out.txt 2>err.txt
  local rc=$? same=1 f
  for f in cpu/frame_*.obj; do cmp -s "$f" "out/${f#cpu/}" || same=0; done
  check "$name: auto falls back with one notice" \
    '[ $rc -eq 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "evaluating on the CPU" err.txt && [ ! -s out.txt ]'
  check "$name: auto's frames are the CPU's" '[ $same -eq 1 ]'
  check "$name: report says cpu and why" 'grep -q "\"device\": \"cpu (--device auto: " out/report.json'
}

nodriver=(VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json)
gpu_fails "no driver" "VK_DRIVER_FILES names /nonexistent/icd.json, which does not exist" "${nodriver[@]}"
auto_falls_back "no driver" "${nodriver[@]}"
# Broken driver files are named for what they are (the loader itself calls
# a garbage manifest VK_ERROR_OUT_OF_HOST_MEMORY).
printf 'garbage\033[31m\n' > garbage.json
printf '{"file_format_version": "1.0.0", "ICD": {"library_path": "/nonexistent/libvulkan_x.so"}}\n' > nolib.json
gpu_fails "garbage driver file" "VK_DRIVER_FILES names garbage.json, which is not a driver manifest (not JSON)" \
  VK_DRIVER_FILES=garbage.json
gpu_fails "driver file without its library" "whose library_path /nonexistent/libvulkan_x.so does not exist" \
  VK_DRIVER_FILES=nolib.json
auto_falls_back "garbage driver file" VK_DRIVER_FILES=garbage.json
gpu_fails "device lost" "VK_ERROR_DEVICE_LOST" MORPH_VK_FAULT=device-lost
auto_falls_back "device lost" MORPH_VK_FAULT=device-lost
auto_falls_back "device lost after 3 frames" MORPH_VK_FAULT=device-lost:3
gpu_fails "no compute queue" "no queue family supports compute" MORPH_VK_FAULT=no-compute-queue
auto_falls_back "no compute queue" MORPH_VK_FAULT=no-compute-queue
gpu_fails "no such device" "no-such-device-xyz" MORPH_DEVICE=no-such-device-xyz
auto_falls_back "no such device" MORPH_DEVICE=no-such-device-xyz

# The lost device is named (lavapipe is the default device when present).
if grep -qi llvmpipe <("$morph" run a.obj b.obj -o named --device gpu -n 2 2>/dev/null); then
  MORPH_VK_FAULT=device-lost "$morph" run a.obj b.obj -o lost --device gpu -n 2 -q 2>err.txt
  check "device loss names the device" 'grep -q "llvmpipe" err.txt'
fi

rm -rf out
"$morph" run a.obj b.obj -o out --device tpu -q >out.txt 2>err.txt
rc=$?
check "unknown --device" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "cpu, gpu or auto" err.txt && [ ! -e out ]'

finish
