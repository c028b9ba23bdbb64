# Shared by obj_structure.sh and obj_blender.sh (source it inside the work
# folder): textured_pair writes in/a.obj, a flag of 4 × 3 unit quads in z = 0
# (vertex k = row·5 + column at (column, row, 0) with the colour (column/4,
# row/3, 0.5), vt k = (column/4, row/3), one vn, corners i/i/1), with mtllib, o, two groups, two materials and smoothing
# groups; in/b.obj, the same with rows 2 and 3 turned by 60° about the line
# y = 1.5; and in/flag.mtl with the materials red (Kd 0.8 0.1 0.1) and blue.
textured_pair() {
  mkdir -p in
  printf 'newmtl red\nKd 0.8 0.1 0.1\nnewmtl blue\nKd 0.1 0.1 0.8\n' > in/flag.mtl
  awk 'BEGIN {
    print "# a textured flag"; print "mtllib flag.mtl"; print "o flag"
    for (r = 0; r <= 3; r++) for (c = 0; c <= 4; c++) printf "v %d %d 0 %.6g %.6g 0.5\n", c, r, c / 4, r / 3
    for (r = 0; r <= 3; r++) for (c = 0; c <= 4; c++) printf "vt %.6g %.6g\n", c / 4, r / 3
    print "vn 0 0 1"
    for (r = 0; r < 3; r++) {
      if (r == 0) { print "g bottom"; print "usemtl red"; print "s 1" }
      if (r == 1) { print "g top"; print "usemtl blue"; print "s off" }
      for (c = 0; c < 4; c++) { a = r * 5 + c + 1; b = a + 1; d = a + 5; e = d + 1
        printf "f %d/%d/1 %d/%d/1 %d/%d/1 %d/%d/1\n", a, a, b, b, e, e, d, d } } }' > in/a.obj
  awk 'BEGIN { s = sin(atan2(0, -1) / 3); k = cos(atan2(0, -1) / 3) }
    /^v / { if ($3 > 1.5) printf "v %s %.7f %.7f\n", $2, 1.5 + ($3 - 1.5) * k, ($3 - 1.5) * s; else print; next }
    { print }' in/a.obj > in/b.obj
}
