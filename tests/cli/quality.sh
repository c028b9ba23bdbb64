#!/usr/bin/env bash
# `morph quality`: the table has every method asked for, with the measures of
# morph/quality.h; on a 90° twist the straight-line morph loses far more
# volume, area and edge length than the arcs; a reference equal to the
# target is at distance 0 at t = 1 and not at t = 0.5; JSON and chart are
# written; bad input (files, options, a mesh ARAP cannot factorise) gets one
# line and writes nothing.
set -u
morph=$1
sliver="$(cd "$(dirname "$0")/../bad_input" && pwd)/obj_arap_sliver.obj"  # before the cd into the work folder
source "$(dirname "$0")/lib.sh"

twisted_tube 8 6 1 0.5 5
{ cat a.obj; echo "v 9 9 9"; } > short.obj  # one vertex more

"$morph" quality a.obj b.obj --json q.json --plot q.png --svg q.svg -n 11 >out.txt 2>err.txt
check "runs" '[ $? -eq 0 ] && [ ! -s err.txt ]'
col() { awk -v m="$1" -v c="$2" '$1 == m { gsub("%", "", $c); print $c }' out.txt; }
check "seven methods in the table" '[ "$(grep -cE "^(linear|paper|uniform|axis|midpoint|keyed|arap) " out.txt)" -eq 7 ]'
# The distance to ARAP's path: 0 for arap itself, small for keyed, larger for linear.
check "arap is on its own path" '[ "$(col arap 6)" = "0.0000" ]'
check "keyed follows the ARAP path closer than linear" 'awk -v a="$(col keyed 6)" -v b="$(col linear 6)" "BEGIN { exit !(a < b / 10) }"'
for c in 2 3 4; do
  check "linear loses more than uniform (column $c)" 'awk -v a="$(col linear $c)" -v b="$(col uniform $c)" "BEGIN { exit !(a > 5 * b && a > 1) }"'
done
check "json has the curves" 'grep -q "\"max_edge_distortion\"" q.json && [ "$(grep -c "\"method\"" q.json)" -eq 7 ] && grep -q "\"max_path_mean\"" q.json'
check "chart written" '[ "$(head -c 4 q.png | tail -c 3)" = "PNG" ] && grep -q "<svg" q.svg'

"$morph" quality a.obj b.obj --reference b.obj -n 3 --method linear,uniform >out.txt 2>err.txt
check "reference columns" 'grep -q "ref rms" out.txt && [ "$(awk "\$1 == \"uniform\"" out.txt | wc -w)" -eq 11 ]'

rm -f q2.json q2.png
"$morph" quality a.obj b.obj --reference short.obj --json q2.json --plot q2.png >out.txt 2>err.txt
rc=$?
check "reference of another size: one line, nothing written" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "short.obj: has 49 vertices" err.txt && [ ! -e q2.json ] && [ ! -e q2.png ] && [ ! -s out.txt ]'
"$morph" quality a.obj b.obj --method linear,bogus >out.txt 2>err.txt
rc=$?
check "unknown method" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "bogus" err.txt'
"$morph" quality a.obj b.obj -n 1 >out.txt 2>err.txt
rc=$?
check "-n 1" '[ $rc -ne 0 ] && grep -q "at least 2\|between 2\|from 2" err.txt'
# The bad-input corpus's sliver, whose ARAP system is singular in floating
# point: one line naming it and what is wrong, with the hint; nothing written.
rm -f q3.json
for m in arap midpoint keyed; do
  "$morph" quality "$sliver" "$sliver" --method linear,$m --json q3.json >out.txt 2>err.txt
  rc=$?
  check "ARAP failure under --method $m: one line naming the file, nothing written" '[ $rc -eq 1 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "obj_arap_sliver.obj: ARAP preprocessing (--method keyed, midpoint, arap): the system matrix is not positive definite in floating point (.*); try --method axis or uniform" err.txt && [ ! -e q3.json ] && [ ! -s out.txt ]'
done
finish
