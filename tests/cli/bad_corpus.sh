#!/usr/bin/env bash
# The bad-input corpus (tests/bad_input/, made by make_corpus.py there): each
# NAME.expect beside its input says how `morph run` must end —
#   fail: TEXT  exit ≠ 0, one line on stderr naming NAME and containing TEXT,
#               nothing on stdout, no output directory;
#   ok: K=V …   exit 0 and report.json has those top-level values.
# Then (with --huge; ctest cli.huge_mesh) a generated case too large to keep
# as a file: 10^7 triangles.
set -u
morph=$1
mode=${2:-corpus}
corpus=$(cd "$(dirname "$0")/../bad_input" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0 cases=0

[ "$mode" = "--huge" ] && shopt -s nullglob && corpus_glob=() || corpus_glob=("$corpus"/*.expect)
for e in "${corpus_glob[@]}"; do
  name=$(basename "$e" .expect)
  args=$(sed -n 's/^run: //p' "$e")
  outcome=$(grep -E '^(fail|ok):' "$e")
  cases=$((cases + 1))
  # {} is the case's file; other words naming files of the corpus get its path.
  argv=()
  for a in $args; do
    if [ "$a" = "{}" ]; then argv+=("$corpus/$name");
    elif [ -e "$corpus/$a" ]; then argv+=("$corpus/$a");
    else argv+=("$a"); fi
  done
  rm -rf out
  "$morph" run "${argv[@]}" -o out -n 3 >stdout 2>stderr
  rc=$?
  case $outcome in
    fail:*)
      want=${outcome#fail: }
      if [ $rc -ne 0 ] && [ "$(wc -l < stderr)" -eq 1 ] && grep -qF -- "$want" stderr && grep -qF -- "$name" stderr \
         && [ ! -s stdout ] && [ ! -e out ]; then
        pass=$((pass + 1))
      else
        fail=$((fail + 1)); echo "FAIL $name (want '$want'): rc=$rc stderr=$(head -c 400 stderr) out=$(ls -A out 2>/dev/null | tr '\n' ' ')"
      fi ;;
    ok:*)
      bad=""
      [ $rc -eq 0 ] || bad="rc=$rc stderr=$(head -c 400 stderr)"
      for kv in ${outcome#ok: }; do
        k=${kv%%=*} v=${kv#*=}
        grep -qE "^  \"$k\": $v,?\$" out/report.json 2>/dev/null || bad="$bad; report.json lacks \"$k\": $v"
      done
      # Every written position is finite.
      if [ -z "$bad" ] && grep -qiE '^v .*(nan|inf)' out/frame_*.obj; then bad="non-finite positions in the frames"; fi
      if [ -z "$bad" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $name: $bad"; fi ;;
    *) fail=$((fail + 1)); echo "FAIL $name: $e has no fail: or ok: line" ;;
  esac
done
[ "$mode" = "--huge" ] || [ $cases -ge 35 ] || { echo "FAIL: only $cases cases found in $corpus"; fail=$((fail + 1)); }

# 10^7 triangles, generated: 2237 rings of 2237 vertices joined into a tube
# (5,004,169 vertices, 10,003,864 triangles), turned 30° about its axis. Valid;
# the run must succeed and report the counts. Skipped with a message when the
# machine has less than 16 GiB of memory.
mem_kib=$(awk '/MemTotal/ { print $2 }' /proc/meminfo)
if [ "$mode" != "--huge" ]; then
  :
elif [ "$mem_kib" -ge $((16 * 1024 * 1024)) ]; then
  awk 'BEGIN { pi = atan2(0, -1); n = 2237; r = 2237
    for (j = 0; j < r; j++) for (i = 0; i < n; i++) { a = 2 * pi * i / n; printf "v %.5f %.5f %.5f\n", cos(a), sin(a), j / 100 }
    for (j = 0; j < r - 1; j++) for (i = 0; i < n; i++) { a = j * n + i + 1; b = j * n + (i + 1) % n + 1
      printf "f %d %d %d\nf %d %d %d\n", a, b, b + n, a, b + n, a + n } }' > huge.obj
  awk 'BEGIN { c = cos(atan2(0, -1) / 6); s = sin(atan2(0, -1) / 6) } /^v / { printf "v %.5f %.5f %s\n", $2 * c - $3 * s, $2 * s + $3 * c, $4; next } { print }' huge.obj > huge_turned.obj
  rm -rf out
  "$morph" run huge.obj huge_turned.obj -o out -n 2 --planes 3 --method uniform -q 2>stderr
  rc=$?
  if [ $rc -eq 0 ] && grep -qE '^  "triangles": 10003864,' out/report.json && grep -qE '^  "vertices": 5004169,' out/report.json; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL 10^7 triangles: rc=$rc $(head -c 400 stderr) $(grep -E '"(vertices|triangles)"' out/report.json 2>/dev/null)"
  fi
  rm -rf out huge.obj huge_turned.obj
else
  echo "skipped the 10^7-triangle case: less than 16 GiB of memory"; exit 77
fi

echo "$pass passed, $fail failed ($cases corpus cases)"
[ $fail -eq 0 ]
