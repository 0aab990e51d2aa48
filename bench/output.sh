#!/usr/bin/env bash
# bench/output.sh — what writing the results costs a transient, side by side
# in one run: Newmark steps per second with the rows kept in memory (a Lua
# m:transient, no files) against `whirl run` (transient.csv, transient.npy
# and the summary), and against the generated solver, on the 4-DOF Jeffcott
# rub and the 200-DOF dual rotor with a rub, every step recorded.
# With BEFORE_BUILD_DIR (a build of an older commit) its whirl runs the same
# cases, interleaved with this one's, so before and after share the machine.
#
#   bench/output.sh [REPEATS] [BUILD_DIR] [BEFORE_BUILD_DIR]
#
# Steps per second are transient.json's steps_per_s (the integration loop
# with its output); "whole" is the wall time of the process.  Best of
# REPEATS (default 3).  Not a test: only ratios within one run mean much.
# BENCH_SMOKE=1 (bench/smoke.sh): the 4-DOF model alone, 2 500 steps; a
# table that differs between the back ends then fails.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repeats=${1:-3}
build=${2:-$here/../build}
before=${3:-}
work=$(mktemp -d /tmp/whirl-output.XXXXXX)
trap 'rm -rf "$work"' EXIT

cat > "$work/memory.lua" <<'LUA'
-- arg: model duration step record...: steps/s with the rows kept in memory
local m = whirl.load(arg[1])
local rec = {}
for i = 4, #arg do rec[#rec + 1] = arg[i] end
local t = m:transient{duration = tonumber(arg[2]), step = tonumber(arg[3]), method = "newmark",
                      record = rec, quiet = true}
print(t.info.steps_per_s)
LUA

rate() { sed -n 's/.*"steps_per_s": \([0-9.e+]*\).*/\1/p' "$1" | head -1; }
now() { date +%s.%N; }
best_max() { sort -g | tail -1; }
best_min() { sort -g | head -1; }

# case NAME MODEL DURATION STEP RECORD...: the model with this duration and
# step, recording every step
cases=()
add_case() {
    local name=$1 model=$2 dur=$3 step=$4
    shift 4
    sed -e "s/duration [0-9.]* s;/duration $dur s;/" -e "s/step [0-9.]* us;/step $step us;/" \
        "$here/../models/$model.rotor" > "$work/$name.rotor"
    echo "$dur $(awk -v s="$step" 'BEGIN { print s * 1e-6 }') $*" > "$work/$name.args"
    cases+=("$name")
}
smoke=${BENCH_SMOKE:-0}
if [ "$smoke" = 1 ]; then
    add_case jeffcott_rub jeffcott_rub 0.05 20 JR.C R1
else
    add_case jeffcott_rub jeffcott_rub 1 20 JR.C R1
    add_case dual_rotor_rub dual_rotor_rub 0.1 10 LP.LPC LP.LPT HP.HPC HP.HPT R1 K4
fi
differ() { echo "warning: $*" >&2; [ "$smoke" != 1 ] || exit 1; }

# one WHIRL NAME TAG: a line "TAG memory run whole" into NAME.TAG
one() {
    local whirl=$1 name=$2 tag=$3 args t0 t1
    read -r -a args < "$work/$name.args"
    local mem
    mem=$("$whirl" script "$work/memory.lua" "$work/$name.rotor" "${args[@]}")
    t0=$(now)
    "$whirl" run "$work/$name.rotor" --analysis transient --out "$work/$tag-$name" -q
    t1=$(now)
    echo "$mem $(rate "$work/$tag-$name/transient/transient.json") $(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" >> "$work/$name.$tag"
}

gen() { # the generated solver: a line "rate whole" into NAME.gen
    local name=$1 t0 t1
    t0=$(now)
    "$work/$name.solver" --analysis transient --out "$work/gen-$name" -q
    t1=$(now)
    echo "$(rate "$work/gen-$name/transient/transient.json") $(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" >> "$work/$name.gen"
    cmp -s "$work/gen-$name/transient/transient.csv" "$work/after-$name/transient/transient.csv" ||
        differ "$name: the generated solver's table differs"
}

printf 'whirl %s, best of %d, every step recorded\n\n' "$("$build/whirl" --version | cut -d' ' -f2)" "$repeats"
for name in "${cases[@]}"; do
    "$build/whirl" build "$work/$name.rotor" -o "$work/$name.solver" -q 2>/dev/null
    for _ in $(seq "$repeats"); do
        one "$build/whirl" "$name" after
        gen "$name"
        if [ -n "$before" ]; then one "$before/whirl" "$name" before; fi
    done
    if [ -n "$before" ]; then
        cmp -s "$work/before-$name/transient/transient.csv" "$work/after-$name/transient/transient.csv" ||
            echo "warning: $name: the table differs from the one before" >&2
    fi
done

col() { awk -v c="$2" '{ print $c }' "$1"; }
printf '| model | steps | build | in memory | whirl run | run / memory | run, whole process | generated | generated / memory |\n'
printf '|---|---|---|---|---|---|---|---|---|\n'
for name in "${cases[@]}"; do
    read -r -a args < "$work/$name.args"
    steps=$(awk -v d="${args[0]}" -v h="${args[1]}" 'BEGIN { printf "%.0f", d / h }')
    for tag in before after; do
        [ -f "$work/$name.$tag" ] || continue
        m=$(col "$work/$name.$tag" 1 | best_max)
        r=$(col "$work/$name.$tag" 2 | best_max)
        w=$(col "$work/$name.$tag" 3 | best_min)
        g=-
        gw=-
        if [ "$tag" = after ]; then
            g=$(col "$work/$name.gen" 1 | best_max)
            gw=$(awk -v g="$g" -v m="$m" 'BEGIN { printf "%.2f", g / m }')
            g=$(awk -v g="$g" 'BEGIN { printf "%.0f", g }')
        fi
        awk -v n="$name" -v s="$steps" -v t="$tag" -v m="$m" -v r="$r" -v w="$w" -v g="$g" -v gw="$gw" 'BEGIN {
            printf "| %s | %d | %s | %.0f | %.0f | %.2f | %.3f s | %s | %s |\n", n, s, t, m, r, r / m, w, g, gw }'
    done
done
