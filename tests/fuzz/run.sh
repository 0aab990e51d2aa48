#!/bin/sh
# Run the libFuzzer harness for a bounded, reproducible time (make test):
#   tests/fuzz/run.sh [BUILD_DIR [RUNS [SECONDS]]]   (defaults build-fuzz 20000 45)
# Seed 1 and one job: every run tries the same inputs in the same order,
# starting from the corpus kept here (corpus/, seeds/, models/), and stops
# after RUNS inputs or SECONDS, whichever comes first.  New inputs go to
# BUILD_DIR/corpus (emptied first), never into the repository; a crash is
# written to BUILD_DIR/crash-* and fails the run.  To keep what a run
# found: fuzz_front -merge=1 tests/fuzz/corpus BUILD_DIR/corpus
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
B=${1:-build-fuzz}
RUNS=${2:-20000}
SECS=${3:-45}
rm -rf "$B/corpus"
mkdir -p "$B/corpus"
"$B/fuzz_front" -seed=1 -runs="$RUNS" -max_total_time="$SECS" \
    -dict="$SRC/tests/fuzz/rotor.dict" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$B/" -print_final_stats=1 \
    "$B/corpus" "$SRC/tests/fuzz/corpus" "$SRC/tests/fuzz/seeds" "$SRC/models" \
    >"$B/fuzz.log" 2>&1 || {
    tail -n 60 "$B/fuzz.log"
    echo "fuzz: the front end failed on an input (saved as $B/crash-*); log: $B/fuzz.log" >&2
    exit 1
}
n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$B/fuzz.log")
echo "fuzz: $n inputs (seed 1), no crash, leak or sanitizer report; log: $B/fuzz.log"
