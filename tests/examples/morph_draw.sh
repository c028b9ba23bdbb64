#!/usr/bin/env bash
# examples/morph_draw run as a user runs it, with --validate (the validation
# layer and synchronisation validation: any message is exit 1), three ways:
# with push descriptors, without (--no-push-descriptors: the library's
# descriptor sets, which the layer of Debian 12 tracks and push descriptors it
# does not), and with --staged-upload (the copies cmdUpload records on a
# discrete GPU). Its four frames (t = 0, 1/3, 2/3, 1), measured by png_stats:
# 320 × 240, 3 to 40 % of the pixels covered, at least 32 shades of red among
# them and jumps of more than 32 between neighbours at under 4 % of them (the
# normals' smooth lighting: 1.3 to 2.4 % measured; 5 to 13 % without the
# normals pass), consecutive frames differing in at least 2 % of the pixels,
# the bent end risen by at least 30 rows at t = 1 (the arm bends up, not down),
# and all three ways giving the same files. Where ../shared/data has it (else
# skipped with a line), the ICT face's neutral and jawOpen (26,719 vertices)
# given on the command line: clean, 10 to 60 % covered, 32 shades, the frames
# at t = 0 and 1 differing in 1 % of the pixels. Bad input: a missing mesh, a
# pair that does not match: one line naming the fault, exit 1, no picture;
# usage: exit 2.
#
#   morph_draw.sh MORPH_DRAW PNG_STATS OUT_DIR
#
# The pictures stay in OUT_DIR/push, OUT_DIR/sets, OUT_DIR/staged and
# OUT_DIR/face. Exit 77 (skip) without a Vulkan device, unless
# MORPH_REQUIRE_GPU is set.
set -u
draw=$1 stats=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
cd "$out"
pass=0 fail=0
check() {
  if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1$([ -s err.txt ] && echo " (stderr: $(head -c 600 err.txt))")"; fi
}

if ! "$draw" --validate -o push >log.txt 2>err.txt; then
  if grep -q "no Vulkan device" err.txt && [ -z "${MORPH_REQUIRE_GPU:-}" ]; then echo "skipped: $(cat err.txt)"; exit 77; fi
  echo "FAIL morph_draw --validate: $(head -c 2000 err.txt)"; exit 1
fi
cat log.txt
check "no validation message (push descriptors)" '[ ! -s err.txt ]'
check "descriptor sets: runs clean" '"$draw" --validate --no-push-descriptors -o sets >/dev/null 2>err.txt && [ ! -s err.txt ]'
check "staged upload: runs clean" '"$draw" --validate --staged-upload -o staged >/dev/null 2>err.txt && [ ! -s err.txt ]'
: >err.txt
check "four frames" '[ "$(ls push)" = "$(printf "frame_%s.png\n" 0 1 2 3)" ]'
check "all three give the same frames" '(for f in 0 1 2 3; do cmp -s push/frame_$f.png sets/frame_$f.png &&
  cmp -s push/frame_$f.png staged/frame_$f.png || exit 1; done)'
if "$stats" push/frame_{0,1,2,3}.png >stats.txt 2>err.txt; then
  cat stats.txt
  # FILE WIDTH HEIGHT COVERED SHADES TOP BOTTOM CHANGED JUMPS
  check "320 x 240" 'awk "\$2 != 320 || \$3 != 240 { bad = 1 } END { exit bad }" stats.txt'
  check "3 to 40 % covered" 'awk "\$4 < 0.03 * 76800 || \$4 > 0.40 * 76800 { bad = 1 } END { exit bad }" stats.txt'
  check "at least 32 shades (lit by the normals)" 'awk "\$5 < 32 { bad = 1 } END { exit bad }" stats.txt'
  check "smooth shading: jumps between neighbours at most 4 % of the covered pixels" 'awk "\$9 > 0.04 * \$4 { bad = 1 } END { exit bad }" stats.txt'
  check "consecutive frames differ in 2 % of the pixels" 'awk "NR > 1 && \$8 < 0.02 * 76800 { bad = 1 } END { exit bad }" stats.txt'
  check "the bent end rises by 30 rows" 'awk "NR == 1 { top = \$6 } NR == 4 && \$6 > top - 30 { bad = 1 } END { exit bad }" stats.txt'
else
  check "png_stats decodes the frames" false
fi

# Meshes given on the command line: the ICT face's neutral and jawOpen (26,719
# vertices) where ../shared/data has them.
data=${MORPH_SHARED_DATA:-$(dirname "$0")/../../../shared/data}/ict-facekit
if [ -f "$data/generic_neutral_mesh.obj" ]; then
  check "the ICT face: runs clean" '"$draw" --validate "$data/generic_neutral_mesh.obj" "$data/jawOpen.obj" -o face \
    >/dev/null 2>err.txt && [ ! -s err.txt ]'
  : >err.txt
  if "$stats" face/frame_{0,3}.png >face.txt 2>err.txt; then
    cat face.txt
    # (Its eyes, nostrils and lips make 4.6-5.7 % jumps: no smoothness bound here.)
    check "the face: 10 to 60 % covered, 32 shades, t = 1 differs in 1 % of the pixels" 'awk "\$4 < 0.10 * 76800 ||
      \$4 > 0.60 * 76800 || \$5 < 32 || (NR == 2 && \$8 < 0.01 * 76800) { bad = 1 } END { exit bad }" face.txt'
  else
    check "png_stats decodes the face's frames" false
  fi
else
  echo "$data absent: the ICT face skipped"
fi

# Bad input and usage.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >tri.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n' >quad.obj
"$draw" missing.obj tri.obj -o bad1 >/dev/null 2>err.txt
rc=$?
check "missing mesh: one line naming it, exit 1, no output" '[ $rc -eq 1 ] && [ "$(wc -l <err.txt)" -eq 1 ] && grep -q missing.obj err.txt && [ ! -e bad1 ]'
"$draw" tri.obj quad.obj -o bad2 >/dev/null 2>err.txt
rc=$?
check "meshes that do not match: one line, exit 1, no output" '[ $rc -eq 1 ] && [ "$(wc -l <err.txt)" -eq 1 ] && [ ! -e bad2 ]'
"$draw" tri.obj >/dev/null 2>err.txt
rc=$?
check "one mesh: usage, exit 2" '[ $rc -eq 2 ] && grep -q "^usage: morph_draw" err.txt'
"$draw" --frames 3 >/dev/null 2>err.txt
rc=$?
check "unknown option: usage, exit 2" '[ $rc -eq 2 ] && grep -q "^usage: morph_draw" err.txt'
: >err.txt
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
