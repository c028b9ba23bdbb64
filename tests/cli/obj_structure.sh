#!/usr/bin/env bash
# OBJ frames keep FROM's structure (docs/cli.md "Input meshes"): the polygons
# with their corners' vt, the vt lines, the groups, materials and smoothing
# groups as written, fresh normals (one per vertex) where FROM has vn, and
# mtllib names that reach FROM's .mtl from the frame folder; `morph rig`'s
# frames the same; a PLY FROM's quads and u v as vt. Then the ICT
# face of ../shared/data (skipped with a message when absent): every f and vt
# line of a frame is the neutral's own. Expected lines come from the inputs.
set -u
morph=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
. "$here/textured_pair.sh"
textured_pair

# The lines a frame must repeat: f (with vt, the normal index to become the
# vertex's), vt, and the statements, in order.
structure() { grep -E '^(f|vt|g|o|s|usemtl) ' "$1" | sed 's/[[:space:]]*$//'; }
structure in/a.obj | awk '/^f / { for (i = 2; i <= NF; i++) { split($i, c, "/"); $i = c[1] "/" c[2] "/" c[1] } } { print }' > want.txt

"$morph" run in/a.obj in/b.obj -o runs/out -n 3 -q 2>err.txt
check "run exits 0" '[ $? -eq 0 ]'
for k in 0 1 2; do
  f=runs/out/frame_000$k.obj
  check "frame $k: f, vt and statements as FROM's" 'structure $f | cmp -s - want.txt'
  check "frame $k: 20 v and 20 vn" '[ "$(grep -c "^v " $f)" -eq 20 ] && [ "$(grep -c "^vn " $f)" -eq 20 ]'
  check "frame $k: each v with FROM's colour" \
    'paste <(grep "^v " in/a.obj) <(grep "^v " $f) | awk "{ if (NF != 14 || (\$5 - \$12) ^ 2 + (\$6 - \$13) ^ 2 + (\$7 - \$14) ^ 2 > 1e-12) bad = 1 } END { exit bad || NR != 20 }"'
  check "frame $k: fresh normals of unit length" \
    'awk "/^vn / { l = sqrt(\$2 * \$2 + \$3 * \$3 + \$4 * \$4); if (l < 0.999999 || l > 1.000001) bad = 1 } END { exit bad }" $f'
  name=$(sed -n 's/^mtllib //p' $f)
  check "frame $k: its mtllib names in/flag.mtl from the frame folder" \
    '[ "$(cd runs/out && realpath -e "$name")" = "$(realpath in/flag.mtl)" ]' "mtllib $name"
done
# t = 0 is the flat flag: every normal exactly +z. t = 1: rows 2 and 3 are
# turned by 60° about x, so their quads face (0, -sin 60°, cos 60°).
check "frame 0: normals +z" '[ "$(grep "^vn " runs/out/frame_0000.obj | sort -u)" = "vn 0 0 1" ]'
check "frame 2: the turned top row faces (0, -0.866, 0.5)" \
  'sed -n "/^vn /p" runs/out/frame_0002.obj | sed -n 16,20p | awk "{ if (\$2 != 0 || (\$3 + 0.8660254) ^ 2 > 1e-12 || (\$4 - 0.5) ^ 2 > 1e-12) bad = 1 } END { exit bad }"'
check "report: 24 triangles morphed, 12 polygons and 20 vt written" \
  'grep -q "\"triangles\": 24," runs/out/report.json && grep -q "\"polygons\": 12," runs/out/report.json && grep -q "\"texcoords\": 20," runs/out/report.json'

# `morph rig` keeps the neutral's structure the same way.
printf 'b\n0\n0.5\n1\n' > w.csv
"$morph" rig in/a.obj in/b.obj --weights w.csv -o rigs/out -q 2>err.txt
check "rig exits 0" '[ $? -eq 0 ]'
for k in 0 2; do
  f=rigs/out/frame_000$k.obj
  check "rig frame $k: f, vt and statements as the neutral's" 'structure $f | cmp -s - want.txt'
  check "rig frame $k: 20 vn" '[ "$(grep -c "^vn " $f)" -eq 20 ]'
  name=$(sed -n 's/^mtllib //p' $f)
  check "rig frame $k: its mtllib names in/flag.mtl" \
    '[ "$(cd rigs/out && realpath -e "$name")" = "$(realpath in/flag.mtl)" ]' "mtllib $name"
done
check "rig report: 12 polygons written" 'grep -q "\"polygons\": 12," rigs/out/report.json'

# A FROM without vt or vn: its quads, and no vt or vn lines.
grep -v "^vt\|^vn" in/a.obj | sed 's|/[0-9]*/1||g' > plain.obj
"$morph" run plain.obj in/b.obj -o plain -n 2 -q 2>err.txt
check "plain FROM: quads without vt or vn" \
  '[ "$(grep -c "^f [0-9]* [0-9]* [0-9]* [0-9]*$" plain/frame_0001.obj)" -eq 12 ] && ! grep -q "^v[tn] " plain/frame_0001.obj'
rm -f err.txt

# A PLY FROM (the flag with u v and an extra property) with --frame-format
# obj: its quads, and one vt per vertex (its u v) named by each corner.
to_ply() {
  awk '/^v / { v[++nv] = $2 " " $3 " " $4 } /^vt / { t[++nt] = $2 " " $3 }
    /^f / { line = "4"; for (i = 2; i <= 5; i++) { split($i, c, "/"); line = line " " (c[1] - 1) }; f[++nf] = line }
    END { print "ply"; print "format ascii 1.0"; print "element vertex " nv
      print "property float x"; print "property float y"; print "property float z"
      print "property float u"; print "property float v"; print "property uchar alpha"
      print "element face " nf; print "property list uchar int vertex_indices"; print "end_header"
      for (i = 1; i <= nv; i++) print v[i], t[i], 255; for (i = 1; i <= nf; i++) print f[i] }' "$1" > "$2"
}
to_ply in/a.obj a.ply
to_ply in/b.obj b.ply
"$morph" run a.ply b.ply -o plyout -n 2 -q --frame-format obj 2>err.txt
check "PLY FROM: 12 quads, corners k/k" \
  '[ "$(grep -cE "^f ([0-9]+)/\1 ([0-9]+)/\2 ([0-9]+)/\3 ([0-9]+)/\4$" plyout/frame_0001.obj)" -eq 12 ]'
check "PLY FROM: the vt of each vertex its u v" \
  'paste <(grep "^vt " in/a.obj) <(grep "^vt " plyout/frame_0001.obj) | awk "{ if ((\$2 - \$5) ^ 2 + (\$3 - \$6) ^ 2 > 1e-12) bad = 1 } END { exit bad || NR != 20 }"'
rm -f err.txt

data=${MORPH_SHARED_DATA:-$here/../../../shared/data}/ict-facekit
if [ -f "$data/generic_neutral_mesh.obj" ]; then
  "$morph" run "$data/generic_neutral_mesh.obj" "$data/jawOpen.obj" -o ict -n 2 --method linear -q 2>err.txt
  check "ICT run exits 0" '[ $? -eq 0 ]'
  check "ICT frame: the neutral's f, vt and usemtl lines" \
    'cmp -s <(structure ict/frame_0001.obj) <(structure "$data/generic_neutral_mesh.obj")'
  check "ICT frame: 26384 polygons, 25836 of them quads, 28911 vt (SOURCE.md)" \
    '[ "$(grep -c "^f " ict/frame_0001.obj)" -eq 26384 ] && [ "$(grep -cE "^f( [^ ]+){4}$" ict/frame_0001.obj)" -eq 25836 ] && [ "$(grep -c "^vt " ict/frame_0001.obj)" -eq 28911 ]'
  name=$(sed -n 's/^mtllib //p' ict/frame_0001.obj)
  check "ICT frame: mtllib names the neutral's ICTFaceModelMaterial.mtl" \
    '[ "$(cd ict && realpath -m "$name")" = "$(realpath -m "$data/ICTFaceModelMaterial.mtl")" ]' "mtllib $name"
  check "ICT report: 52220 triangles morphed, 26384 polygons written" \
    'grep -q "\"triangles\": 52220," ict/report.json && grep -q "\"polygons\": 26384," ict/report.json'
  printf 'jawOpen\n0.5\n' > ict.csv
  "$morph" rig "$data/generic_neutral_mesh.obj" "$data/jawOpen.obj" --weights ict.csv -o ictrig --method linear -q \
    2>err.txt
  check "ICT rig frame: the neutral's f, vt and usemtl lines" \
    'cmp -s <(structure ictrig/frame_0000.obj) <(structure "$data/generic_neutral_mesh.obj")'
else
  echo "$data absent: the ICT face checks skipped"
fi
finish
