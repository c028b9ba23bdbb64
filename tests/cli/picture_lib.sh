# Shared by the picture tests (plot.sh, render.sh); source it after setting
# `morph` and `subcommand`. Makes a work folder (removed on exit) and cd's
# into it, writes a cube a.obj and the same cube turned by 90° about z
# ((x, y) → (−y, x)) as b.obj, and defines:
#   check NAME CONDITION   count a pass or print FAIL NAME
#   bytes FILE OFFSET COUNT  bytes as decimal numbers
#   u32 FILE OFFSET        big-endian 32-bit integer
#   is_png FILE            PNG signature and an IHDR chunk first
#   bad NAME EXPECTED ARGS…  `morph $subcommand ARGS…` fails: non-zero exit,
#                          one line on stderr containing EXPECTED, nothing on
#                          stdout, no out.* and no staging files left
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"  # the work folder, check, finish

cat > a.obj <<'OBJ'
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
OBJ
awk '/^v /{print "v", -$3, $2, $4; next} {print}' a.obj > b.obj

bytes() { od -An -tu1 -j "$2" -N "$3" "$1" | tr -s ' \n' ' ' | sed 's/^ //; s/ $//'; }
u32() { local b; read -r -a b <<< "$(bytes "$1" "$2" 4)"; echo $(( (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3] )); }
is_png() { [ "$(bytes "$1" 0 8)" = "137 80 78 71 13 10 26 10" ] && [ "$(bytes "$1" 12 4)" = "73 72 68 82" ]; }  # IHDR

bad() {
  local name=$1 expect=$2
  shift 2
  rm -f out.png out.svg
  "$morph" "$subcommand" "$@" >bad.out 2>bad.err
  local rc=$?
  check "$name: non-zero exit" '[ $rc -ne 0 ]'
  check "$name: one line on stderr naming it" '[ "$(wc -l < bad.err)" -eq 1 ] && grep -qF -- "$expect" bad.err'
  check "$name: nothing on stdout" '[ ! -s bad.out ]'
  check "$name: no picture" '[ -z "$(ls -A | grep -E "^out|\.tmp|morph-partial")" ]'
}
