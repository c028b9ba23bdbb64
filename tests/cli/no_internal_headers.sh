#!/usr/bin/env bash
# tools/ (the morph command, the pictures, the shapes) calls the engine through
# its public headers (engine/include/morph/) only: no file under tools/ may
# include a header of engine/src/ (stages/, paper/, axis/, arap/, regions/),
# and no CMake file there may link morph_engine_internal, whose include path
# would make them reachable. Each offence is printed as FILE:LINE: WHAT.
# First checks itself on a small tree with one offence of each kind.
# Usage: no_internal_headers.sh SOURCE_DIR
set -u
root=${1:?usage: no_internal_headers.sh SOURCE_DIR}

# scan ROOT: prints ROOT-relative FILE:LINE: WHAT per offence; fails only
# when ROOT has no engine headers to look for.
scan() {
  local root=$1 hit file rest line text inc h bad
  local include_re='^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]([^">]*)'
  local -a internal
  mapfile -t internal < <(cd "$root/engine/src" 2>/dev/null && find . -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.inl' \) |
                          sed 's|^\./||' | sort)
  if [ ${#internal[@]} -eq 0 ]; then
    echo "$root/engine/src: no headers found (is SOURCE_DIR the project's root?)"
    return 1
  fi
  while IFS= read -r hit; do
    file=${hit%%:*} rest=${hit#*:}
    line=${rest%%:*} text=${rest#*:}
    [[ $text =~ $include_re ]] || continue
    inc=${BASH_REMATCH[1]}
    bad=""
    case "$inc" in engine/src/* | */engine/src/*) bad=${inc##*engine/src/} ;; esac
    for h in "${internal[@]}"; do
      if [ "$inc" = "$h" ] || [[ "$inc" == */"$h" ]]; then bad=$h; break; fi
    done
    if [ -n "$bad" ]; then
      echo "$file:$line: includes \"$inc\", the engine-internal header engine/src/$bad (use engine/include/morph/)"
    fi
  done < <(cd "$root" && grep -rnIE '^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]' tools)
  while IFS= read -r hit; do
    file=${hit%%:*} rest=${hit#*:}
    echo "$file:${rest%%:*}: links morph_engine_internal (the engine's internal headers)"
  done < <(cd "$root" && grep -rnI 'morph_engine_internal' tools --include=CMakeLists.txt --include='*.cmake')
  return 0
}

# The check checked: three offences in a made-up tree, none in its clean file.
self=$(mktemp -d)
trap 'rm -rf "$self"' EXIT
mkdir -p "$self/engine/src/stages" "$self/tools/cli"
touch "$self/engine/src/stages/volume.h"
printf '#include "morph/mesh.h"\n#include "volume_chart.h"\n' > "$self/tools/cli/clean.cpp"
printf '// a comment\n#include "stages/volume.h"\n  #  include <../../engine/src/stages/volume.h>\n' > "$self/tools/cli/bad.cpp"
printf 'target_link_libraries(x PRIVATE morph_engine_internal)\n' > "$self/tools/cli/CMakeLists.txt"
expected='tools/cli/CMakeLists.txt:1: links morph_engine_internal (the engine'"'"'s internal headers)
tools/cli/bad.cpp:2: includes "stages/volume.h", the engine-internal header engine/src/stages/volume.h (use engine/include/morph/)
tools/cli/bad.cpp:3: includes "../../engine/src/stages/volume.h", the engine-internal header engine/src/stages/volume.h (use engine/include/morph/)'
got=$(scan "$self" | sort)
if [ "$got" != "$expected" ]; then
  printf 'FAIL: the check itself: on a made-up tree it printed\n%s\ninstead of\n%s\n' "$got" "$expected"
  exit 1
fi

found=$(scan "$root") || { echo "FAIL: $found"; exit 1; }
if [ -n "$found" ]; then
  echo "$found"
  echo "FAIL: $(wc -l <<<"$found") engine-internal include(s) or link(s) under tools/"
  exit 1
fi
echo "tools/ includes no engine-internal header"
