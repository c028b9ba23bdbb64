#!/usr/bin/env bash
# Nothing lost (README "Hostile input and faults"): a `morph run` stopped by
# SIGINT or SIGTERM while it writes frames exits with 128 + the signal after
# one line on stderr, leaves no half-written or staged file behind, creates no
# output directory, and leaves an existing output directory and an existing
# glTF exactly as they were.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

# A tube of 160 × 120 quads (19,200 vertices), twisted by 90°: each frame is
# about 1 MB, so thousands of frames take far longer than the test waits.
twisted_tube 160 120 0.1 0.5 12

# interrupt SIGNAL DIR ARGS... : starts a long run into DIR, waits until at
# least two frames are staged, sends SIGNAL, and sets $rc to the exit status.
interrupt() {
  local sig=$1 dir=$2 waited=0; shift 2
  "$morph" run a.obj b.obj -o "$dir" -n 5000 -q "$@" >out.txt 2>err.txt &
  local pid=$!
  while [ "$(ls .morph-partial-*-"$dir"/ 2>/dev/null | grep -c frame_)" -lt 2 ]; do
    sleep 0.05; waited=$((waited + 1))
    if [ $waited -gt 1200 ] || ! kill -0 $pid 2>/dev/null; then echo "FAIL: the run did not start writing frames"; kill -9 $pid 2>/dev/null; rc=-1; return; fi
  done
  kill -s "$sig" $pid
  local t=0
  while kill -0 $pid 2>/dev/null && [ $t -lt 600 ]; do sleep 0.05; t=$((t + 1)); done
  if kill -0 $pid 2>/dev/null; then echo "FAIL: the run did not stop within 30 s of $sig"; kill -9 $pid; fi
  wait $pid
  rc=$?
}

# A new directory: none is left.
interrupt INT fresh
check "SIGINT: exit 130" '[ $rc -eq 130 ]'
check "SIGINT: one line saying so" '[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "interrupted by SIGINT" err.txt && [ ! -s out.txt ]'
check "SIGINT: no output directory" '[ ! -e fresh ]'

# An existing directory with earlier results: untouched, no staging left.
mkdir kept && printf 'old frame\n' > kept/frame_0000.obj && printf '{"old": true}\n' > kept/report.json && echo old > kept/frame_0099.obj
printf 'old glTF\n' > kept.glb
before=$(cd kept && ls -A | sort && cat frame_0000.obj report.json frame_0099.obj; cat ../kept.glb)
interrupt TERM kept --gltf kept.glb
check "SIGTERM: exit 143" '[ $rc -eq 143 ]'
check "SIGTERM: one line saying so" '[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "interrupted by SIGTERM" err.txt'
after=$(cd kept && ls -A | sort && cat frame_0000.obj report.json frame_0099.obj; cat ../kept.glb)
check "SIGTERM: existing directory and glTF unchanged, nothing staged left" '[ "$before" = "$after" ]'
check "SIGTERM: no hidden partial files or locks beside the outputs" '[ -z "$(ls -A | grep -E "morph-(partial|old|lock)")" ]'

# During preprocessing, which reaches no check for seconds (reading the
# meshes, ARAP's factorisation: one library call): the watchdog stops the run
# kInterruptGraceMs after the signal (tools/cli/interrupt.h). 300,000
# vertices take several seconds to preprocess on the project's VM.
twisted_tube 600 500 0.02 0.5 10
mv a.obj big_a.obj; mv b.obj big_b.obj
"$morph" run big_a.obj big_b.obj -o slow -n 2 -q >out.txt 2>err.txt &
pid=$!
waited=0
while [ ! -d .morph-partial-$pid-slow ] && [ $waited -lt 600 ]; do sleep 0.02; waited=$((waited + 1)); done
sleep 0.5
staged_frames=$(ls .morph-partial-$pid-slow 2>/dev/null | grep -c frame_)
start=$(date +%s%N)
kill -INT $pid
wait $pid
rc=$?
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "preprocessing interrupted: exit $rc after $elapsed_ms ms ($staged_frames frames staged at the signal)"
check "SIGINT in preprocessing: still preprocessing when signalled" '[ "$staged_frames" -eq 0 ]'
check "SIGINT in preprocessing: exit 130 within 2 s" '[ $rc -eq 130 ] && [ $elapsed_ms -lt 2000 ]'
check "SIGINT in preprocessing: one line" '[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "^morph run: interrupted by SIGINT (nothing written)$" err.txt'
check "SIGINT in preprocessing: no output, no staging or lock left" '[ ! -e slow ] && [ -z "$(ls -A | grep -E "morph-(partial|old|lock)")" ]'
# morph rig: SIGTERM while its keyed target (an ARAP solve of 300,000
# vertices) is built.
printf 'twist\n0\n1\n' > w.csv
cp big_b.obj twist.obj
"$morph" rig big_a.obj twist.obj --weights w.csv -o rigged -q >out.txt 2>err.txt &
pid=$!
sleep 1.5
start=$(date +%s%N)
kill -TERM $pid
wait $pid
rc=$?
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "rig preprocessing terminated: exit $rc after $elapsed_ms ms"
check "SIGTERM in rig preprocessing: exit 143 within 2 s, one line" \
  '[ $rc -eq 143 ] && [ $elapsed_ms -lt 2000 ] && grep -q "^morph rig: interrupted by SIGTERM (nothing written)$" err.txt && [ "$(wc -l < err.txt)" -eq 1 ]'
check "SIGTERM in rig preprocessing: no output, no staging or lock left" '[ ! -e rigged ] && [ -z "$(ls -A | grep -E "morph-(partial|old|lock)")" ]'
rm -f big_a.obj big_b.obj twist.obj
twisted_tube 160 120 0.1 0.5 12

# The same run, not interrupted, does replace them (so the check above could fail).
"$morph" run a.obj b.obj -o kept -n 2 -q --gltf kept.glb 2>err.txt
check "uninterrupted run replaces the results" '[ "$(head -c 9 kept/frame_0000.obj)" != "old frame" ] && [ "$(head -c 4 kept.glb)" = "glTF" ] && [ ! -e kept/frame_0099.obj ]'

finish
