#!/usr/bin/env bash
# `morph render`: a good pair gives a PNG of the requested size (signature,
# IHDR) with zero validation messages; `morph demo` draws render.png per case;
# bad input gives one line on stderr naming the file or option, a non-zero
# exit and no picture. Exit 77 (skip) when there is no Vulkan device, unless
# MORPH_REQUIRE_GPU is set. The picture's content is checked in
# tests/pictures/render_test.cpp.
set -u
morph=$1
subcommand=render
sliver="$(cd "$(dirname "$0")/../bad_input" && pwd)/obj_arap_sliver.obj"  # before the cd into the work folder
source "$(dirname "$0")/picture_lib.sh"

if ! "$morph" render a.obj b.obj -o r.png --validation >stdout 2>stderr; then
  if grep -q "no Vulkan device" stderr && [ -z "${MORPH_REQUIRE_GPU:-}" ]; then echo "skipped: $(cat stderr)"; exit 77; fi
  echo "FAIL render: $(cat stderr)"; exit 1
fi
check "nothing on stderr (no validation message)" '[ ! -s stderr ]'
check "one line on stdout naming the picture" '[ "$(wc -l < stdout)" -eq 1 ] && grep -q "r.png: 1280x860, 4 rows x 5 frames" stdout'
check "PNG, 1280x860 by default, RGB 8 bits" 'is_png r.png && [ "$(u32 r.png 16)" -eq 1280 ] && [ "$(u32 r.png 20)" -eq 860 ] && [ "$(bytes r.png 24 2)" = "8 2" ]'
check "--size, -n, --view, --method" '"$morph" render a.obj b.obj -o s.png --size 700x300 -n 3 --view front --method linear,uniform --validation -q 2>stderr && [ ! -s stderr ] && is_png s.png && [ "$(u32 s.png 16)" -eq 700 ] && [ "$(u32 s.png 20)" -eq 300 ]'
check "every view" '(for v in front side top iso; do "$morph" render a.obj b.obj -o v.png --view $v -q --size 640x400 || exit 1; done)'
check "nothing else written" '[ "$(ls -A | sort | tr "\n" " ")" = "a.obj b.obj r.png s.png stderr stdout v.png " ]'
check "help lists options with defaults" '"$morph" render --help > help && grep -q -- "--size TEXT=1280x860" help && grep -qF -- "-n,--frames INT:[2..16]=5" help && grep -qF -- "--view TEXT:{front,side,top,iso}=iso" help && grep -qF -- "--method LIST:{linear,paper,uniform,axis,midpoint,keyed,arap}=linear,paper,keyed,arap" help'
check "demo draws render.png per case" '"$morph" demo -q -o demo >/dev/null && (for c in rod cube tilted tongue; do is_png demo/$c/render.png && [ "$(u32 demo/$c/render.png 16)" -eq 960 ] || exit 1; done)'
rm -rf demo

# --title, the short default title (file names), --diff, and the bitmap font
# when DejaVu Sans is absent (one note on stderr, a picture all the same).
mkdir -p deep/folder && cp a.obj deep/folder/from.obj
check "--diff arap: the summary gives the largest distance" '"$morph" render deep/folder/from.obj b.obj -o d.png --method linear --diff arap --size 640x300 >stdout 2>stderr && [ ! -s stderr ] && grep -q "distance to arap up to 0\.[0-9]" stdout && is_png d.png'
check "--diff keyed against keyed: distance 0" '"$morph" render a.obj b.obj -o d.png --method keyed --diff keyed --size 640x300 >stdout && grep -q "distance to keyed up to 0, " stdout'
check "--title" '"$morph" render a.obj b.obj -o d.png --title "my morph" --size 640x300 -q 2>stderr && [ ! -s stderr ] && is_png d.png'
check "without the font: a note and the bitmap font" 'MORPH_FONT=/nonexistent/font.ttf "$morph" render a.obj b.obj -o f.png --size 640x300 >stdout 2>stderr && [ "$(wc -l < stderr)" -eq 1 ] && grep -q "/nonexistent/font.ttf: cannot open.*bitmap font" stderr && is_png f.png'
check "help lists --title and --diff" '"$morph" render --help | grep -q -- "--title" && "$morph" render --help | grep -q -- "--diff"'
rm -rf deep d.png f.png

# Bad input: one line naming the file or option, non-zero exit, no picture.
bad "missing file" "missing.obj" missing.obj b.obj -o out.png
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > tri.obj
bad "different vertex counts" "tri.obj" a.obj tri.obj -o out.png
printf 'v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n' > nan.obj
bad "NaN coordinate" "nan.obj" nan.obj nan.obj -o out.png
bad "output directory missing" "nodir/out.png" a.obj b.obj -o nodir/out.png
bad "unknown method" "'wobbly'" a.obj b.obj -o out.png --method linear,wobbly
bad "method twice" "'paper' is listed twice" a.obj b.obj -o out.png --method paper,paper
bad "empty method" "--method" a.obj b.obj -o out.png --method ""
bad "bad view" "--view" a.obj b.obj -o out.png --view back
bad "bad size" "--size" a.obj b.obj -o out.png --size 12x3
bad "size too small for the cells" "too small" a.obj b.obj -o out.png --size 170x8000 -n 16
bad "ARAP failure names FROM" "obj_arap_sliver.obj: ARAP preprocessing" "$sliver" "$sliver" -o out.png --method linear,arap
bad "too few frames" "--frames" a.obj b.obj -o out.png -n 1
bad "too many frames" "--frames" a.obj b.obj -o out.png -n 17
bad "bad planes" "--planes" a.obj b.obj -o out.png --planes 4
bad "bad normals" "--normals" a.obj b.obj -o out.png --normals nope
bad "no such Vulkan device" "no-such-device-xyz" a.obj b.obj -o out.png --vk-device no-such-device-xyz
bad "no second mesh" "a.obj: needs a second mesh" a.obj -o out.png
bad "unknown --diff method" "--diff: must be" a.obj b.obj -o out.png --diff curvy

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
