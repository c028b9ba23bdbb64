#!/usr/bin/env bash
# examples/morph_crowd run as a user runs it, with --validate (the validation
# layer and synchronisation validation: any message is exit 1): 64 members of
# one morph, each at its own t, evaluated by one instance call per frame into
# a float3 vertex buffer and drawn. Its four frames, measured by png_stats:
# 320 × 240, 3 to 40 % of the pixels covered (measured: 6.8–6.9 %), at least
# 32 shades among them (flat-lit faces: 72 measured), consecutive frames
# differing in at least 2 % of the pixels (the wave moves: 7.9–8.2 %
# measured). Bad input: one line, exit 1, no picture; usage: exit 2.
#
#   morph_crowd.sh MORPH_CROWD PNG_STATS OUT_DIR
#
# Exit 77 (skip) without a Vulkan device, unless MORPH_REQUIRE_GPU is set.
set -u
crowd=$1 stats=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
cd "$out"
pass=0 fail=0
check() {
  if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1$([ -s err.txt ] && echo " (stderr: $(head -c 600 err.txt))")"; fi
}

if ! "$crowd" --validate -o frames >log.txt 2>err.txt; then
  if grep -q "no Vulkan device" err.txt && [ -z "${MORPH_REQUIRE_GPU:-}" ]; then echo "skipped: $(cat err.txt)"; exit 77; fi
  echo "FAIL morph_crowd --validate: $(head -c 2000 err.txt)"; exit 1
fi
cat log.txt
check "no validation message" '[ ! -s err.txt ]'
check "64 members in one dispatch per frame" 'grep -q "4 frames of 64 members x 206 vertices (keyed) in one dispatch each" log.txt'
check "four frames" '[ "$(ls frames)" = "$(printf "frame_%s.png\n" 0 1 2 3)" ]'
if "$stats" frames/frame_{0,1,2,3}.png >stats.txt 2>err.txt; then
  cat stats.txt
  # FILE WIDTH HEIGHT COVERED SHADES TOP BOTTOM CHANGED JUMPS
  check "320 x 240" 'awk "\$2 != 320 || \$3 != 240 { bad = 1 } END { exit bad }" stats.txt'
  check "3 to 40 % covered" 'awk "\$4 < 0.03 * 76800 || \$4 > 0.40 * 76800 { bad = 1 } END { exit bad }" stats.txt'
  check "at least 32 shades" 'awk "\$5 < 32 { bad = 1 } END { exit bad }" stats.txt'
  check "consecutive frames differ in 2 % of the pixels" 'awk "NR > 1 && \$8 < 0.02 * 76800 { bad = 1 } END { exit bad }" stats.txt'
else
  check "png_stats decodes the frames" false
fi

printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >tri.obj
"$crowd" missing.obj tri.obj -o bad >/dev/null 2>err.txt
rc=$?
check "missing mesh: one line naming it, exit 1, no output" '[ $rc -eq 1 ] && [ "$(wc -l <err.txt)" -eq 1 ] && grep -q missing.obj err.txt && [ ! -e bad ]'
"$crowd" tri.obj >/dev/null 2>err.txt
rc=$?
check "one mesh: usage, exit 2" '[ $rc -eq 2 ] && grep -q "^usage: morph_crowd" err.txt'
: >err.txt
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
