#!/usr/bin/env bash
# `morph run … --gltf` in a real viewer: three.js's GLTFLoader in headless
# Chromium (Debian's chromium; three and playwright-core from npm, installed
# into BUILD/npm by `scripts/dev.sh test`) loads the export, plays its
# animation, and what it shows at mid-animation is compared with the engine's
# own t = 0.5 frame: the positions three.js computes (within the export's
# chord tolerance plus float error) and the silhouette in a screenshot (IoU),
# with negative controls (gltf_viewer.mjs); then an asset with a texture and
# nodes, glTF in -> glTF out (gltf_asset_viewer.mjs), and a rig's glTF
# (gltf_rig_viewer.mjs). The pictures stay in WORK for a
# person to look at. Without node, chromium or the npm tools this test skips
# (exit 77) — but under CI=true (or MORPH_REQUIRE_NPM=1) it fails instead.
#   gltf_viewer.sh MORPH NPM_DIR WORK
set -u
morph=$1
npm_dir=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
chromium=${MORPH_CHROMIUM:-/usr/bin/chromium}

. "$here/missing_tool.sh"
command -v node >/dev/null 2>&1 || missing "node is not installed"
[ -x "$chromium" ] || missing "chromium is not installed ($chromium; packages.txt lists it)"
for p in three playwright-core; do
  [ -f "$npm_dir/node_modules/$p/package.json" ] ||
    missing "$p is not in $npm_dir (scripts/dev.sh test installs it: npm install --prefix $npm_dir $p)"
done

rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1

# A pair with a real turn: the demo's capsule bent by 90° (1408 triangles),
# its first and last frames.
"$morph" demo -o demo > demo.txt 2>&1 || { cat demo.txt; echo "FAIL morph demo"; exit 1; }
from=demo/tongue/uniform/frame_0000.obj
to=demo/tongue/uniform/frame_0029.obj
# Three frames: t = 0, 0.5, 1 (frame_0001.obj is t = 0.5). The default
# tolerance (1e-3 of the diagonal), which gltf_viewer.mjs's bound assumes.
"$morph" run "$from" "$to" --method uniform --gltf morph.glb -o frames -n 3 > run.txt 2>&1 ||
  { cat run.txt; echo "FAIL morph run --gltf"; exit 1; }
cat run.txt
# The negative control: the straight-line morph of the same pair.
"$morph" run "$from" "$to" --method linear --gltf linear.glb -o frames_linear -n 3 -q ||
  { echo "FAIL morph run --method linear --gltf"; exit 1; }
# The same morph quantised (KHR_mesh_quantization), which three.js decodes.
"$morph" run "$from" "$to" --method uniform --gltf quantized.glb --gltf-quantize -q ||
  { echo "FAIL morph run --gltf-quantize"; exit 1; }
rm -rf demo frames_linear

# Viewed along y, across the bend (it is in XOZ), a little from the side.
timeout 240 node "$here/gltf_viewer.mjs" "$npm_dir/node_modules" "$here/gltf_viewer.html" "$work" morph.glb frames \
  0.2,-1,0.3 linear.glb quantized.glb
status=$?

# glTF in -> glTF out: gltf_asset_make.py's textured asset with nodes, its
# morph added by `morph run`, played by three.js with its own materials
# (gltf_asset_viewer.mjs: hierarchy, texture, attributes, both clips, the
# engine's frames, normals; the picture asset_t0.5.png stays in WORK).
python3 "$here/gltf_asset_make.py" asset.gltf || { echo "FAIL gltf_asset_make.py"; exit 1; }
"$morph" run asset.gltf --target bend --gltf asset_out.glb -o asset_frames -n 3 -q ||
  { echo "FAIL morph run asset.gltf --gltf"; exit 1; }
timeout 240 node "$here/gltf_asset_viewer.mjs" "$npm_dir/node_modules" "$here/gltf_viewer.html" "$work" asset_out.glb \
  asset_frames || status=1

# Rigs to glTF: the small rig of rig_tube.sh (keyed), its clip played by
# three.js against the rig's frames at every keyframe (gltf_rig_viewer.mjs,
# the bounds of gltf_rig_check.py).
mkdir -p rig && (cd rig && bash "$here/rig_tube.sh" &&
  printf 'time,twist,lift\n0,0,0\n0.5,1,0\n1.25,0,1\n2,0.5,0.25\n2.5,0.3,0.9\n' > w.csv &&
  "$morph" rig neutral.obj shapes/twist.obj shapes/lift.obj --weights w.csv -o frames --gltf rig.glb -q &&
  python3 "$here/gltf_rig_check.py" rig.glb frames > check.txt) || { echo "FAIL morph rig --gltf"; exit 1; }
timeout 240 node "$here/gltf_rig_viewer.mjs" "$npm_dir/node_modules" "$here/gltf_viewer.html" "$work" rig/rig.glb \
  rig/frames rig/check.txt || status=1
exit $status
