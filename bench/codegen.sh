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
# alone: the table "in memory".  The same runs are also timed as whole
# processes, in CPU seconds (perf stat's task-clock; GNU time's user + sys
# where perf cannot count): the table "whole process", steps per CPU
# second of everything each program does (for (a) parsing and checking the
# model, assembling, integrating, writing the results; for (b) the same
# less the parsing; for (c) reading --write-system's file, integrating).
# Not a test: machines are noisy, so only the ratios within one run mean
# much.  Where valgrind is installed (and NO_VALGRIND is not set), the
# table "instructions per step" counts each back end's instructions with
# callgrind, which the load does not change: the measure to trust when
# the times above disagree from one run to the next.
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
steps() { sed -n 's/.*"steps": \([0-9]*\).*/\1/p' "$1" | head -1; }
best() { sort -g | tail -1; }
least() { sort -g | head -1; }
# cpu CMD..: CMD's whole-process CPU seconds on stdout, its own stdout in $work/cpu_out
if perf stat -x, -e task-clock -o /dev/null true 2> /dev/null; then
    cpu() {
        perf stat -x, -e task-clock -o "$work/cpu" "$@" > "$work/cpu_out" || return 1
        awk -F, '$3 == "task-clock" { printf "%.6f\n", $1 / 1000 }' "$work/cpu"
    }
else
    cpu() {
        /usr/bin/env time -f "%U %S" -o "$work/cpu" "$@" > "$work/cpu_out" || return 1
        awk '{ print $1 + $2 }' "$work/cpu"
    }
fi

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
head='| model | DOFs | interpreter | generated | hand-written | generated / interpreter | hand-written / generated |'
printf 'in memory (steps per second of the integration loop):\n\n%s\n|---|---|---|---|---|---|---|\n' "$head"
for m in $models; do
    "$whirl" build "$work/$m.rotor" -o "$work/$m" -q 2>/dev/null
    "$work/$m" --write-system "$work/$m.sys"
    dofs=$(sed -n 's/^n \([0-9]*\) .*/\1/p' "$work/$m.sys")
    # each repeat: the in-memory steps/s and the whole process's CPU seconds
    for i in $(seq "$repeats"); do
        c=$(cpu "$whirl" run "$work/$m.rotor" --analysis transient --out "$work/i" -q)
        echo "$(rate "$work/i/transient/transient.json") $c"; done > "$work/ri"
    for i in $(seq "$repeats"); do
        c=$(cpu "$work/$m" --analysis transient --out "$work/g" -q)
        echo "$(rate "$work/g/transient/transient.json") $c"; done > "$work/rg"
    for i in $(seq "$repeats"); do
        c=$(cpu "$work/hand" "$work/$m.sys")
        echo "$(awk '{print $6}' "$work/cpu_out") $c"; done > "$work/rh"
    ri=$(cut -d' ' -f1 "$work/ri" | best) rg=$(cut -d' ' -f1 "$work/rg" | best) rh=$(cut -d' ' -f1 "$work/rh" | best)
    ci=$(cut -d' ' -f2 "$work/ri" | least) cg=$(cut -d' ' -f2 "$work/rg" | least) ch=$(cut -d' ' -f2 "$work/rh" | least)
    ns=$(steps "$work/i/transient/transient.json") nh=$(awk '{print $2}' "$work/cpu_out")
    cmp -s "$work/i/transient/transient.csv" "$work/g/transient/transient.csv" || differ "$m: tables differ"
    [ "$ns" = "$(steps "$work/g/transient/transient.json")" ] && [ "$ns" = "$nh" ] || differ "$m: the step counts differ ($ns, $nh)"
    if [ "$m" = jeffcott_rub ]; then # the baseline integrates the same system: JR.C is DOFs 0, 1
        "$work/hand" "$work/$m.sys" --out "$work/hand_q" --stats > /dev/null 2> "$work/hand_stats"
        # and stops Newton by the same criterion: the same iterations
        hi=$(sed -n 's/.*; \([0-9]*\) Newton iterations.*/\1/p' "$work/hand_stats")
        wi=$(sed -n 's/.*"newton_iterations": \([0-9]*\).*/\1/p' "$work/i/transient/transient.json" | head -1)
        [ -n "$hi" ] && [ "$hi" = "$wi" ] || differ "$m: the hand-written baseline took $hi Newton iterations, the interpreter $wi"
        tail -1 "$work/i/transient/transient.csv" | tr , '\n' | sed -n 2,3p | paste - <(head -2 "$work/hand_q") |
            awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > 1e-10) bad = 1 }
                 END { exit bad }' || differ "$m: the hand-written baseline's final x, y differ from the interpreter's by more than 1e-10 m"
    fi
    awk -v m="$m" -v d="$dofs" -v a="$ri" -v b="$rg" -v c="$rh" 'BEGIN {
        printf "| %s | %d | %.0f | %.0f | %.0f | %.2f | %.2f |\n", m, d, a, b, c, b / a, c / b }'
    # steps per CPU second of the whole process ("-" below the clock's resolution)
    echo "$m $dofs $ns $ci $cg $ch" >> "$work/whole"
    echo "$m $dofs $rg" >> "$work/per_dof"
done

printf '\nwhole process (steps per CPU second, user + sys, of the whole run; least CPU of the runs):\n\n%s\n|---|---|---|---|---|---|---|\n' "$head"
awk 'function r(s, c) { return c > 0 ? s / c : 0 }
     function f(x) { return x > 0 ? sprintf("%.0f", x) : "-" }
     function q(x, y) { return x > 0 && y > 0 ? sprintf("%.2f", x / y) : "-" }
     { a = r($3, $4); b = r($3, $5); c = r($3, $6)
       printf "| %s | %d | %s | %s | %s | %s | %s |\n", $1, $2, f(a), f(b), f(c), q(b, a), q(c, b) }' "$work/whole"

# instructions per step by callgrind: the difference of a run of 500 and of
# 1500 steps, over the 1000 between, so start-up (parsing, assembling,
# reading the system file) cancels; the load of the machine does not
# change it, where the times above vary by up to 2x between runs
if [ "$smoke" != 1 ] && [ -z "${NO_VALGRIND:-}" ] && command -v valgrind > /dev/null; then
    printf '\nthousands of instructions per step (callgrind, the 1000 steps between a run of 500 and one of 1500;\n'
    printf 'the ratios as speeds, as above: the instructions of the second over the first):\n\n%s\n|---|---|---|---|---|---|---|\n' "$head"
    ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | sed -n 's/.*Collected : //p'; }
    for m in $models; do
        h=$(sed -n 's/^step \([0-9.e+-]*\) .*/\1/p' "$work/$m.sys")
        d1=$(awk -v h="$h" 'BEGIN { printf "%.9gs", 500 * h }') d2=$(awk -v h="$h" 'BEGIN { printf "%.9gs", 1500 * h }')
        i1=$(ir "$whirl" run "$work/$m.rotor" --analysis transient --out "$work/ci" -q --duration "$d1")
        i2=$(ir "$whirl" run "$work/$m.rotor" --analysis transient --out "$work/ci" -q --duration "$d2")
        g1=$(ir "$work/$m" --analysis transient --out "$work/cg" -q --duration "$d1")
        g2=$(ir "$work/$m" --analysis transient --out "$work/cg" -q --duration "$d2")
        h1=$(ir "$work/hand" "$work/$m.sys" --steps 500) h2=$(ir "$work/hand" "$work/$m.sys" --steps 1500)
        dofs=$(sed -n 's/^n \([0-9]*\) .*/\1/p' "$work/$m.sys")
        awk -v m="$m" -v d="$dofs" -v a=$((i2 - i1)) -v b=$((g2 - g1)) -v c=$((h2 - h1)) 'BEGIN {
            printf "| %s | %d | %.1f | %.1f | %.1f | %.3f | %.3f |\n", m, d, a / 1e6, b / 1e6, c / 1e6, a / b, b / c }'
    done
fi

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
