#!/usr/bin/env bash
# --help lists exactly what the parser accepts (issue 14, item 5). Every
# option line of `morph SUB --help` that lists its values is tried against the
# parser itself, by running the command:
#   TYPE:{a,b,c}     every listed value runs (exit 0 or 1, never 2, the usage
#                    error), "nope" is refused with exit 2 and a line naming the
#                    option; for a method option, every method that `morph run`
#                    lists and this option does not is refused too;
#   LIST:{a,b,c}     the same for each value alone, plus two listed values
#                    together ("a,b") run and a value listed twice ("a,a") is
#                    refused;
#   INT:[lo..hi]     lo and hi run, lo − 1 and hi + 1 are refused ("[lo..]":
#                    lo and lo + 1 run, lo − 1 is refused).
# The command lines are small (a tube of 48 vertices, 2–3 frames, the
# smallest picture), so that every value runs the whole command.
set -u
morph=$1
source "$(dirname "$0")/lib.sh"

twisted_tube 8 6 1 0.5 5
mkdir shapes && cp b.obj shapes/twist.obj
printf 'twist\n0\n1\n' > w.csv

# The arguments that make SUB run quickly, without OPTION (so that the option
# is given once, by the check); each call gets a fresh output name.
n=0
base() {
  local sub=$1 option=$2 args=()
  n=$((n + 1))
  case $sub in
    run) args=(a.obj b.obj -o "out$n" -q)
         [ "$option" = --frames ] || args+=(-n 2) ;;
    render) args=(a.obj b.obj -o "out$n.png" --size 640x240 -q)
            [ "$option" = --frames ] || args+=(-n 2)
            [ "$option" = --method ] || args+=(--method linear) ;;
    plot) args=(a.obj b.obj -o "out$n.png" -q)
          [ "$option" = --frames ] || args+=(-n 3)
          [ "$option" = --method ] || args+=(--method linear) ;;
    quality) args=(a.obj b.obj --no-path -q)
             [ "$option" = --frames ] || args+=(-n 3)
             [ "$option" = --method ] || args+=(--method linear) ;;
    rig) args=(a.obj shapes/twist.obj --weights w.csv -o "out$n" -q) ;;
  esac
  printf '%s\n' "${args[@]}"
}

# Runs `morph SUB <base> OPTION VALUE`; sets rc, leaves stderr in err.txt.
try() {
  local sub=$1 option=$2 value=$3
  mapfile -t args < <(base "$sub" "$option")
  "$morph" "$sub" "${args[@]}" "$option" "$value" >/dev/null 2>err.txt
  rc=$?
}

accepted() { try "$@"; check "$1 $2 $3: accepted (exit $rc)" '[ $rc -ne 2 ]'; }
refused() {
  try "$@"
  prefix="morph $1: $2: "
  check "$1 $2 $3: refused, exit 2, one line naming $2" \
    '[ $rc -eq 2 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -qF -- "$prefix" err.txt'
}

all_methods=$("$morph" run --help | sed -n 's/^ *--method TEXT:{\([^}]*\)}.*/\1/p')
check "run --help lists the methods" '[ -n "$all_methods" ] && [[ ",$all_methods," == *,keyed,* ]]'

for sub in run render plot quality rig; do
  "$morph" "$sub" --help > help.txt
  listed=0
  # "  -n,--frames INT:[2..16]=5  …" → option, kind and list.
  while read -r option kind list; do
    listed=$((listed + 1))
    case $kind in
      TEXT|INT|LIST)
        IFS=, read -r -a values <<< "$list"
        for v in "${values[@]}"; do accepted "$sub" "$option" "$v"; done
        refused "$sub" "$option" nope
        if [ "$option" = --method ] || [ "$option" = --diff ]; then
          IFS=, read -r -a every <<< "$all_methods"
          for m in "${every[@]}"; do
            [[ ",$list," == *",$m,"* ]] || refused "$sub" "$option" "$m"
          done
        fi
        if [ "$kind" = LIST ] && [ "${#values[@]}" -ge 2 ]; then
          accepted "$sub" "$option" "${values[0]},${values[1]}"
          refused "$sub" "$option" "${values[0]},${values[0]}"
        fi ;;
      RANGE)
        lo=${list%%..*} hi=${list##*..}
        accepted "$sub" "$option" "$lo"
        refused "$sub" "$option" "$((lo - 1))"
        if [ -n "$hi" ]; then
          accepted "$sub" "$option" "$hi"
          refused "$sub" "$option" "$((hi + 1))"
        else
          accepted "$sub" "$option" "$((lo + 1))"
        fi ;;
    esac
  done < <(sed -n -E \
      -e 's/^  (-[a-z],)?(--[a-z-]+) (TEXT|INT|LIST):\{([^}]*)\}.*/\2 \3 \4/p' \
      -e 's/^  (-[a-z],)?(--[a-z-]+) INT:\[([0-9]+\.\.[0-9]*)\].*/\2 RANGE \3/p' help.txt)
  check "$sub --help lists the values of some options" '[ $listed -ge 3 ]'
done

finish
