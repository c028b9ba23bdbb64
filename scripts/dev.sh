#!/usr/bin/env bash
# The project's two entry points, from a fresh clone on Debian 12:
#   scripts/dev.sh demo   install what is missing, build, run `morph demo`
#   scripts/dev.sh test   install what is missing, build, run the whole test suite
# Packages come from packages.txt (the one list). The build goes to ./build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${MORPH_BUILD_DIR:-$root/build}

install_packages() {
  local missing=() p
  for p in $(grep -v '^\s*#' "$root/packages.txt"); do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  echo "installing: ${missing[*]}"
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Test tools from the npm registry, into the build tree (never the source tree):
# the Khronos glTF Validator for tests/cli/gltf_validator.sh; three.js and
# playwright-core (which drives Debian's chromium: it downloads no browser) for
# tests/cli/gltf_viewer.sh. Pinned; quick (three packages, no dependencies,
# about 40 MB); skipped when already there. Without npm, or when the install
# fails, the tests that need them skip — or fail under CI=true.
npm_tools="gltf-validator@2.0.0-dev.3.10 three@0.187.0 playwright-core@1.66.0"
install_npm_tools() {
  local dir="$build_dir/npm" tool have=1
  for tool in $npm_tools; do
    grep -q "\"version\": \"${tool##*@}\"" "$dir/node_modules/${tool%@*}/package.json" 2>/dev/null || have=0
  done
  [ $have -eq 1 ] && return 0
  if ! command -v npm >/dev/null 2>&1; then
    echo "npm not found: the glTF validator and viewer tests will skip (or fail under CI=true)" >&2
    return 0
  fi
  mkdir -p "$dir"
  timeout 180 npm install --prefix "$dir" --no-audit --no-fund --loglevel=error --prefer-offline \
      --fetch-retries=1 --fetch-timeout=60000 $npm_tools >/dev/null ||
    echo "npm install $npm_tools failed: the glTF validator and viewer tests will skip (or fail under CI=true)" >&2
}

build() {
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j"$(nproc)"
}

case "${1:-}" in
  demo)
    install_packages
    build
    "$build_dir/tools/morph" demo -o "$build_dir/demo"
    ;;
  test)
    install_packages
    build
    install_npm_tools
    ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
    ;;
  build)
    install_packages
    build
    ;;
  *)
    echo "usage: scripts/dev.sh demo|test|build" >&2
    exit 2
    ;;
esac
