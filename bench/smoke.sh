#!/usr/bin/env bash
# bench/smoke.sh — every benchmark of `make bench` once, on its smallest
# models and shortest runs (BENCH_SMOKE=1), so that a benchmark that no
# longer builds or runs fails the test suite (the test bench_smoke) rather
# than rotting until someone next measures.  No timing is asserted: the
# numbers of a smoke run mean nothing.  What is checked is that each script
# runs to its end, that the interpreter and the generated solver write the
# same tables, and that the hand-written baseline (bench/hand), reading the
# system through `--write-system`, ends where the interpreter does.
#
#   bench/smoke.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
work=$(mktemp -d /tmp/whirl-smoke.XXXXXX)
trap 'rm -rf "$work"' EXIT
export BENCH_SMOKE=1
step() { echo "== $*"; "$@" > "$work/out" 2> "$work/err" || { cat "$work/out" "$work/err"; echo "bench smoke: '$*' failed" >&2; exit 1; }; cat "$work/out" | tee -a "$work/all"; }
step "$build/whirl" script "$here/interpreter.lua" 1 smoke "$work/lua"
step "$here/codegen.sh" 1 "$build"
step "$here/memory.sh" "$build"
step "$here/output.sh" 1 "$build"
# a table row of a number that did not come out ("| jeffcott_rub | 4 | 0 |" or "nan")
if grep -E '\| (0|nan|-nan|inf)( |\|)' "$work/all" > /dev/null; then
    echo "bench smoke: a benchmark printed an empty number" >&2
    exit 1
fi
echo "bench smoke: every benchmark ran"
