# Shared by the command-line test scripts; source it after setting `morph`.
# Makes a work folder (removed on exit) and cd's into it, and defines:
#   check NAME CONDITION   count a pass, or print "FAIL NAME" (and stderr
#                          of the last command, if it left err.txt)
#   finish                 print the counts; exit status 0 only without a FAIL
#   usage_error NAME WANT COMMAND…
#                          checks that COMMAND exits 2 with one line on stderr
#                          holding WANT, and leaves no bad.glb and no bad/
#   twisted_tube SIDES RINGS SPACING TURNS ZREF
#                          writes a.obj, an open tube along z (rings of SIDES
#                          vertices on the unit circle, SPACING apart, joined
#                          by quads), and b.obj, the same with the ring at
#                          height z turned about z by TURNS·π·z/ZREF radians
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
check() {
  if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1${3:+ ($3)}$( [ -s err.txt ] && echo " (stderr: $(head -c 300 err.txt))")"; fi
}
finish() { echo "$pass passed, $fail failed"; [ "$fail" -eq 0 ]; }
usage_error() {
  local name=$1 want=$2; shift 2
  "$@" >out.txt 2>usage.txt
  local rc=$?
  check "$name" '[ $rc -eq 2 ] && [ "$(wc -l < usage.txt)" -eq 1 ] && grep -qF -- "$want" usage.txt && [ ! -e bad.glb ] && [ ! -e bad ]'
  [ "$(wc -l < usage.txt)" -eq 1 ] || cat usage.txt
}
twisted_tube() {
  awk -v n="$1" -v r="$2" -v dz="$3" 'BEGIN { pi = atan2(0, -1)
    for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j * dz }
    for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
      printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > a.obj
  awk -v turns="$4" -v zref="$5" 'BEGIN { pi = atan2(0, -1) } /^v / { t = turns * pi * $4 / zref
    printf "v %.6f %.6f %.6f\n", $2 * cos(t) - $3 * sin(t), $2 * sin(t) + $3 * cos(t), $4; next } { print }' a.obj > b.obj
}
