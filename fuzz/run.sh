#!/usr/bin/env bash
# Runs every fuzz target for a bounded time on its seed corpus and fails on any
# finding (a crash, a violated property, a sanitizer report, a leak, a timeout).
#   fuzz/run.sh BUILD_DIR [SECONDS_EACH] [TARGET…]
# BUILD_DIR: a Clang build with -DMORPH_BUILD_FUZZERS=ON (target morph_fuzzers).
# New inputs go to BUILD_DIR/fuzz-work/<target>/corpus (kept between runs, so a
# longer run continues where the last stopped); the seeds in
# fuzz/corpus/<target>/ and the matching files of tests/bad_input/ are only read. A finding is saved as
# BUILD_DIR/fuzz-work/<target>/crash-… (rerun it: BUILD_DIR/fuzz/fuzz_<target> FILE).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:?usage: fuzz/run.sh BUILD_DIR [SECONDS_EACH] [TARGET...]}
seconds=${2:-30}
shift $(( $# >= 2 ? 2 : 1 ))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(obj ply gltf plan weights)
status=0
for t in "${targets[@]}"; do
  exe=$build/fuzz/fuzz_$t
  [ -x "$exe" ] || { echo "fuzz/run.sh: $exe not built" >&2; exit 2; }
  work=$build/fuzz-work/$t
  mkdir -p "$work/corpus"
  # The bad-input corpus of the tests (tests/bad_input/) seeds the readers too.
  rm -rf "$work/bad-input" && mkdir -p "$work/bad-input"
  case $t in
    obj) exts="obj" ;; ply) exts="ply" ;; gltf) exts="gltf glb" ;; *) exts="" ;;
  esac
  for e in $exts; do cp "$here"/../tests/bad_input/*."$e" "$work/bad-input/" 2>/dev/null || true; done
  echo "== fuzz_$t: ${seconds}s"
  if ! "$exe" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$work/" "$work/corpus" "$here/corpus/$t" "$work/bad-input" </dev/null >"$work/log" 2>&1; then
    echo "fuzz_$t: FAILED (log: $work/log)" >&2
    tail -n 40 "$work/log" >&2
    status=1
  else
    grep -E '^(Done|stat::number_of_executed_units|stat::new_units_added)' "$work/log" || true
  fi
done
exit $status
