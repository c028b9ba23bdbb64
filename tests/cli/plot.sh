#!/usr/bin/env bash
# `morph plot`: a good pair gives a PNG (signature, IHDR size) and an SVG (one
# <polyline> per series, axis labels), for the default methods and for any
# --method list; bad input (files, options, an unknown method, an ARAP
# failure) gives one line on stderr naming the file or option, a non-zero exit
# and no picture.
set -u
morph=$1
subcommand=plot
sliver="$(cd "$(dirname "$0")/../bad_input" && pwd)/obj_arap_sliver.obj"  # before the cd into the work folder
source "$(dirname "$0")/picture_lib.sh"

check "plot exits 0" '"$morph" plot a.obj b.obj -o v.png --svg v.svg -n 21 >stdout 2>stderr'
check "nothing on stderr" '[ ! -s stderr ]'
check "one line on stdout" '[ "$(wc -l < stdout)" -eq 1 ] && grep -q "v.png" stdout'
check "PNG signature and IHDR" 'is_png v.png'
check "PNG is 960x600 by default" '[ "$(u32 v.png 16)" -eq 960 ] && [ "$(u32 v.png 20)" -eq 600 ]'
check "PNG is RGB, 8 bits" '[ "$(bytes v.png 24 2)" = "8 2" ]'
check "SVG is an svg" 'head -2 v.svg | grep -q "<svg "'
check "SVG: one polyline per series (4 methods + lerp)" '[ "$(grep -c "<polyline" v.svg)" -eq 5 ]'
check "SVG: every method in the legend" '(for m in linear paper keyed arap "lerp(V0, V1, t)"; do grep -q ">$m<" v.svg || exit 1; done)'
check "SVG: axis labels" 'grep -q ">t</text>" v.svg && grep -q ">volume, % of (V0 + V1)/2</text>" v.svg'
check "SVG: tick numbers" 'grep -q ">0.5</text>" v.svg && grep -q ">100</text>" v.svg'
check "linear loses half the volume, the circular methods none" 'grep -q "linear 50.00 %, paper 0.00 %, keyed 0.00 %, arap 0.00 %" stdout'
check "SVG: the default title names the files, not their folders" 'grep -q ">Volume over time: a.obj → b.obj<" v.svg && ! grep -q "$PWD" v.svg'
check "nothing else written" '[ "$(ls -A | sort | tr "\n" " ")" = "a.obj b.obj stderr stdout v.png v.svg " ]'

# --method: one polyline per method asked for (plus lerp), in the legend, and
# on stdout in that order. The cube turns rigidly, which midpoint and arap
# follow exactly (engine/src/arap/midpoint.h, arap.h): no volume lost.
check "--method all seven" '"$morph" plot a.obj b.obj -o all.png --svg all.svg -n 11 --method linear,paper,uniform,axis,midpoint,keyed,arap >all.out 2>all.err && [ ! -s all.err ]'
check "--method all seven: 7 + 1 polylines" '[ "$(grep -c "<polyline" all.svg)" -eq 8 ]'
check "--method all seven: every method in the legend" '(for m in linear paper uniform axis midpoint keyed arap; do grep -q ">$m<" all.svg || exit 1; done)'
check "--method all seven: midpoint and arap keep the volume" 'grep -q "linear 50.00 %, paper 0.00 %, uniform 0.00 %, axis 0.00 %, midpoint 0.00 %, keyed 0.00 %, arap 0.00 %" all.out'
check "--method arap,midpoint: two curves in that order" '"$morph" plot a.obj b.obj -o two.png --svg two.svg -n 5 --method arap,midpoint >two.out && [ "$(grep -c "<polyline" two.svg)" -eq 3 ] && grep -q "deviation arap 0.00 %, midpoint 0.00 %$" two.out && ! grep -q ">linear<" two.svg'
check "--method arap alone: no plane" '"$morph" plot a.obj b.obj -o one.png --svg one.svg -n 3 --method arap >one.out && [ "$(grep -c "<polyline" one.svg)" -eq 2 ] && grep -q "plane none" one.out'
rm -f all.* two.* one.*
check "help lists --method with its default" '"$morph" plot --help | grep -qF -- "--method LIST:{linear,paper,uniform,axis,midpoint,keyed,arap}=linear,paper,keyed,arap"'

check "--title" '"$morph" plot a.obj b.obj -o t.png --svg t.svg -n 5 --title "My volume chart" >/dev/null && grep -q ">My volume chart<" t.svg && ! grep -q ">Volume over time" t.svg' && rm -f t.png t.svg
long=$(printf 'a long title %.0s' $(seq 40))
check "a long --title is cut at its end with …" '"$morph" plot a.obj b.obj -o t.png --svg t.svg -n 5 --title "$long" >/dev/null && grep -q ">a long title a long title .*…</text>" t.svg && ! grep -qF ">$long<" t.svg' && rm -f t.png t.svg
check "--size" '"$morph" plot a.obj b.obj -o small.png --size 640x400 -n 5 >/dev/null && is_png small.png && [ "$(u32 small.png 16)" -eq 640 ] && [ "$(u32 small.png 20)" -eq 400 ] && [ ! -e small.svg ]'
check "help lists options with defaults" '"$morph" plot --help | grep -q -- "--size TEXT=960x600" && "$morph" plot --help | grep -qF -- "-n,--frames INT:[2..100000]=61"'

check "demo writes a picture pair per case" '"$morph" demo -q -o demo >/dev/null && (for c in rod cube tilted tongue; do is_png demo/$c/volume.png && [ "$(u32 demo/$c/volume.png 16)" -eq 960 ] && [ "$(grep -c "<polyline" demo/$c/volume.svg)" -eq 5 ] || exit 1; done)'
rm -rf demo

# Bad input: one line naming the file, non-zero exit, no picture.
bad "missing file" "missing.obj" missing.obj b.obj -o out.png --svg out.svg
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > tri.obj
bad "different vertex counts" "tri.obj" a.obj tri.obj -o out.png --svg out.svg
bad "SVG directory missing" "nodir/out.svg" a.obj b.obj -o out.png --svg nodir/out.svg
bad "PNG directory missing" "nodir/out.png" a.obj b.obj -o nodir/out.png
bad "bad size" "--size" a.obj b.obj -o out.png --size 12x3
bad "too few frames" "--frames" a.obj b.obj -o out.png -n 1
bad "unknown method" "'foo' is not linear, paper, uniform, axis, midpoint, keyed or arap" a.obj b.obj -o out.png --svg out.svg --method linear,foo
bad "repeated method" "'arap' is listed twice" a.obj b.obj -o out.png --method arap,arap
# ARAP cannot factorise the sliver of the bad-input corpus: one line naming it, no picture.
bad "ARAP failure names FROM" "obj_arap_sliver.obj: ARAP preprocessing" "$sliver" "$sliver" -o out.png --method linear,arap
bad "ARAP failure: the hint" "try --method axis or uniform" "$sliver" "$sliver" -o out.png --method midpoint

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
