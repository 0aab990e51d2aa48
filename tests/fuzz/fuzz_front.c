/*
 * fuzz_front.c — fuzz harness for the whirl front end.
 *
 * What it is for: feeding arbitrary bytes through the whole front end —
 * lexer, parser, checker (names, units, evaluation, fields), lowering and
 * DOF ordering — plus the diagnostic printer and the IR JSON writer, so
 * that crashes, hangs, sanitizer reports (ASan/UBSan) and leaks (LSan)
 * show up.  Every input must come back with either an IR or diagnostics;
 * nothing else is acceptable.
 *
 * Two ways to build it:
 *
 *   libFuzzer (clang):  link with -fsanitize=fuzzer,address,undefined
 *     against a libwhirl_front.a built with -fsanitize=fuzzer-no-link,
 *     address,undefined, then e.g.
 *       ./fuzz_front -dict=tests/fuzz/rotor.dict -max_len=4096 -timeout=5 \
 *                    corpus/ models/ tests/fuzz/seeds/
 *
 *   standalone (-DFUZZ_STANDALONE, any compiler, no libFuzzer):
 *       fuzz_front FILE...                  run each file once
 *       fuzz_front --mutate SEED N FILE...  also run N deterministic
 *                                           mutants of each file
 *     Mutations (byte flips, insertions, deletions, duplicated/deleted
 *     lines and tokens, spliced-in keywords) come from a fixed-seed
 *     xorshift64* PRNG, so a run is reproducible and can be an ordinary
 *     ctest.  A mutant that crashes can be written out with
 *     FUZZ_SAVE=DIR (each mutant is saved to DIR/last.rotor before it runs).
 *
 * See tests/fuzz/README.md for the build commands and the findings.
 */
#include "compiler/front.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    front_unit unit;
    /* front_compile takes a length, the text need not be NUL-terminated;
       pass the fuzzer's buffer as is so ASan sees any over-read. */
    ir_model *ir = front_compile(&unit, "fuzz.rotor", (const char *)data, size, NULL, 0);

    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    if (mem) {
        diag_print(&unit.diag, mem);
        if (ir) ir_write_json(ir, mem);
        fclose(mem);
    }
    free(buf);

    ir_free(ir);
    front_unit_free(&unit);
    return 0;
}

#ifdef FUZZ_STANDALONE

/* --- deterministic mutation ------------------------------------------------ */

static uint64_t rng_state;

static uint64_t rnd(void)
{
    /* xorshift64* (Vigna 2016) */
    uint64_t x = rng_state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    rng_state = x;
    return x * 0x2545F4914F6CDD1DULL;
}

static size_t rnd_below(size_t n)
{
    return n ? (size_t)(rnd() % n) : 0;
}

typedef struct buf {
    char *p;
    size_t n, cap;
} buf;

static void buf_reserve(buf *b, size_t extra)
{
    if (b->n + extra <= b->cap) return;
    size_t cap = b->cap ? b->cap : 64;
    while (cap < b->n + extra) cap *= 2;
    char *p = realloc(b->p, cap);
    if (!p) {
        perror("fuzz_front");
        exit(2);
    }
    b->p = p;
    b->cap = cap;
}

static void buf_insert(buf *b, size_t at, const char *s, size_t n)
{
    buf_reserve(b, n);
    memmove(b->p + at + n, b->p + at, b->n - at);
    memcpy(b->p + at, s, n);
    b->n += n;
}

static void buf_erase(buf *b, size_t at, size_t n)
{
    if (at > b->n) return;
    if (n > b->n - at) n = b->n - at;
    memmove(b->p + at, b->p + at + n, b->n - at - n);
    b->n -= n;
}

/* Line [*s, *e) containing position at (e includes the newline). */
static void line_around(const buf *b, size_t at, size_t *s, size_t *e)
{
    size_t a = at, z = at;
    while (a > 0 && b->p[a - 1] != '\n') a--;
    while (z < b->n && b->p[z] != '\n') z++;
    if (z < b->n) z++;
    *s = a;
    *e = z;
}

static int tok_char(unsigned char c)
{
    return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' ||
           c == '.' || c >= 0x80;
}

/* Token [*s, *e) around position at: a run of word characters, or one
   punctuation byte. */
static void token_around(const buf *b, size_t at, size_t *s, size_t *e)
{
    if (at >= b->n) {
        *s = *e = b->n;
        return;
    }
    size_t a = at, z = at + 1;
    if (tok_char((unsigned char)b->p[at])) {
        while (a > 0 && tok_char((unsigned char)b->p[a - 1])) a--;
        while (z < b->n && tok_char((unsigned char)b->p[z])) z++;
    }
    *s = a;
    *e = z;
}

static const char *const words[] = {
    "rotor",     "rigid",     "material", "bearing",    "analysis", "param",  "dofs",
    "shaft",     "section",   "disk",     "mass",       "station",  "od",     "id",
    "at",        "to",        "step",     "elements",   "speed",    "speeds", "modes",
    "campbell",  "reference", "pedestal", "k",          "c",        "kxx",    "kxy",
    "kyx",       "kyy",       "cxx",      "cyy",        "kzz",      "czz",    "unbalance",
    "density",   "E",         "G",        "poisson",    "width",    "Id",     "Ip",
    "cg",        "lateral",   "torsion",  "axial",      "all",      "mm",     "m",
    "rpm",       "GPa",       "N/m",      "N*s/m",      "kg/m^3",   "g*mm",   "kg*m^2",
    "deg",       "rad/s",     "Hz",       "..",         ":",        "{",      "}",
    ";",         ",",         "(",        ")",          "=",        "+",      "-",
    "*",         "/",         "^",        ".",          "\"",       "#",      "\n",
    " ",         "0",         "1",        "-1",         "1e308",    "1e-320", "1e19",
    "0.5",       "1000",      "1001",     "pi",         "sqrt(",    "min(",   "atan2(",
    "log(",      "R",         "LP",       "HP",         "steel",    "A",      "B",
    "\xc2\xb5m", "\xff",      "0x10",     "9999999999",
};
enum { NWORDS = sizeof words / sizeof words[0] };

static void mutate_once(buf *b)
{
    static const char interesting[] = "{};:,.()=+-*/^\"#\n \t0123456789eEmx_\x00\x7f\x80\xc2\xb5";
    size_t at = rnd_below(b->n + 1);
    switch (rnd_below(10)) {
    case 0: /* flip a bit */
        if (b->n) b->p[rnd_below(b->n)] ^= (char)(1u << rnd_below(8));
        break;
    case 1: { /* insert an interesting or random byte */
        char c = rnd_below(2) ? interesting[rnd_below(sizeof interesting - 1)] : (char)rnd();
        buf_insert(b, at, &c, 1);
        break;
    }
    case 2: /* delete a few bytes */ buf_erase(b, at, 1 + rnd_below(4)); break;
    case 3: { /* duplicate a line */
        size_t s, e;
        line_around(b, at < b->n ? at : (b->n ? b->n - 1 : 0), &s, &e);
        if (e > s) {
            char *copy = malloc(e - s);
            if (!copy) exit(2);
            memcpy(copy, b->p + s, e - s);
            buf_insert(b, e, copy, e - s);
            free(copy);
        }
        break;
    }
    case 4: { /* delete a line */
        size_t s, e;
        line_around(b, at < b->n ? at : (b->n ? b->n - 1 : 0), &s, &e);
        buf_erase(b, s, e - s);
        break;
    }
    case 5: { /* duplicate a token */
        size_t s, e;
        token_around(b, at, &s, &e);
        if (e > s) {
            char *copy = malloc(e - s + 1);
            if (!copy) exit(2);
            memcpy(copy, b->p + s, e - s);
            copy[e - s] = ' ';
            buf_insert(b, e, copy, e - s + 1);
            free(copy);
        }
        break;
    }
    case 6: { /* delete a token */
        size_t s, e;
        token_around(b, at, &s, &e);
        buf_erase(b, s, e - s);
        break;
    }
    case 7: { /* replace a token with a keyword */
        size_t s, e;
        token_around(b, at, &s, &e);
        buf_erase(b, s, e - s);
        const char *w = words[rnd_below(NWORDS)];
        buf_insert(b, s, w, strlen(w));
        break;
    }
    case 8: { /* insert a keyword with spaces */
        const char *w = words[rnd_below(NWORDS)];
        buf_insert(b, at, " ", 1);
        buf_insert(b, at + 1, w, strlen(w));
        buf_insert(b, at + 1 + strlen(w), " ", 1);
        break;
    }
    default: { /* copy a random chunk elsewhere (splice within the file) */
        if (!b->n) break;
        size_t from = rnd_below(b->n), n = 1 + rnd_below(64);
        if (n > b->n - from) n = b->n - from;
        char *copy = malloc(n);
        if (!copy) exit(2);
        memcpy(copy, b->p + from, n);
        buf_insert(b, rnd_below(b->n + 1), copy, n);
        free(copy);
        break;
    }
    }
}

static void save_last(const char *dir, const buf *b)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/last.rotor", dir);
    FILE *f = fopen(path, "wb");
    if (!f) return;
    fwrite(b->p, 1, b->n, f);
    fclose(f);
}

/* Run the input through the entry point from a heap copy of exactly its size. */
static void run(const char *p, size_t n)
{
    uint8_t *copy = malloc(n ? n : 1);
    if (!copy) exit(2);
    memcpy(copy, p, n);
    LLVMFuzzerTestOneInput(copy, n);
    free(copy);
}

static void usage(void)
{
    fprintf(stderr, "usage: fuzz_front FILE...\n"
                    "       fuzz_front --mutate SEED N FILE...\n");
    exit(2);
}

int main(int argc, char **argv)
{
    int first = 1;
    unsigned long long seed = 0;
    long nmut = 0;
    if (argc > 1 && strcmp(argv[1], "--mutate") == 0) {
        if (argc < 5) usage();
        char *end;
        seed = strtoull(argv[2], &end, 0);
        if (*end) usage();
        nmut = strtol(argv[3], &end, 0);
        if (*end || nmut < 0) usage();
        first = 4;
    }
    if (first >= argc) usage();
    const char *save = getenv("FUZZ_SAVE");
    long runs = 0;
    for (int i = first; i < argc; i++) {
        size_t len;
        char *text = front_read_file(argv[i], &len);
        if (!text) {
            perror(argv[i]);
            return 2;
        }
        run(text, len);
        runs++;
        for (long k = 0; k < nmut; k++) {
            /* seed per (file, variant) so any single mutant can be replayed */
            rng_state = (seed ^ 0x9E3779B97F4A7C15ULL * (uint64_t)(i - first + 1)) +
                        0xD1B54A32D192ED03ULL * (uint64_t)(k + 1);
            if (!rng_state) rng_state = 1;
            buf b = {0};
            buf_insert(&b, 0, text, len);
            int steps = 1 + (int)rnd_below(8);
            for (int s = 0; s < steps; s++) mutate_once(&b);
            if (b.n > 65536) b.n = 65536;
            if (save) save_last(save, &b);
            run(b.p ? b.p : "", b.n);
            free(b.p);
            runs++;
        }
        free(text);
    }
    fprintf(stderr, "fuzz_front: %ld inputs, no crash\n", runs);
    return 0;
}

#endif /* FUZZ_STANDALONE */
