#!/usr/bin/env bash
# bench/reduce.sh — the 200-DOF rub rotor (models/dual_rotor_rub.rotor)
# full and reduced side by side in one run (docs/performance.md, "Model
# reduction"): one sweep point at 8800 rpm, settled SETTLE revolutions, the
# steady peak-to-peak over 16 revolutions at four stations and the rub's
# largest force; the runs interleaved REPEATS times (full, each reduction,
# full, ...), user + system CPU seconds of the whole `whirl run` process.
# With valgrind installed (and INSTR unset or 1; INSTR=0 skips it), each
# variant runs once more under callgrind: its instructions, the whole
# process's, and their ratio to the full model's — the measure that does
# not move with the machine's load.  VARIANTS picks the models (default
# below; cbN: reduce craig_bampton N, modesN: reduce modes N).
#
#   bench/reduce.sh [REPEATS [BUILD_DIR [SETTLE [METHOD]]]]   (METHOD: newmark, rk4, dp54)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repeats=${1:-3}
build=$(cd "${2:-$here/../build}" && pwd)
settle=${3:-600}
method=${4:-newmark}
work=$(mktemp -d /tmp/whirl-reduce.XXXXXX)
trap 'rm -rf "$work"' EXIT
model="$here/../models/dual_rotor_rub.rotor"
n=$(grep -n '^analysis transient' "$model" | cut -d: -f1)
variants=${VARIANTS:-"full cb8 cb10 cb20 modes8 modes10 modes20"}
case " $variants " in *" full "*) ;; *) variants="full $variants" ;; esac
for v in $variants; do
    case $v in
        full) r="" ;; cb*) r="reduce craig_bampton ${v#cb};" ;; modes*) r="reduce modes ${v#modes};" ;;
    esac
    { head -n $((n - 1)) "$model"
      echo "analysis sweep { vary LP.speed over 8800 rpm .. 8800 rpm step 100 rpm; settle $settle rev;"
      echo "  keep 16 rev; steps_per_rev 256; revolutions LP; method $method;"
      echo "  measure pp(LP.LPC), pp(LP.LPT), pp(HP.HPC), pp(HP.HPT), maxforce(R1); $r }"; } > "$work/$v.rotor"
done
for i in $(seq "$repeats"); do
    for v in $variants; do
        /usr/bin/time -f "%U %S" -o "$work/$v.time.$i" "$build/whirl" run "$work/$v.rotor" \
            --out "$work/$v" > /dev/null 2>&1
    done
done
instr=${INSTR:-1}
if [ "$instr" != 0 ] && command -v valgrind > /dev/null; then
    for v in $variants; do
        valgrind --tool=callgrind --callgrind-out-file=/dev/null "$build/whirl" run "$work/$v.rotor" \
            --out "$work/$v.cg" 2>&1 > /dev/null | sed -n 's/.*Collected : \([0-9]*\).*/\1/p' \
            > "$work/$v.instr"
    done
else
    for v in $variants; do echo 0 > "$work/$v.instr"; done
fi
full_instr=$(cat "$work/full.instr")
echo "| model | CPU s (range over $repeats runs) | speed-up (medians) | instructions | speed-up (instructions) | pp LP.LPC | pp LP.LPT | pp HP.HPC | pp HP.HPT | max rub force | worst pp error |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
full_med=$(for i in $(seq "$repeats"); do awk '{print $1 + $2}' "$work/full.time.$i"; done | median)
full_row=$(tail -n 1 "$work/full/sweep/sweep.csv")
for v in $variants; do
    times=$(for i in $(seq "$repeats"); do awk '{print $1 + $2}' "$work/$v.time.$i"; done | sort -g)
    med=$(echo "$times" | median)
    row=$(tail -n 1 "$work/$v/sweep/sweep.csv")
    echo "$full_row|$row|$v|$med|$full_med|$(echo "$times" | head -1)|$(echo "$times" | tail -1)|$(cat "$work/$v.instr")|$full_instr" | awk -F'|' '{
        split($1, f, ","); split($2, r, ","); worst = 0
        for (k = 4; k <= 7; k++) { e = (r[k] - f[k]) / f[k]; if (e < 0) e = -e; if (e > worst) worst = e }
        ins = $8 > 0 ? sprintf("%.3f G", $8 / 1e9) : "–"; ir = $8 > 0 ? sprintf("%.2f×", $9 / $8) : "–"
        printf "| %s | %.2f–%.2f | %.2f× | %s | %s | %.4e | %.4e | %.4e | %.4e | %.1f N | %.3f %% |\n",
            $3, $6, $7, $5 / $4, ins, ir, r[4], r[5], r[6], r[7], r[8], 100 * worst }'
done
