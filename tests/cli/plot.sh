#!/usr/bin/env bash
# `morph plot`: a good pair gives a PNG (signature, IHDR size) and an SVG (one
# <polyline> per series, axis labels); bad input gives one line on stderr
# naming the file, a non-zero exit and no picture.
set -u
morph=$1
subcommand=plot
source "$(dirname "$0")/picture_lib.sh"

check "plot exits 0" '"$morph" plot a.obj b.obj -o v.png --svg v.svg -n 21 >stdout 2>stderr'
check "nothing on stderr" '[ ! -s stderr ]'
check "one line on stdout" '[ "$(wc -l < stdout)" -eq 1 ] && grep -q "v.png" stdout'
check "PNG signature and IHDR" 'is_png v.png'
check "PNG is 960x600 by default" '[ "$(u32 v.png 16)" -eq 960 ] && [ "$(u32 v.png 20)" -eq 600 ]'
check "PNG is RGB, 8 bits" '[ "$(bytes v.png 24 2)" = "8 2" ]'
check "SVG is an svg" 'head -2 v.svg | grep -q "<svg "'
check "SVG: one polyline per series (4 methods + lerp)" '[ "$(grep -c "<polyline" v.svg)" -eq 5 ]'
check "SVG: every method in the legend" '(for m in linear paper uniform axis "lerp(V0, V1, t)"; do grep -q ">$m<" v.svg || exit 1; done)'
check "SVG: axis labels" 'grep -q ">t</text>" v.svg && grep -q ">volume, % of (V0 + V1)/2</text>" v.svg'
check "SVG: tick numbers" 'grep -q ">0.5</text>" v.svg && grep -q ">100</text>" v.svg'
check "linear loses half the volume, the circular methods none" 'grep -q "linear 50.00 %, paper 0.00 %, uniform 0.00 %, axis 0.00 %" stdout'
check "nothing else written" '[ "$(ls -A | sort | tr "\n" " ")" = "a.obj b.obj stderr stdout v.png v.svg " ]'

check "--size" '"$morph" plot a.obj b.obj -o small.png --size 640x400 -n 5 >/dev/null && is_png small.png && [ "$(u32 small.png 16)" -eq 640 ] && [ "$(u32 small.png 20)" -eq 400 ] && [ ! -e small.svg ]'
check "help lists options with defaults" '"$morph" plot --help | grep -q -- "--size TEXT=960x600" && "$morph" plot --help | grep -q -- "-n,--frames INT=61"'

check "demo writes a picture pair per case" '"$morph" demo -q -o demo >/dev/null && (for c in rod cube tilted tongue; do is_png demo/$c/volume.png && [ "$(u32 demo/$c/volume.png 16)" -eq 960 ] && [ "$(grep -c "<polyline" demo/$c/volume.svg)" -eq 5 ] || exit 1; done)'
rm -rf demo

# Bad input: one line naming the file, non-zero exit, no picture.
bad "missing file" "missing.obj" missing.obj b.obj -o out.png --svg out.svg
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > tri.obj
bad "different vertex counts" "tri.obj" a.obj tri.obj -o out.png --svg out.svg
bad "SVG directory missing" "nodir/out.svg" a.obj b.obj -o out.png --svg nodir/out.svg
bad "PNG directory missing" "nodir/out.png" a.obj b.obj -o nodir/out.png
bad "bad size" "--size" a.obj b.obj -o out.png --size 12x3
bad "too few frames" "-n" a.obj b.obj -o out.png -n 1

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
