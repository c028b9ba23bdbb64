#!/usr/bin/env bash
# ctest's cli.obj_blender: Blender's OBJ importer reads morph's frames with
# their UV layer and quads: the textured flag of textured_pair.sh (its
# material's colour from the .mtl that the frame's mtllib reaches, its UVs on
# their vertices) and, when ../shared/data has it, the ICT face (26719
# vertices, 26384 polygons, 25836 quads per its SOURCE.md). A skip (exit 77)
# with a message without Blender: neither $MORPH_BLENDER nor `blender` on PATH.
set -u
morph=$1
here=$(cd "$(dirname "$0")" && pwd)
blender=${MORPH_BLENDER:-$(command -v blender || true)}
if [ -z "$blender" ]; then
  echo "blender not found (apt-get install blender, or MORPH_BLENDER=/path/to/blender): skipped"
  exit 77
fi
. "$here/lib.sh"
. "$here/textured_pair.sh"
textured_pair
imports() { "$blender" -b --factory-startup --python-exit-code 1 --python "$here/obj_blender.py" -- "$@" > blender.txt 2>&1; }

"$morph" run in/a.obj in/b.obj -o flag -n 2 -q 2>err.txt
check "flag frames written" '[ -f flag/frame_0000.obj ]'
imports "$PWD/flag/frame_0000.obj" 20 12 12 red 0.8 0.1 0.1
check "Blender: flag frame with a UV layer, 12 quads, red from flag.mtl" '[ $? -eq 0 ]' "$(tail -c 600 blender.txt)"
grep -F "frame_0000.obj:" blender.txt

data=${MORPH_SHARED_DATA:-$here/../../../shared/data}/ict-facekit
if [ -f "$data/generic_neutral_mesh.obj" ]; then
  "$morph" run "$data/generic_neutral_mesh.obj" "$data/jawOpen.obj" -o ict -n 2 --method linear -q 2>err.txt
  imports "$PWD/ict/frame_0001.obj" 26719 26384 25836
  check "Blender: ICT frame with a UV layer and 25836 quads" '[ $? -eq 0 ]' "$(tail -c 600 blender.txt)"
  grep -F "frame_0001.obj:" blender.txt
else
  echo "$data absent: the ICT face import skipped"
fi
finish
