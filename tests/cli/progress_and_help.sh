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
check "not a terminal: the last line is the summary" 'tail -n 1 out.txt | grep -q "^morph run: wrote 40 frames and report.json to pipe in [0-9.]* s (48 vertices, 80 triangles; keyed on cpu; 4 segments)"'

for cmd in $("$morph" --help | sed -n '/Subcommands:/,$p' | awk 'NR > 1 && /^  [a-z]/ { print $1 }'); do
  "$morph" "$cmd" --help >help.txt 2>&1
  rc=$?
  # An option line is "  -x,--name TYPE[=DEFAULT]  description"; the
  # description may start on the next line, indented.
  undocumented=$(awk '/^  -/ { if (pending) print pending; pending = ""; line = $0; sub(/^  [^ ]+( [^ ]+)? */, "", line); if (line == "") pending = $1; next }
                      /^                  / { pending = ""; next } END { if (pending) print pending }' help.txt)
  check "$cmd --help: exit 0" '[ $rc -eq 0 ]'
  check "$cmd --help: every option described (missing: $undocumented)" '[ -z "$undocumented" ]'
done
check "run --help shows defaults" 'grep -q -- "-n,--frames INT=30" <("$morph" run --help) && grep -q -- "--device TEXT=cpu" <("$morph" run --help)'
finish
