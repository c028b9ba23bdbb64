#!/usr/bin/env bash
# Each bad input: exit status ≠ 0, exactly one line on stderr that names the
# offending file (or both files) and the problem, nothing on stdout, and no
# output directory left behind.
set -u
morph=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0

tri='v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
f 1 3 2
f 1 2 4
f 1 4 3
f 2 3 4'
printf '%s\n' "$tri" > good.obj
printf '%s\n' "$tri" | sed 's/^v 0 0 1$/v 0 0 2/' > good2.obj
printf '%s\n' "$tri" | sed 's/^v 0 0 1$/v 0 0 nan/' > nan.obj
printf '%s\n' "$tri" | sed 's/^v 0 0 1$/v 0 0 inf/' > inf.obj
printf 'v 5 5 5\n%s\n' "$tri" > more.obj
printf '%s\n' "$tri" | sed 's/^f 2 3 4$/f 2 4 3/' > othertri.obj
printf '%s\nf 1 2 9\n' "$tri" > range.obj
printf 'hello\nthis is not a mesh\n' > garbage.obj
: > empty.obj
printf '\x00\x01\x02binary' > binary.ply

# expect NAME EXPECTED_SUBSTRING FILE_THAT_MUST_BE_NAMED -- ARGS...
expect() {
  local name=$1 want=$2 file=$3; shift 4
  rm -rf out
  "$morph" run "$@" -o out >stdout 2>stderr
  local rc=$? lines
  lines=$(wc -l < stderr)
  if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && grep -q -- "$want" stderr && grep -q -- "$file" stderr \
     && [ ! -s stdout ] && [ ! -e out ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL $name: rc=$rc lines=$lines stderr=$(cat stderr) out=$(ls -A out 2>/dev/null | tr '\n' ' ')"
  fi
}

expect missing   "No such file"          nosuch.obj   -- nosuch.obj good.obj
expect garbage   "garbage.obj"           garbage.obj  -- garbage.obj good.obj
expect empty     "empty.obj"             empty.obj    -- good.obj empty.obj
expect notply    "binary.ply"            binary.ply   -- binary.ply good.obj
expect counts    "different vertex counts" more.obj   -- good.obj more.obj
expect triangles "different triangles"   othertri.obj -- good.obj othertri.obj
expect nan       "nan"                   nan.obj      -- good.obj nan.obj
expect inf       "inf"                   inf.obj      -- inf.obj good.obj
expect range     "out of range"          range.obj    -- range.obj range.obj
expect notarget  "needs --target"        good.gltf    -- good.gltf
expect frames    "at least 2"            "--frames"       -- good.obj good2.obj -n 1
expect arapgpu   "CPU only"              "--method arap" -- good.obj good2.obj --method arap --device gpu
expect arapplan  "stores a plan's records" x.glb     -- good.obj good2.obj --method arap --gltf x.glb --gltf-plan

# An output directory that cannot be written (a file is in the way).
echo x > blocker
"$morph" run good.obj good2.obj -o blocker/sub >stdout 2>stderr
if [ $? -ne 0 ] && [ "$(wc -l < stderr)" -eq 1 ] && grep -q "blocker" stderr; then pass=$((pass + 1));
else fail=$((fail + 1)); echo "FAIL unwritable: $(cat stderr)"; fi

# An unreadable file (skipped as root, who can read anything).
if [ "$(id -u)" -ne 0 ]; then
  cp good.obj locked.obj && chmod 000 locked.obj
  expect unreadable "locked.obj" locked.obj -- locked.obj good.obj
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
