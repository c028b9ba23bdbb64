#!/usr/bin/env bash
# A PLY input's frames are that PLY with new numbers in it (morph/ply_frame.h;
# issue 14, item 1): every element, property and comment kept byte for byte,
# one comment line added, only x, y, z and nx, ny, nz replaced, and those equal
# to the frames of the same pair given as OBJ (written by the OBJ writer) —
# in ascii, binary little endian and binary big endian with double
# coordinates (ply_frames.py makes the files and reads them back with its own
# reader). Integer coordinates cannot hold a morph: those frames are OBJ.
set -u
morph=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
if ! command -v python3 >/dev/null 2>&1; then echo "python3 not found: skipped"; exit 0; fi

python3 "$here/ply_frames.py" make .
"$morph" run a.obj b.obj -o obj -n 4 -q 2>err.txt
check "the OBJ twin runs" '[ -e obj/frame_0003.obj ]'
for enc in ascii le be; do
  "$morph" run "a_$enc.ply" "b_$enc.ply" -o "$enc" -n 4 -q 2>err.txt
  check "$enc: four PLY frames, no OBJ" '[ -e $enc/frame_0003.ply ] && [ -z "$(ls $enc | grep obj)" ]'
  for k in 0 1 2 3; do
    check "$enc: frame $k is the input with the OBJ frame's positions and normals" \
      'python3 "$here/ply_frames.py" check a_$enc.ply $enc/frame_000$k.ply obj/frame_000$k.obj'
  done
  check "$enc: report.json says what the frames keep" \
    'grep -q "\"format\": \"ply\"" $enc/report.json && grep -q "every element, property and comment" $enc/report.json'
done
check "binary frames keep the input's size plus the comment line" \
  '[ $(( $(stat -c %s le/frame_0002.ply) - $(stat -c %s a_le.ply) )) -eq $(( $(sed -n 3p le/frame_0002.ply | wc -c) )) ]'

"$morph" run a_int.ply b_int.ply -o int -n 2 -q 2>err.txt
check "integer coordinates: OBJ frames" '[ -e int/frame_0001.obj ] && [ ! -e int/frame_0001.ply ]'

"$morph" run a_le.ply b_le.ply -o asobj -n 2 -q --frame-format obj 2>err.txt
check "--frame-format obj: OBJ frames from a PLY" '[ -e asobj/frame_0001.obj ] && [ ! -e asobj/frame_0001.ply ]'

# A second run into the same folder replaces the PLY frames (frame_*.ply is
# the run's own output, not a foreign file).
"$morph" run a_le.ply b_le.ply -o le -n 2 -q 2>err.txt
check "a rerun replaces the folder's PLY frames" '[ $? -eq 0 ] && [ -e le/frame_0001.ply ] && [ ! -e le/frame_0003.ply ]'
finish
