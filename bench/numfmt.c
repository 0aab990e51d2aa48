/*
 * numfmt.c — what the transient writer thread costs, piece by piece, in
 * CPU time (CLOCK_PROCESS_CPUTIME_ID, one thread): nf_g17 per value
 * (runtime/base/numfmt.h; snprintf's "%.17g" beside it), and per row the
 * writer's sink as runtime/drive/transient.c runs it on a block of 2048
 * rows — the CSV text (tab_write_rows), the column statistics
 * (rstat_cols_rows) and the NPY append (npy_stream_rows) — each alone and
 * together, into files under /tmp.
 * Best of 7 passes.  The values are a results table (an .npy that `whirl
 * run` wrote, e.g. jeffcott_rub's transient.npy), or without one 50 000
 * rows of 13 values log-uniform over 1e-15 .. 1e9, a quarter of them 0.
 *
 *   cc -O2 -I. bench/numfmt.c runtime/base/numfmt.c runtime/base/json.c \
 *      runtime/io/table.c runtime/io/outfile.c runtime/io/npy.c \
 *      runtime/io/runstats.c -lm -o /tmp/numfmt && /tmp/numfmt [TABLE.npy]
 */
#define _POSIX_C_SOURCE 200809L

#include "runtime/base/numfmt.h"
#include "runtime/io/npy.h"
#include "runtime/io/runstats.h"
#include "runtime/io/table.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* The rows of a 2-D float64 .npy (format 1.0 or 2.0); NULL if it is not one. */
static double *read_npy(const char *path, long *nrows, int *ncols)
{
    FILE *f = fopen(path, "rb");
    unsigned char h[12];
    if (!f || fread(h, 1, 10, f) != 10 || memcmp(h, "\x93NUMPY", 6) != 0) return NULL;
    size_t hl = h[8] | (size_t)h[9] << 8;
    if (h[6] >= 2) {
        if (fread(h + 10, 1, 2, f) != 2) return NULL;
        hl |= (size_t)h[10] << 16 | (size_t)h[11] << 24;
    }
    char *dict = calloc(hl + 1, 1);
    long r = 0, c = 0;
    char *shape;
    if (!dict || fread(dict, 1, hl, f) != hl || !strstr(dict, "'<f8'") ||
        !(shape = strstr(dict, "'shape': (")) || sscanf(shape, "'shape': (%ld, %ld)", &r, &c) != 2)
        return NULL;
    double *v = malloc((size_t)(r * c) * sizeof *v);
    if (!v || fread(v, sizeof *v, (size_t)(r * c), f) != (size_t)(r * c)) return NULL;
    fclose(f);
    free(dict);
    *nrows = r, *ncols = (int)c;
    return v;
}

static double *synthetic(long nrows, int ncols)
{
    double *v = malloc((size_t)nrows * ncols * sizeof *v);
    uint64_t s = 0x9e3779b97f4a7c15u;
    for (long i = 0; i < nrows * ncols; i++) {
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        double u = (double)(s >> 11) / 9007199254740992.0;
        v[i] = (s & 3) == 0 ? 0.0 : (s & 4 ? -1 : 1) * pow(10, -15 + 24 * u);
    }
    return v;
}

typedef struct table {
    const double *v;
    long nrows;
    int ncols;
} table;

enum { PASSES = 7, BLOCK_ROWS = 2048 };

static double pass_g17(const table *t)
{
    char buf[NF_G17_MAX];
    long n = t->nrows * t->ncols, len = 0;
    double t0 = cpu_now();
    for (long i = 0; i < n; i++) len += nf_g17(t->v[i], buf);
    double dt = cpu_now() - t0;
    if (len == 0) puts("");
    return dt / n;
}

static double pass_printf(const table *t)
{
    char buf[64];
    long n = t->nrows * t->ncols < 100000 ? t->nrows * t->ncols : 100000, len = 0;
    double t0 = cpu_now();
    for (long i = 0; i < n; i++) len += snprintf(buf, sizeof buf, "%.17g", t->v[i]);
    double dt = cpu_now() - t0;
    if (len == 0) puts("");
    return dt / n;
}

/* The writer's sink on every row: parts is a mask of 1 CSV, 2 statistics,
   4 NPY.  CPU seconds per row. */
static double pass_sink(const table *t, int parts)
{
    char err[256];
    const char **names = malloc((size_t)t->ncols * sizeof *names);
    for (int c = 0; c < t->ncols; c++) names[c] = tab_name("c%d", c);
    tab_writer *csv = tab_open("/tmp/bench-numfmt.csv", t->ncols, names, NULL, err, sizeof err);
    npy_stream *npy = npy_stream_open("/tmp/bench-numfmt.npy", t->ncols, err, sizeof err);
    rstat_cols st;
    rstat_cols_init(&st, t->ncols);
    if (!csv || !npy) fprintf(stderr, "%s\n", err), exit(1);
    double t0 = cpu_now();
    for (long r0 = 0; r0 < t->nrows; r0 += BLOCK_ROWS) {
        long nb = t->nrows - r0 < BLOCK_ROWS ? t->nrows - r0 : BLOCK_ROWS;
        const double *rows = t->v + r0 * t->ncols;
        if (parts & 1) tab_write_rows(csv, rows, nb);
        if (parts & 2) rstat_cols_rows(&st, rows, nb);
        if (parts & 4) npy_stream_rows(npy, rows, nb);
    }
    double dt = cpu_now() - t0;
    tab_close(csv, 0, err, sizeof err);
    npy_stream_close(npy, 0, err, sizeof err);
    rstat_cols_free(&st);
    for (int c = 0; c < t->ncols; c++) free((void *)names[c]);
    free(names);
    return dt / t->nrows;
}

static double best(double (*fn)(const table *), const table *t)
{
    double b = INFINITY;
    for (int i = 0; i < PASSES; i++) b = fmin(b, fn(t));
    return b;
}

static double best_sink(const table *t, int parts)
{
    double b = INFINITY;
    for (int i = 0; i < PASSES; i++) b = fmin(b, pass_sink(t, parts));
    return b;
}

int main(int argc, char **argv)
{
    table t = {.nrows = 50000, .ncols = 13};
    double *v = argc > 1 ? read_npy(argv[1], &t.nrows, &t.ncols) : synthetic(t.nrows, t.ncols);
    if (!v) return fprintf(stderr, "%s: not a 2-D float64 .npy\n", argv[1]), 1;
    t.v = v;
    printf("%ld rows of %d values (%s), CPU time, best of %d\n", t.nrows, t.ncols,
           argc > 1 ? argv[1] : "synthetic", PASSES);
    printf("nf_g17            %7.1f ns a value\n", 1e9 * best(pass_g17, &t));
    printf("snprintf %%.17g    %7.1f ns a value\n", 1e9 * best(pass_printf, &t));
    printf("CSV text           %6.3f us a row\n", 1e6 * best_sink(&t, 1));
    printf("statistics         %6.3f us a row\n", 1e6 * best_sink(&t, 2));
    printf("NPY append         %6.3f us a row\n", 1e6 * best_sink(&t, 4));
    printf("the whole sink     %6.3f us a row\n", 1e6 * best_sink(&t, 7));
    free(v);
    return 0;
}
