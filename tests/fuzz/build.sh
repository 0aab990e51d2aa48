#!/bin/sh
# Build the front-end fuzz harness outside the main build tree.
#   tests/fuzz/build.sh [BUILD_DIR]      (default /tmp/fuzzbuild)
# Produces BUILD_DIR/fuzz_front (libFuzzer) and BUILD_DIR/fuzz_front_standalone.
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
B=${1:-/tmp/fuzzbuild}
# -fsanitize=fuzzer-no-link gives the libraries the coverage instrumentation
# libFuzzer needs; WHIRL_SANITIZE adds ASan+UBSan (no recovery).
cmake -S "$SRC" -B "$B" -DCMAKE_C_COMPILER=clang -DWHIRL_SANITIZE=ON \
      -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS=-fsanitize=fuzzer-no-link >/dev/null
cmake --build "$B" --target whirl_compiler -j"${JOBS:-2}"
CFLAGS="-g -O1 -Wall -Wextra -D_XOPEN_SOURCE=700 -DWHIRL_VERSION=\"fuzz\" \
 -I$SRC -I$B -fno-omit-frame-pointer"
LIBS="$B/libwhirl_compiler.a $B/libwhirl_grammar.a $B/libwhirl_ir.a $B/libwhirl_laws.a \
 $B/libwhirl_base.a -lm"
clang $CFLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
      "$SRC/tests/fuzz/fuzz_front.c" $LIBS -o "$B/fuzz_front"
clang $CFLAGS -DFUZZ_STANDALONE -fsanitize=fuzzer-no-link,address,undefined \
      -fno-sanitize-recover=all "$SRC/tests/fuzz/fuzz_front.c" $LIBS -o "$B/fuzz_front_standalone"
echo "built $B/fuzz_front $B/fuzz_front_standalone"
