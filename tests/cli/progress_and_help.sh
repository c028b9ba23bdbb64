#!/usr/bin/env bash
# Progress and messages (README "Command line"):
#  - on a terminal (a pseudo-terminal made by script(1)) `morph run` shows
#    progress lines on stderr, rewritten in place and erased at the end, then
#    its summary; with -q nothing at all; with stderr not a terminal no
#    progress, and the last line on stdout is the one-line summary of what was
#    written, where, and how long it took;
#  - `--help` of every subcommand exits 0 and gives every option a
#    description, and options that have a default show it.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

twisted_tube 8 6 1 0.5 5

if command -v script >/dev/null 2>&1; then
  script -qec "'$morph' run a.obj b.obj -o tty -n 40" tty.txt >/dev/null 2>&1
  check "terminal: progress for preprocessing and frames" 'grep -aq "preprocessing 48 vertices, 12 planes" tty.txt && grep -aq "writing frames to tty 0/40" tty.txt'
  check "terminal: progress erased (\\r ESC[K) before the summary" 'grep -aq $'"'"'\r\033\[K'"'"' tty.txt && grep -av "^Script " tty.txt | tr -d "\r" | grep -av "^$" | tail -n 1 | grep -aq "^morph run: wrote 40 frames"'
  script -qec "'$morph' run a.obj b.obj -o ttyq -n 40 -q" ttyq.txt >/dev/null 2>&1
  check "terminal with -q: nothing" '[ -z "$(grep -av "^Script " ttyq.txt | tr -d "\r\n")" ] && [ -e ttyq/frame_0039.obj ]'
  # A message in the middle of the work gets a line of its own (the device
  # lost after 3 frames: --device auto's notice), not the end of a progress line.
  MORPH_VK_FAULT=device-lost:3 script -qec "'$morph' run a.obj b.obj -o ttyauto -n 40 --device auto" auto.txt >/dev/null 2>&1
  if grep -aq "evaluating on the CPU" auto.txt; then
    check "terminal: a notice is not glued to a progress line" '! tr "\r" "\n" < auto.txt | grep -a "evaluating on the CPU" | grep -aq "writing frames"'
  fi
else
  echo "script(1) not found: the terminal checks are skipped"
fi
"$morph" run a.obj b.obj -o pipe -n 40 >out.txt 2>err.txt
check "not a terminal: no progress" '[ ! -s err.txt ]'
check "not a terminal: the last line is the summary" 'tail -n 1 out.txt | grep -q "^morph run: wrote 40 frames and report.json to pipe in [0-9.]* s (48 vertices, 80 triangles; keyed on cpu; 12 segments)"'

for cmd in $("$morph" --help | sed -n '/Subcommands:/,$p' | awk 'NR > 1 && /^  [a-z]/ { print $1 }'); do
  "$morph" "$cmd" --help >help.txt 2>&1
  rc=$?
  # An option line is "  -x,--name TYPE[=DEFAULT]  description"; the
  # description may start on the next line, indented.
  undocumented=$(awk '/^  -/ { if (pending) print pending; pending = ""; line = $0; sub(/^  [^ ]+( [^ ]+)? */, "", line); if (line == "") pending = $1; next }
                      /^                  / { pending = ""; next } END { if (pending) print pending }' help.txt)
  check "$cmd --help: exit 0" '[ $rc -eq 0 ]'
  check "$cmd --help: says what the exit status means" 'grep -q "^Exit status: 0 success; 1 the run failed .*; 2 a usage error" help.txt'
  "$morph" "$cmd" --no-such-option >/dev/null 2>err.txt
  check "$cmd: an unknown option is a usage error (exit 2)" '[ $? -eq 2 ] && [ -s err.txt ]'
  check "$cmd --help: every option described (missing: $undocumented)" '[ -z "$undocumented" ]'
done
check "run --help shows defaults" 'grep -qF -- "-n,--frames INT:[2..]=30" <("$morph" run --help) && grep -qF -- "--device TEXT:{cpu,gpu,auto}=cpu" <("$morph" run --help)'

# CLI conventions (issue 14, item 5): one exit code per kind of mistake,
# --version, output names checked, -o optional when --gltf is the output.
"$morph" --version >out.txt 2>err.txt
check "--version: exit 0, one line" '[ $? -eq 0 ] && grep -qx "morph [0-9]*\.[0-9]*\.[0-9]*" out.txt'
"$morph" run a.obj >/dev/null 2>err.txt
check "run without -o or --gltf: exit 2" '[ $? -eq 2 ] && grep -q "give -o DIR" err.txt'
"$morph" run a.obj b.obj -o extra third.obj >/dev/null 2>err.txt
check "run with an extra argument: exit 2" '[ $? -eq 2 ]'
"$morph" run a.obj b.obj -o m --method nope >/dev/null 2>err.txt
check "run --method nope: exit 2, keyed listed" '[ $? -eq 2 ] && grep -q "keyed" err.txt && [ ! -e m ]'
"$morph" render a.obj b.obj -o r.jpg >/dev/null 2>err.txt
check "render -o r.jpg: exit 2, nothing written" '[ $? -eq 2 ] && grep -q "r.jpg: this writes PNG; give a name ending in .png" err.txt && [ ! -e r.jpg ]'
"$morph" plot a.obj b.obj -o p.png --svg p.txt >/dev/null 2>err.txt
check "plot --svg p.txt: exit 2" '[ $? -eq 2 ] && grep -q "ending in .svg" err.txt && [ ! -e p.png ]'
"$morph" plot a.obj b.obj -o quiet.png -n 3 -q >out.txt 2>err.txt
check "plot -q: the PNG, nothing printed" '[ $? -eq 0 ] && [ -s quiet.png ] && [ ! -s out.txt ]'
"$morph" run a.obj b.obj --gltf only.glb -n 3 >out.txt 2>err.txt
check "run --gltf without -o: the asset alone" '[ $? -eq 0 ] && [ "$(head -c 4 only.glb)" = glTF ] && grep -q "^morph run: wrote only.glb with" out.txt && [ -z "$(ls -A | grep -E "^frame_|report.json|morph-")" ]'
finish
