#!/bin/sh
# ctest's python.blender (python/CMakeLists.txt): the add-on's headless test
# (test_addon.py) in Blender, with the morph module from MODULE_DIR; a skip
# (exit 77, ctest's SKIP_RETURN_CODE) when there is no Blender: neither
# $MORPH_BLENDER nor `blender` on PATH.
# Usage: run_test.sh MODULE_DIR   (the folder of morph.cpython-*.so: build/python)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
blender=${MORPH_BLENDER:-$(command -v blender || true)}
if [ -z "$blender" ]; then
  echo "blender not found (apt-get install blender, or MORPH_BLENDER=/path/to/blender): skipped"
  exit 77
fi
exec "$blender" -b --factory-startup --python-exit-code 1 --python "$here/test_addon.py" -- "$1"
