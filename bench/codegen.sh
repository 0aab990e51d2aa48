#!/usr/bin/env bash
# bench/codegen.sh — speed of generated solvers, side by side in one run:
#   (a) the interpreter (whirl run), (b) the generated solver (whirl build),
#   (c) the hand-written baseline bench/hand/hand_newmark.c,
# in Newmark steps per second on the same model and step, best of REPEATS;
# the cost per step per DOF of the FE shaft at 50, 100, 200 elements; and
# the time of `whirl build` of the dual rotor.
#
#   make bench            (or: bench/codegen.sh [REPEATS] [BUILD_DIR])
#
# (a) and (b) report the integration loop with their probe recording
# (transient.json steps_per_s; rows every 10 or 100 steps), (c) the loop
# alone.  Not a test: machines are noisy, so only the ratios within one run
# mean much.
#
# BENCH_SMOKE=1 (bench/smoke.sh, the test bench_smoke): one short run of the
# smallest model each way, a short sweep, no build timing; the numbers mean
# nothing, but a benchmark that no longer runs fails.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repeats=${1:-3}
build=${2:-$here/../build}
whirl=$build/whirl
work=$(mktemp -d /tmp/whirl-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT

cc -O2 -Wall -Wextra -I"$here/.." -o "$work/hand" "$here/hand/hand_newmark.c" -llapacke -llapack -lm

# a table that differs between the back ends: a warning, fatal in a smoke run
differ() { echo "warning: $*" >&2; [ "$smoke" != 1 ] || exit 1; }
rate() { sed -n 's/.*"steps_per_s": \([0-9.e+]*\).*/\1/p' "$1" | head -1; }
best() { sort -g | tail -1; }

# model copies that record every 100th step for a long enough run
smoke=${BENCH_SMOKE:-0}
jr_dur=5 models="jeffcott_rub dual_rotor_rub fe_shaft_50 fe_shaft_100 fe_shaft_200"
sweeps="jeffcott_rub dual_rotor_rub" sweep_range=
if [ "$smoke" = 1 ]; then
    jr_dur=0.05 models=jeffcott_rub sweeps=jeffcott_rub
    sweep_range='s/over 200 rad\/s .. 500 rad\/s step 10 rad\/s;/over 200 rad\/s .. 220 rad\/s step 10 rad\/s;/'
fi
sed -e "s/duration 0.5 s;/duration $jr_dur s; every 100;/" -e "$sweep_range" \
    "$here/../models/jeffcott_rub.rotor" > "$work/jeffcott_rub.rotor"
sed 's/duration [0-9.]* s;/duration 0.3 s; every 100;/' "$here/../models/dual_rotor_rub.rotor" > "$work/dual_rotor_rub.rotor"
for n in 50 100 200; do cp "$here/models/fe_shaft_$n.rotor" "$work/"; done

printf 'whirl %s, %s, best of %d\n\n' "$("$whirl" --version | cut -d' ' -f2)" "$(cc --version | head -1)" "$repeats"
if [ "$smoke" != 1 ]; then
    printf 'whirl build of the dual rotor (emit + cc -O2, LAPACK):'
    for i in $(seq "$repeats"); do
        /usr/bin/env time -f "%e" "$whirl" build "$here/../models/dual_rotor_rub.rotor" -o "$work/db" -q 2>&1 >/dev/null | tail -1
    done | sort -g | head -1 | awk '{ printf " %.2f s (best of runs)\n\n", $1 }'
fi
printf '| model | DOFs | interpreter | generated | hand-written | generated / interpreter | hand-written / generated |\n'
printf '|---|---|---|---|---|---|---|\n'
for m in $models; do
    "$whirl" build "$work/$m.rotor" -o "$work/$m" -q 2>/dev/null
    "$work/$m" --write-system "$work/$m.sys"
    dofs=$(sed -n 's/^n \([0-9]*\) .*/\1/p' "$work/$m.sys")
    ri=$(for i in $(seq "$repeats"); do
        "$whirl" run "$work/$m.rotor" --analysis transient --out "$work/i" -q
        rate "$work/i/transient/transient.json"; done | best)
    rg=$(for i in $(seq "$repeats"); do
        "$work/$m" --analysis transient --out "$work/g" -q
        rate "$work/g/transient/transient.json"; done | best)
    rh=$(for i in $(seq "$repeats"); do "$work/hand" "$work/$m.sys" | awk '{print $6}'; done | best)
    cmp -s "$work/i/transient/transient.csv" "$work/g/transient/transient.csv" || differ "$m: tables differ"
    if [ "$m" = jeffcott_rub ]; then # the baseline integrates the same system: JR.C is DOFs 0, 1
        "$work/hand" "$work/$m.sys" --out "$work/hand_q" > /dev/null
        tail -1 "$work/i/transient/transient.csv" | tr , '\n' | sed -n 2,3p | paste - <(head -2 "$work/hand_q") |
            awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > 1e-10) bad = 1 }
                 END { exit bad }' || differ "$m: the hand-written baseline's final x, y differ from the interpreter's by more than 1e-10 m"
    fi
    awk -v m="$m" -v d="$dofs" -v a="$ri" -v b="$rg" -v c="$rh" 'BEGIN {
        printf "| %s | %d | %.0f | %.0f | %.0f | %.2f | %.2f |\n", m, d, a, b, c, b / a, c / b }'
    echo "$m $dofs $rg" >> "$work/per_dof"
done

if [ "$smoke" != 1 ]; then
    printf '\ncost per step of the generated solver, FE shaft:\n\n| model | DOFs | us/step | ns/step/DOF |\n|---|---|---|---|\n'
    grep fe_shaft "$work/per_dof" | awk '{ printf "| %s | %d | %.2f | %.1f |\n", $1, $2, 1e6 / $3, 1e9 / $3 / $2 }'
fi

printf '\nsweeps (wall time of the sweep, sweep.json duration_s):\n\n'
printf '| sweep | threads | interpreter | generated | interpreter / generated |\n|---|---|---|---|---|\n'
dur() { sed -n 's/.*"duration_s": \([0-9.e+-]*\).*/\1/p' "$1" | head -1; }
for m in $sweeps; do
    [ "$smoke" = 1 ] && cp "$work/$m.rotor" "$work/sweep_$m.rotor" || cp "$here/../models/$m.rotor" "$work/sweep_$m.rotor"
    for t in 1 2; do
        wi=$(for i in $(seq "$repeats"); do
            "$whirl" run "$work/sweep_$m.rotor" --analysis sweep --threads "$t" --out "$work/si" -q
            dur "$work/si/sweep/sweep.json"; done | sort -g | head -1)
        wg=$(for i in $(seq "$repeats"); do
            "$work/$m" --analysis sweep --threads "$t" --out "$work/sg" -q
            dur "$work/sg/sweep/sweep.json"; done | sort -g | head -1)
        cmp -s "$work/si/sweep/sweep.csv" "$work/sg/sweep/sweep.csv" || differ "$m sweep tables differ"
        awk -v m="$m" -v t="$t" -v a="$wi" -v b="$wg" 'BEGIN {
            printf "| %s | %d | %.3f s | %.3f s | %.2f |\n", m, t, a, b, a / b }'
    done
done
