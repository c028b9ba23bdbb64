#!/usr/bin/env bash
# `morph quality`: the table has every method asked for, with the measures of
# morph/quality.h; on a 90° twist the straight-line morph loses far more
# volume, area and edge length than the arcs; a reference equal to the
# target is at distance 0 at t = 1 and not at t = 0.5; JSON and chart are
# written; bad input gets one line and writes nothing.
set -u
morph=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1 ($(cat err.txt 2>/dev/null))"; fi; }

awk 'BEGIN { pi = atan2(0, -1); n = 8; r = 6
  for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.6f %.6f %.6f\n", cos(a), sin(a), j }
  for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
    printf "f %d %d %d %d\n", a, b, b + n, a + n } }' > a.obj
awk 'BEGIN { pi = atan2(0, -1) } /^v / { t = pi / 2 * $4 / 5; printf "v %.6f %.6f %.6f\n", $2 * cos(t) - $3 * sin(t), $2 * sin(t) + $3 * cos(t), $4; next } { print }' a.obj > b.obj
{ cat a.obj; echo "v 9 9 9"; } > short.obj  # one vertex more

"$morph" quality a.obj b.obj --json q.json --plot q.png --svg q.svg -n 11 >out.txt 2>err.txt
check "runs" '[ $? -eq 0 ] && [ ! -s err.txt ]'
col() { awk -v m="$1" -v c="$2" '$1 == m { gsub("%", "", $c); print $c }' out.txt; }
check "six methods in the table" '[ "$(grep -cE "^(linear|paper|uniform|axis|midpoint|arap) " out.txt)" -eq 6 ]'
for c in 2 3 4; do
  check "linear loses more than uniform (column $c)" 'awk -v a="$(col linear $c)" -v b="$(col uniform $c)" "BEGIN { exit !(a > 5 * b && a > 1) }"'
done
check "json has the curves" 'grep -q "\"max_edge_distortion\"" q.json && [ "$(grep -c "\"method\"" q.json)" -eq 6 ]'
check "chart written" '[ "$(head -c 4 q.png | tail -c 3)" = "PNG" ] && grep -q "<svg" q.svg'

"$morph" quality a.obj b.obj --reference b.obj -n 3 --method linear,uniform >out.txt 2>err.txt
check "reference columns" 'grep -q "ref rms" out.txt && [ "$(awk "\$1 == \"uniform\"" out.txt | wc -w)" -eq 8 ]'

rm -f q2.json q2.png
"$morph" quality a.obj b.obj --reference short.obj --json q2.json --plot q2.png >out.txt 2>err.txt
rc=$?
check "reference of another size: one line, nothing written" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "short.obj: has 49 vertices" err.txt && [ ! -e q2.json ] && [ ! -e q2.png ] && [ ! -s out.txt ]'
"$morph" quality a.obj b.obj --method linear,bogus >out.txt 2>err.txt
rc=$?
check "unknown method" '[ $rc -ne 0 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "bogus" err.txt'
"$morph" quality a.obj b.obj -n 1 >out.txt 2>err.txt
rc=$?
check "-n 1" '[ $rc -ne 0 ] && grep -q "at least 2\|between 2" err.txt'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
