#!/usr/bin/env bash
# How outputs reach the disk (docs/outputs.md): a folder output is replaced
# whole (no stale frames), a failed or half-done commit leaves the previous
# result, no output replaces an input, outputs do not overlap, an empty -o is
# a usage error, a killed run's staging goes with the next run, failed runs
# leave no empty parents, and concurrent runs into one -o are refused with a
# clear line instead of mixing or deleting each other's results.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

# A long run: a tube of 160 x 120 quads, each frame about 1 MB.
twisted_tube 160 120 0.1 0.5 12
mv a.obj big_a.obj && mv b.obj big_b.obj
twisted_tube 8 6 0.5 0.5 3
one_line() { [ "$(wc -l < err.txt)" -eq 1 ] && grep -q -- "$1" err.txt; }
leftovers() { find "${1:-.}" -name '*morph-partial*' -o -name '*morph-old*' -o -name '.morph-lock*'; }
clean() { [ -z "$(leftovers "${1:-.}")" ]; }
snapshot() { (cd "$1" && ls -A && cat ./*) | md5sum; }
frames_are() {  # DIR N: exactly frame_0000 … frame_{N-1} and report.json
  [ "$(ls -A "$1" | tr '\n' ' ')" = "$(for ((k = 0; k < $2; k++)); do printf 'frame_%04d.obj ' $k; done)report.json " ]
}

# --- a folder output is replaced whole --------------------------------------
"$morph" run a.obj b.obj -o out -n 5 -q 2>err.txt
"$morph" run a.obj b.obj -o out -n 3 -q 2>err.txt
check "second, shorter run: only its 3 frames" 'frames_are out 3 && grep -q "\"frames\": 3" out/report.json && clean'

awk '/^v / && $4 > 1 { printf "v %.6f %.6f %.6f\n", -$3, $2, $4; next } { print }' a.obj > twist.obj
printf 'twist\n0\n0.5\n1\n0.25\n' > w4.csv
printf 'twist\n0\n1\n' > w2.csv
"$morph" rig a.obj twist.obj --weights w4.csv -o rig -q 2>err.txt
"$morph" rig a.obj twist.obj --weights w2.csv -o rig -q 2>err.txt
check "rig: second, shorter run: only its 2 frames" 'frames_are rig 2 && grep -q "\"frames\": 2" rig/report.json && clean'

# --- a failed run leaves the previous result ---------------------------------
"$morph" run a.obj b.obj -o out -n 4 -q --gltf g.glb 2>err.txt
before=$(snapshot out; md5sum < g.glb)
mkdir x.glb
"$morph" run a.obj b.obj -o out -n 2 -q --gltf x.glb >out.txt 2>err.txt
check "--gltf that cannot be written: exit 1, one line" '[ $? -eq 1 ] && one_line "x.glb: cannot write"'
check "--gltf that cannot be written: previous frames untouched" '[ "$before" = "$(snapshot out; md5sum < g.glb)" ] && clean'
for n in 1 2 3 4; do  # each rename of the commit: out aside, g.glb aside, out in, g.glb in
  MORPH_OUTPUT_FAULT=commit:$n "$morph" run a.obj b.obj -o out -n 2 -q --gltf g.glb >out.txt 2>err.txt
  check "commit failing at rename $n: exit 1, one line" '[ $? -eq 1 ] && one_line "cannot"'
  check "commit failing at rename $n: previous frames and glTF untouched" \
    '[ "$before" = "$(snapshot out; md5sum < g.glb)" ] && clean'
done
"$morph" run a.obj b.obj -o out -n 2 -q --gltf g.glb 2>err.txt
check "the same run without the fault replaces both" 'frames_are out 2 && [ "$before" != "$(snapshot out; md5sum < g.glb)" ]'

# --- no output replaces an input ---------------------------------------------
mkdir in && cp a.obj in/frame_0001.obj && ln -s in inlink
for dir in in inlink ./in/../in; do
  "$morph" run in/frame_0001.obj b.obj -o $dir -n 3 -q >out.txt 2>err.txt
  check "input inside -o $dir: exit 2, one line" '[ $? -eq 2 ] && one_line "holds an input of this run (in/frame_0001.obj)"'
  check "input inside -o $dir: input untouched" 'cmp -s a.obj in/frame_0001.obj && [ "$(ls -A in)" = frame_0001.obj ]'
done
mkdir notes && echo mine > notes/notes.txt
"$morph" run a.obj b.obj -o notes -n 3 -q 2>err.txt
check "-o holding foreign files: exit 2, the files kept" '[ $? -eq 2 ] && one_line "holds notes.txt, which morph did not write" && [ "$(ls -A notes)" = notes.txt ]'
cp g.glb m.glb && ln m.glb same.glb
"$morph" run m.glb --target 0 -o o2 -n 3 -q --gltf m.glb 2>err.txt
check "--gltf onto the input glTF: exit 2, one line" '[ $? -eq 2 ] && one_line "is an input of this run (m.glb)"'
"$morph" run m.glb --target 0 -o o2 -n 3 -q --gltf same.glb 2>err.txt
check "--gltf onto a hard link of the input: exit 2" '[ $? -eq 2 ] && one_line "same.glb: is an input of this run (m.glb)"'
check "--gltf onto an input: input untouched, no -o" 'cmp -s g.glb m.glb && [ ! -e o2 ] && clean'
# (Output names must end in their format's extension, so the collisions
# below come through an input named .png and symbolic links.)
cp a.obj r.png
"$morph" render r.png b.obj -o r.png -q 2>err.txt
check "render -o onto an input: exit 2, input untouched" '[ $? -eq 2 ] && one_line "-o r.png: is an input" && cmp -s a.obj r.png'
echo old > c.png && ln c.png c.svg
"$morph" plot a.obj b.obj -o c.png --svg c.svg 2>err.txt
check "plot --svg the same file as -o: exit 2, nothing written" '[ $? -eq 2 ] && one_line "is also -o c.png" && [ "$(cat c.png)" = old ]'
rm -f c.png c.svg
echo old > q.png && ln q.png q.json
"$morph" quality a.obj b.obj --method linear --plot q.png --json ./q.json -q 2>err.txt
check "quality --json the same file as --plot: exit 2" '[ $? -eq 2 ] && one_line "is also --plot" && [ "$(cat q.png)" = old ]'
rm -f q.png q.json
"$morph" run a.obj b.obj -o out -n 2 -q --gltf out/x.glb 2>err.txt
check "--gltf inside -o: exit 2" '[ $? -eq 2 ] && one_line "overlaps -o out"'

# --- an empty path is a usage error ------------------------------------------
for cmd in "run a.obj b.obj" "rig a.obj twist.obj --weights w2.csv" "render a.obj b.obj" "plot a.obj b.obj"; do
  $morph $cmd -o "" >out.txt 2>err.txt
  check "$cmd -o \"\": exit 2, one line, nothing printed" '[ $? -eq 2 ] && one_line "needs a path" && [ ! -s out.txt ]'
done

# --- a failed run leaves no empty parent folders -----------------------------
"$morph" run a.obj b.obj -o new/deep/out -n 3 -q --device gpu --vk-device 99 2>err.txt
check "failed run into new/deep/out: no new/" '[ $? -eq 1 ] && [ ! -e new ] && clean'

# --- a killed run's staging goes with the next run into that folder ----------
wait_staged() {  # PID: until two frames are staged
  local waited=0
  while [ "$(find . -path '*morph-partial*' -name 'frame_*' | wc -l)" -lt 2 ]; do
    sleep 0.05; waited=$((waited + 1))
    if [ $waited -gt 1200 ] || ! kill -0 "$1" 2>/dev/null; then echo "FAIL: the run did not start writing"; return 1; fi
  done
}
"$morph" run big_a.obj big_b.obj -o killed -n 5000 -q 2>/dev/null &
pid=$!
wait_staged $pid; kill -9 $pid; wait $pid 2>/dev/null
check "SIGKILL leaves staging (the case under test)" '[ -n "$(leftovers)" ]'
"$morph" run a.obj b.obj -o killed -n 2 -q 2>err.txt
check "the next run removes the killed run's staging" '[ $? -eq 0 ] && frames_are killed 2 && clean'

# --- concurrent runs into one -o ---------------------------------------------
"$morph" run big_a.obj big_b.obj -o shared -n 5000 -q 2>long.txt &
pid=$!
wait_staged $pid
"$morph" run a.obj b.obj -o shared -n 2 -q 2>err.txt
rc=$?
kill -INT $pid; wait $pid
check "a run into -o another run is writing: refused with one line" '[ $rc -eq 1 ] && one_line "another morph (process $pid) is writing it"'
check "the interrupted run leaves nothing (and deleted nothing)" '[ ! -e shared ] && clean'
ok=1
mkdir racing
for try in $(seq 30); do
  rm -rf racing/race
  "$morph" run a.obj b.obj -o racing/race -n 2 -q 2>err1.txt & p1=$!
  "$morph" run a.obj b.obj -o racing/race -n 2 -q 2>err2.txt & p2=$!
  wait $p1; r1=$?; wait $p2; r2=$?
  for r in "$r1:err1.txt" "$r2:err2.txt"; do
    case ${r%%:*} in
      0) ;;
      1) [ "$(wc -l < ${r#*:})" -eq 1 ] && grep -q "is writing it; try again" ${r#*:} || ok=0 ;;
      *) ok=0 ;;
    esac
  done
  { [ $r1 -eq 0 ] || [ $r2 -eq 0 ]; } && frames_are racing/race 2 && clean racing || ok=0
  [ $ok -eq 1 ] || { echo "try $try: rc $r1 $r2: $(cat err1.txt err2.txt)"; break; }
done
check "two runs creating one new -o: each succeeds or is refused clearly; one complete result" '[ $ok -eq 1 ]'

# --- a full disk ------------------------------------------------------------
# A 16 KiB tmpfs in a private mount namespace (needs root or user namespaces;
# skipped with a message where neither is there).
mkdir -p full
if unshare -m true 2>/dev/null; then unshare_cmd=(unshare -m); elif unshare -rm true 2>/dev/null; then unshare_cmd=(unshare -rm); else unshare_cmd=(); fi
if [ ${#unshare_cmd[@]} -gt 0 ]; then
  "${unshare_cmd[@]}" sh -c 'mount -t tmpfs -o size=16k tmpfs full && mkdir full/out && echo kept > full/out/report.json &&
    "$1" run a.obj b.obj -o full/out -n 40 -q 2>err.txt; echo $? > rc.txt; ls -A full/out > left.txt; cat full/out/report.json > kept.txt' sh "$morph"
  check "a full disk: one line naming the file and ENOSPC, exit 1" \
    '[ "$(cat rc.txt)" = 1 ] && one_line "full/out/frame_[0-9]*.obj: cannot write (No space left on device)$"'
  check "a full disk: the previous result is left as it was, no staging" '[ "$(cat left.txt)" = report.json ] && [ "$(cat kept.txt)" = kept ]'
else
  echo "skipped: the full-disk case (no mount namespace: unshare -m and unshare -rm fail)"
fi

finish
