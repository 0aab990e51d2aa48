#!/usr/bin/env bash
# bench/memory.sh — memory and cost per step of a linear FE shaft against its
# size: 2 004, 5 000 and 20 004 DOFs (4 mm Timoshenko elements, two bearings,
# a disk with unbalance, Newmark at 50 us), about 3 s of stepping each.
# Prints DOFs, steps/s (transient.json), ns per step and DOF, the peak RSS
# (/usr/bin/time -v) and the estimate `whirl check` gives.
#
#   bench/memory.sh [BUILD_DIR]
#
# Not a test: the machine is noisy; the numbers are in docs/performance.md.
# BENCH_SMOKE=1 (bench/smoke.sh): the smallest shaft for 200 steps.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
whirl=$build/whirl
work=$(mktemp -d /tmp/whirl-memory.XXXXXX)
trap 'rm -rf "$work"' EXIT

# model NAME SECTIONS ELEMENTS DURATION: SECTIONS sections of 4 m
model() {
    local s="" len=$(($2 * 4000))
    for _ in $(seq 1 "$2"); do s="$s section 4000 mm od 40 mm elements $3;"; done
    cat > "$work/$1.rotor" <<ROTOR
material steel { density 7850 kg/m^3; E 210 GPa; poisson 0.3; }
rotor R {
    speed 1000 rpm;
    shaft steel { $s }
    disk D at $((len / 2 - 80)) mm { od 200 mm; id 40 mm; width 30 mm; material steel;
                                     unbalance 500 g*mm at 0 deg; }
    station MID at $((len / 2)) mm;
}
bearing B1 at R:80 mm { k 1e6 N/m; c 2000 N*s/m; }
bearing B2 at R:$((len - 80)) mm { k 1e6 N/m; c 2000 N*s/m; }
analysis transient { duration $4; step 50 us; method newmark; every 10; record R.D, R.MID; }
ROTOR
}
models="fe2k fe5k fe20k"
if [ "${BENCH_SMOKE:-0}" = 1 ]; then
    model fe2k 1 500 0.01s
    models=fe2k
else
    model fe2k 1 500 1s
    model fe5k 3 415 0.4s
    model fe20k 5 1000 0.1s
fi

printf '| DOFs | steps/s | ns/step/DOF | peak RSS | estimate |\n|---|---|---|---|---|\n'
for m in $models; do
    n=$("$whirl" check "$work/$m.rotor" | sed -n 's/.*DOFs \([0-9]*\) .*/\1/p')
    est=$("$whirl" check "$work/$m.rotor" | sed -n 's/.*memory of transient: about \([^(]*[^ (]\) *(.*/\1/p')
    /usr/bin/time -v "$whirl" run "$work/$m.rotor" --out "$work/$m" -q 2> "$work/time"
    rate=$(sed -n 's/.*"steps_per_s": \([0-9.e+]*\).*/\1/p' "$work/$m/transient/transient.json")
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\)/\1/p' "$work/time")
    awk -v n="$n" -v r="$rate" -v k="$rss" -v e="$est" \
        'BEGIN { printf "| %d | %.0f | %.0f | %.1f MB | %s |\n", n, r, 1e9 / r / n, k * 1.024e-3, e }'
done
