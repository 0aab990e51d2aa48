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
# What each number measures (docs/performance.md, "Output at memory speed"):
# - "in memory" and "whirl run": steps_per_s of the run, the steps over the
#   wall time of the integration loop with its rows' handling — for the
#   first the rows stored in a Lua table's columns (in memory, no files),
#   for the second the rows copied into the writer thread's blocks (and a
#   wait whenever the writer is a block behind); the writer's last block,
#   the files' closing and the summary come after the loop.
# - "run / memory": the ratio of the two rates of each repeat (they run one
#   after the other), median and range.  Wall-time rates: a process that
#   loses its core to another one is slower, so on a loaded machine the
#   ratio moves with the load; the CPU columns do not.
# - CPU (with perf: the same runs again under `perf record -e task-clock`,
#   a sample every 0.1 ms of CPU, counted per thread): "in memory" is the
#   in-memory process's CPU per step, less that of the same process
#   integrating 20 steps (the start-up: loading, checking, assembling);
#   "main" the same for `whirl run`'s main thread (integration and the
#   rows' copy), "writer" its other threads' CPU per row (the writer
#   thread: CSV text, NPY, column statistics).  The
#   pipeline keeps up with the integration when writer < main and the
#   writer has a core of its own.
# - "whole": the wall time of the `whirl run` process.
# - Instructions (with valgrind, unless NO_VALGRIND is set; one run each,
#   `valgrind --tool=callgrind --separate-threads=yes`, 2 000 steps): the same three —
#   in memory per step, whirl run's main thread per step (both less the
#   20-step start-up), its writer thread per row.  They do not move with
#   the load, and compare the two builds where the times cannot.
# Each cell is the median of REPEATS (default 5) with the range in
# brackets.  Not a test: only numbers from one run compare.
# BENCH_SMOKE=1 (bench/smoke.sh): the 4-DOF model alone, 2 500 steps, one
# repeat, no perf; a table that differs between the back ends then fails.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repeats=${1:-5}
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

smoke=${BENCH_SMOKE:-0}
use_perf=0
if [ "$smoke" != 1 ] && command -v perf > /dev/null &&
    perf record -q -e task-clock -c 100000 -o "$work/probe.data" true 2> /dev/null; then
    use_perf=1
fi
# CMD... under perf when there is one: its stdout; NAME.perf the samples
under_perf() {
    local data=$1
    shift
    if [ "$use_perf" = 1 ]; then perf record -q -e task-clock -c 100000 -o "$data" -- "$@"; else "$@"; fi
}
# "main writer": CPU ms of a perf file's main thread (the one whose id is
# the process's) and of its other threads (the writer), 0.1 ms a sample
cpu_ms() {
    if [ "$use_perf" != 1 ]; then
        echo "- -"
        return
    fi
    perf report -i "$1" --sort pid -n --stdio 2> /dev/null | awk '
        /^ *[0-9.]+%/ { split($3, id, ":"); n[id[1] + 0] += $2 }
        END { main = -1; for (t in n) if (main < 0 || t + 0 < main) main = t + 0
              for (t in n) if (t + 0 == main) m += n[t]; else w += n[t]
              printf "%.1f %.1f\n", m * 0.1, w * 0.1 }'
}

# case NAME MODEL DURATION STEP RECORD...: the model with this duration and
# step, recording every step; NAME-start the same for 20 steps (start-up),
# NAME-ins for 2 000 (the instruction counts)
cases=()
add_case() {
    local name=$1 model=$2 dur=$3 step=$4 short ins
    shift 4
    short=$(awk -v s="$step" 'BEGIN { print 20 * s * 1e-6 }')
    ins=$(awk -v s="$step" 'BEGIN { print 2000 * s * 1e-6 }')
    for v in "$name:$dur" "$name-start:$short" "$name-ins:$ins"; do
        sed -e "s/duration [0-9.]* s;/duration ${v#*:} s;/" -e "s/step [0-9.]* us;/step $step us;/" \
            "$here/../models/$model.rotor" > "$work/${v%%:*}.rotor"
        echo "${v#*:} $(awk -v s="$step" 'BEGIN { print s * 1e-6 }') $*" > "$work/${v%%:*}.args"
    done
    cases+=("$name")
}
if [ "$smoke" = 1 ]; then
    repeats=1
    add_case jeffcott_rub jeffcott_rub 0.05 20 JR.C R1
else
    add_case jeffcott_rub jeffcott_rub 1 20 JR.C R1
    add_case dual_rotor_rub dual_rotor_rub 0.1 10 LP.LPC LP.LPT HP.HPC HP.HPT R1 K4
fi
differ() { echo "warning: $*" >&2; [ "$smoke" != 1 ] || exit 1; }

# one WHIRL NAME TAG: a line "memory run whole memory_cpu main_cpu writer_cpu"
# into NAME.TAG, and "memory_cpu main_cpu" of the 20-step start-up into
# NAME.TAG-start.  The rates and the wall time from plain runs, the CPU
# times from the same runs again under perf (whose start-up would count in
# the wall time).
one() {
    local whirl=$1 name=$2 tag=$3 args mem t0 t1 cm cr
    for v in "$name-start" "$name"; do
        read -r -a args < "$work/$v.args"
        mem=$("$whirl" script "$work/memory.lua" "$work/$v.rotor" "${args[@]}")
        t0=$(now)
        "$whirl" run "$work/$v.rotor" --analysis transient --out "$work/$tag-$v" -q
        t1=$(now)
        under_perf "$work/m.data" "$whirl" script "$work/memory.lua" "$work/$v.rotor" "${args[@]}" > /dev/null
        cm=$(cpu_ms "$work/m.data" | cut -d' ' -f1)
        under_perf "$work/r.data" "$whirl" run "$work/$v.rotor" --analysis transient --out "$work/perf-$v" -q
        cr=$(cpu_ms "$work/r.data")
        if [ "$v" = "$name-start" ]; then
            echo "$cm ${cr% *}" >> "$work/$name.$tag-start"
        else
            echo "$mem $(rate "$work/$tag-$v/transient/transient.json")" \
                "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }') $cm $cr" >> "$work/$name.$tag"
        fi
    done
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

printf 'whirl %s, %d repeats, every step recorded; load %s\n\n' \
    "$("$build/whirl" --version | cut -d' ' -f2)" "$repeats" "$(cut -d' ' -f1-3 /proc/loadavg)"
for name in "${cases[@]}"; do
    "$build/whirl" build "$work/$name.rotor" -o "$work/$name.solver" -q 2> /dev/null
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

# instructions WHIRL NAME TAG: a line "memory main writer" of instruction
# counts into NAME.TAG-cg-ins and NAME.TAG-cg-start (callgrind, one thread a file)
instructions() {
    local whirl=$1 name=$2 tag=$3 args v o
    for v in "$name-start" "$name-ins"; do
        read -r -a args < "$work/$v.args"
        o=$work/cg-$tag-$v
        valgrind --tool=callgrind --callgrind-out-file="$o-mem" "$whirl" script "$work/memory.lua" \
            "$work/$v.rotor" "${args[@]}" > /dev/null 2>&1
        valgrind --tool=callgrind --separate-threads=yes --callgrind-out-file="$o-run" "$whirl" run \
            "$work/$v.rotor" --analysis transient --out "$work/cg-$tag-$v" -q > /dev/null 2>&1
        # the main thread's file ends in -01, the others' (the writer) follow
        awk '/^totals:/ { t[FILENAME] = $2 } END {
            for (f in t) if (f ~ /-mem$/) m = t[f]; else if (f ~ /-01$/) r = t[f]; else w += t[f]
            print m, r, w + 0 }' "$o-mem" "$o-run"-* > "$work/$name.$tag-cg${v#"$name"}"
    done
}
use_valgrind=0
if [ "$smoke" != 1 ] && [ -z "${NO_VALGRIND:-}" ] && command -v valgrind > /dev/null; then
    use_valgrind=1
    for name in "${cases[@]}"; do
        instructions "$build/whirl" "$name" after
        if [ -n "$before" ]; then instructions "$before/whirl" "$name" before; fi
    done
fi

# med FORMAT SCALE: the median and range of stdin's numbers, times SCALE
med() {
    sort -g | awk -v f="$1" -v s="$2" '{ v[NR] = $1 * s; if ($1 == "-") none = 1 } END {
        if (NR == 0 || none) { print "–"; exit }
        m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
        if (NR == 1) printf f "\n", m; else printf f " [" f "–" f "]\n", m, v[1], v[NR] }'
}
printf '| model | steps | build | in memory, steps/s | whirl run, steps/s | run / memory | whole process, s |'
printf ' CPU in memory, µs/step | CPU main, µs/step | CPU writer, µs/row | generated, steps/s |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
for name in "${cases[@]}"; do
    read -r -a args < "$work/$name.args"
    steps=$(awk -v d="${args[0]}" -v h="${args[1]}" 'BEGIN { printf "%.0f", d / h }')
    for tag in before after; do
        f=$work/$name.$tag
        [ -f "$f" ] || continue
        s0=$(awk '{ m += $1; r += $2 } END { print m / NR, r / NR }' "$f-start") # start-up CPU, ms (0 without perf)
        mem=$(awk '{ print $1 }' "$f" | med "%.0f" 1e-3)
        run=$(awk '{ print $2 }' "$f" | med "%.0f" 1e-3)
        ratio=$(awk '{ print $2 / $1 }' "$f" | med "%.2f" 1)
        whole=$(awk '{ print $3 }' "$f" | med "%.3f" 1)
        cm=$(awk -v s="${s0% *}" -v n="$steps" '{ print $4 == "-" ? "-" : ($4 - s) / n }' "$f" | med "%.3f" 1e3)
        cr=$(awk -v s="${s0#* }" -v n="$steps" '{ print $5 == "-" ? "-" : ($5 - s) / n }' "$f" | med "%.3f" 1e3)
        cw=$(awk -v n="$steps" '{ print $6 == "-" ? "-" : $6 / (n + 1) }' "$f" | med "%.3f" 1e3)
        g=–
        [ "$tag" = after ] && g=$(awk '{ print $1 }' "$work/$name.gen" | med "%.0f" 1e-3)
        printf '| %s | %d | %s | %s k | %s k | %s | %s | %s | %s | %s | %s k |\n' \
            "$name" "$steps" "$tag" "$mem" "$run" "$ratio" "$whole" "$cm" "$cr" "$cw" "$g"
    done
done
if [ "$use_valgrind" = 1 ]; then
    printf '\nInstructions (callgrind, one run of 2 000 steps each; start-up less):\n\n'
    printf '| model | build | in memory, a step | whirl run main thread, a step | writer thread, a row | writer / main |\n'
    printf '|---|---|---|---|---|---|\n'
    for name in "${cases[@]}"; do
        steps=2000
        for tag in before after; do
            [ -f "$work/$name.$tag-cg-ins" ] || continue
            read -r m r w < "$work/$name.$tag-cg-ins"
            read -r m0 r0 _ < "$work/$name.$tag-cg-start"
            awk -v n="$name" -v t="$tag" -v s="$steps" -v m="$m" -v r="$r" -v w="$w" -v m0="$m0" -v r0="$r0" 'BEGIN {
                a = (m - m0) / (s - 20); b = (r - r0) / (s - 20); c = w / (s + 1)
                printf "| %s | %s | %.0f | %.0f | %.0f | %.2f |\n", n, t, a, b, c, c / b }'
        done
    done
fi
printf '\nload at the end %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
