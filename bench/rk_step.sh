#!/usr/bin/env bash
# bench/rk_step.sh — one RK4 step of the 8-DOF dual rotor with the
# inter-shaft bearing, with `method rk4; step 20 us; every 100;`, in the
# interpreter and in a generated solver (docs/performance.md, "Runge-Kutta
# in generated solvers"), for two models: models/dual_rotor_intershaft.rotor
# (14 rollers in the inter-shaft bearing, 42 rolling elements) and issue
# 14's target, bench/models/dual_rotor_intershaft_20.rotor (20 rollers, 48
# elements; MODELS="14 20" by default, either alone).  Instructions per step
# by callgrind (the difference of a 0.04 s and a 0.02 s run over the 1000
# steps between, so start-up cancels; needs valgrind; NO_VALGRIND=1 skips
# it), and CPU ms per 1.5 s run (75 000 steps) and per start-up (--duration
# 0.002s, the first recorded row: 100 steps) by `perf stat -e task-clock`,
# the two solvers interleaved REPEATS times; per step is the difference
# over the 74 900 steps between.
#
#   bench/rk_step.sh [REPEATS [BUILD_DIR]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repeats=${1:-3}
build=$(cd "${2:-$here/../build}" && pwd)
work=$(mktemp -d /tmp/whirl-rkstep.XXXXXX)
trap 'rm -rf "$work"' EXIT
instr() { # the instructions of a run of $2 s
    valgrind --tool=callgrind --callgrind-out-file=/dev/null $1 --analysis transient \
        --out "$work/cg" -q --duration "$2s" 2>&1 | sed -n 's/.*Collected : //p'
}
clock() { # task-clock ms of a run of $2
    perf stat -e task-clock -x, $1 --analysis transient --out "$work/pf" -q --duration "$2" \
        2>&1 >/dev/null | grep task-clock | cut -d, -f1
}
for nr in ${MODELS:-14 20}; do
    case $nr in
        14) model="$here/../models/dual_rotor_intershaft.rotor" ;;
        20) model="$here/models/dual_rotor_intershaft_20.rotor" ;;
        *) echo "MODELS: 14 or 20, not $nr" >&2; exit 2 ;;
    esac
    n=$(grep -n '^analysis transient' "$model" | cut -d: -f1)
    { head -n $((n - 1)) "$model"
      echo "analysis transient { duration 1.5 s; step 20 us; method rk4; every 100; record LP.IS, HP.IS, IS; }"
    } > "$work/ds$nr.rotor"
    int="$build/whirl run $work/ds$nr.rotor"
    gen="$work/gen$nr"
    solvers="int gen"
    if ! "$build/whirl" build "$work/ds$nr.rotor" -o "$gen" -q 2>/dev/null; then
        echo "gen: this whirl builds no generated RK4 solver (before 2026-12-17 afternoon)"
        solvers=int
    fi
    if [ -z "${NO_VALGRIND:-}" ] && command -v valgrind >/dev/null; then
        for s in $solvers; do
            a=$(instr "${!s}" 0.02) b=$(instr "${!s}" 0.04)
            echo "$nr rollers $s: $(( (b - a) / 1000 )) instructions per RK4 step"
        done
    fi
    if command -v perf >/dev/null; then
        for i in $(seq "$repeats"); do
            for s in $solvers; do
                run=$(clock "${!s}" 1.5s) start=$(clock "${!s}" 0.002s)
                echo "$nr rollers $s round $i: $run ms per run, $start ms start-up," \
                    "$(awk -v r="$run" -v s="$start" 'BEGIN { printf "%.2f", (r - s) / 74.9 }') us per step"
            done
        done
    fi
done
