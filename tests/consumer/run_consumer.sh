#!/usr/bin/env bash
# Builds and runs the consumer project (tests/consumer) the way a user would,
# for the ctest tests of label "install" (tests/CMakeLists.txt):
#
#   run_consumer.sh mode=install|subdir work=DIR source=MORPH_SOURCE_DIR
#                   build=MORPH_BUILD_DIR cmake=CMAKE generator=GEN
#                   [make=PROGRAM] [cc=C_COMPILER] [cxx=CXX_COMPILER]
#                   [config=BUILD_TYPE] [nm=NM] [prefix_path=LIST] [toolchain=FILE]
#
# mode=install: `cmake --install` of the morph build tree BUILD into WORK/prefix,
#   checks what was installed (morphConfig.cmake; no SPIR-V, no volk, no
#   morph_vk_util; no global vk* symbol in libmorph_vk.a), then configures
#   the consumer with CMAKE_PREFIX_PATH=WORK/prefix (find_package(morph)),
#   and the example examples/morph_draw as its own project the same way
#   (WORK/morph_draw), built and, once the consumer has passed, run with
#   --validate (its four frames into WORK/morph_draw/frames), and
#   examples/morph_crowd the same way (WORK/morph_crowd).
# mode=subdir: configures the consumer with -DMORPH_SOURCE_DIR=SOURCE
#   (add_subdirectory; the engine is compiled again, inside the consumer).
# Both build with 2 jobs, also morph_readme_example (the README's embedding
# example: failing to compile or link it fails the test), and run the
# consumer, whose exit status is this script's: 0 pass, 77 no Vulkan device
# (skip; the consumer itself fails instead when MORPH_REQUIRE_GPU is set),
# anything else a failure.
set -euo pipefail

mode= work= source= build= cmake=cmake generator= make= cc= cxx= config=Release nm=nm prefix_path= toolchain=
for arg in "$@"; do
  case $arg in
    mode=*) mode=${arg#*=} ;;
    work=*) work=${arg#*=} ;;
    source=*) source=${arg#*=} ;;
    build=*) build=${arg#*=} ;;
    cmake=*) cmake=${arg#*=} ;;
    generator=*) generator=${arg#*=} ;;
    make=*) make=${arg#*=} ;;
    cc=*) cc=${arg#*=} ;;
    cxx=*) cxx=${arg#*=} ;;
    config=*) config=${arg#*=} ;;
    nm=*) nm=${arg#*=} ;;
    prefix_path=*) prefix_path=${arg#*=} ;;
    toolchain=*) toolchain=${arg#*=} ;;
    *) echo "run_consumer.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done
[ -n "$mode" ] && [ -n "$work" ] && [ -n "$source" ] || { echo "run_consumer.sh: mode, work and source are required" >&2; exit 2; }
[ -n "$config" ] || config=Release

die() { echo "run_consumer.sh ($mode): $*" >&2; exit 1; }
# step NAME COMMAND…: runs it with its output in WORK/NAME.log, shown on failure.
step() {
  local name=$1 start=$SECONDS
  shift
  if ! "$@" >"$work/$name.log" 2>&1; then
    tail -n 60 "$work/$name.log" >&2
    die "$name failed: $*"
  fi
  echo "$name: $((SECONDS - start)) s"
}

rm -rf "$work"
mkdir -p "$work"
args=(-S "$source/tests/consumer" -B "$work/build" -DCMAKE_BUILD_TYPE="$config")
[ -n "$generator" ] && args+=(-G "$generator")
[ -n "$make" ] && args+=(-DCMAKE_MAKE_PROGRAM="$make")
[ -n "$cc" ] && args+=(-DCMAKE_C_COMPILER="$cc")
[ -n "$cxx" ] && args+=(-DCMAKE_CXX_COMPILER="$cxx")
[ -n "$toolchain" ] && args+=(-DCMAKE_TOOLCHAIN_FILE="$toolchain")
# The README whose embedding example the consumer compiles (readme_example.cmake).
args+=(-DMORPH_README="$source/README.md")

case $mode in
  install)
    [ -n "$build" ] || die "build= is required"
    prefix=$work/prefix
    step install "$cmake" --install "$build" --prefix "$prefix" --config "$config"
    # What must and must not be there.
    [ -n "$(find "$prefix" -name morphConfig.cmake)" ] || die "no morphConfig.cmake under $prefix"
    [ -n "$(find "$prefix" -path '*/morph/vk/embed.h')" ] || die "no morph/vk/embed.h under $prefix"
    [ -x "$prefix/bin/morph" ] || die "no executable bin/morph under $prefix"
    "$prefix/bin/morph" --version | grep -q "^morph [0-9]" || die "the installed morph does not run: $("$prefix/bin/morph" --version 2>&1)"
    bad=$(find "$prefix" \( -name '*.spv' -o -iname '*volk*' -o -name '*morph_vk_util*' \))
    [ -z "$bad" ] || die "installed but should not be: $bad"
    libs=$(find "$prefix" -name 'libmorph_vk.a')
    [ "$(echo "$libs" | grep -c .)" = 1 ] || die "expected one libmorph_vk.a under $prefix, found: '$libs'"
    syms=$("$nm" "$libs" | grep -E ' [A-Zvw] vk[A-Z]' || true)
    [ -z "$syms" ] || die "libmorph_vk.a has global vk* symbols:"$'\n'"$syms"
    syms=$(find "$prefix" -name '*.a' -exec "$nm" {} + | grep -iE ' [A-Zvw] _?volk' || true)
    [ -z "$syms" ] || die "installed libraries have volk symbols:"$'\n'"$syms"
    echo "installed tree: no SPIR-V, no volk, no global vk* symbol in $(basename "$libs")"
    # The Python module, where the build has one (docs/python.md "Install"):
    # installed with its stub, importable from there, exporting no volk symbol.
    if compgen -G "$build/python/morph.cpython-*.so" >/dev/null; then
      module=$(find "$prefix" -name 'morph.cpython-*.so')
      [ "$(echo "$module" | grep -c .)" = 1 ] || die "expected one Python module under $prefix, found: '$module'"
      [ -f "$(dirname "$module")/morph.pyi" ] || die "no morph.pyi beside $module"
      syms=$("$nm" -D --defined-only "$module" | grep -iE ' (vk|volk)[A-Z]' || true)
      [ -z "$syms" ] || die "the Python module exports Vulkan or volk symbols:"$'\n'"$syms"
      step python_import env PYTHONPATH="$(dirname "$module")" /usr/bin/python3 -c "
import numpy as np, morph
assert morph.__file__ == '$module', morph.__file__
v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], np.uint32)
assert (morph.Morph(v, 2 * v, t, method='linear').frame(0.5) == 1.5 * v).all()"
      echo "Python module: installed as $module, imported from there"
    fi
    path=$prefix
    [ -n "$prefix_path" ] && path="$prefix;$prefix_path"
    step configure "$cmake" "${args[@]}" -DCMAKE_PREFIX_PATH="$path"
    # It must have used the installed package, not some other morph.
    grep -q "^morph_DIR:PATH=$prefix/" "$work/build/CMakeCache.txt" ||
      die "find_package(morph) did not find $prefix: $(grep '^morph_DIR' "$work/build/CMakeCache.txt")"
    # The example, configured as a user who copied it would (its CMakeLists.txt).
    draw_args=(-S "$source/examples/morph_draw" -B "$work/morph_draw")
    for arg in "${args[@]:4}"; do [[ $arg == -DMORPH_README=* ]] || draw_args+=("$arg"); done
    step example_configure "$cmake" "${draw_args[@]}" -DCMAKE_PREFIX_PATH="$path"
    grep -q "^morph_DIR:PATH=$prefix/" "$work/morph_draw/CMakeCache.txt" ||
      die "the example's find_package(morph) did not find $prefix"
    step example_build "$cmake" --build "$work/morph_draw" --config "$config" --parallel 2
    # The crowd example (the instance call) the same way.
    crowd_args=(-S "$source/examples/morph_crowd" -B "$work/morph_crowd" "${draw_args[@]:4}")
    step crowd_configure "$cmake" "${crowd_args[@]}" -DCMAKE_PREFIX_PATH="$path"
    grep -q "^morph_DIR:PATH=$prefix/" "$work/morph_crowd/CMakeCache.txt" ||
      die "the crowd example's find_package(morph) did not find $prefix"
    step crowd_build "$cmake" --build "$work/morph_crowd" --config "$config" --parallel 2
    ;;
  subdir)
    [ -n "$prefix_path" ] && args+=(-DCMAKE_PREFIX_PATH="$prefix_path")
    step configure "$cmake" "${args[@]}" -DMORPH_SOURCE_DIR="$source"
    ;;
  *) die "mode must be install or subdir" ;;
esac

step build "$cmake" --build "$work/build" --config "$config" --parallel 2
exe=$(find "$work/build" -maxdepth 2 -type f -name morph_consumer | head -n 1)
[ -n "$exe" ] || die "no morph_consumer executable under $work/build"
set +e
"$exe"
rc=$?
if [ "$mode" = install ] && [ $rc -eq 0 ]; then
  draw=$(find "$work/morph_draw" -maxdepth 2 -type f -name morph_draw | head -n 1)
  [ -n "$draw" ] || die "no morph_draw executable under $work/morph_draw"
  "$draw" --validate -o "$work/morph_draw/frames" || die "the example built from the install failed"
  [ "$(ls "$work/morph_draw/frames" | grep -c '^frame_[0-3].png$')" = 4 ] || die "the example wrote no four frames"
  crowd=$(find "$work/morph_crowd" -maxdepth 2 -type f -name morph_crowd | head -n 1)
  [ -n "$crowd" ] || die "no morph_crowd executable under $work/morph_crowd"
  "$crowd" --validate -o "$work/morph_crowd/frames" || die "the crowd example built from the install failed"
  [ "$(ls "$work/morph_crowd/frames" | grep -c '^frame_[0-3].png$')" = 4 ] || die "the crowd example wrote no four frames"
fi
exit $rc
