/*
 * test_results_io.c — result-file writers: .npy (exact header bytes and an
 * independent reader), CSV tables (round trip, many rows at once against
 * snprintf's text, the summary's column statistics by hand, append after a torn write, atomicity),
 * the progress bar (silent when off, two threads), the run metadata and the run's warnings
 * (bounded, keyed, from threads).  A plain program: exits non-zero on failure.
 */
#include "runtime/base/json.h"
#include "runtime/io/npy.h"
#include "runtime/io/progress.h"
#include "runtime/io/runinfo.h"
#include "runtime/io/runstats.h"
#include "runtime/io/table.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static int failures, checks;

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        checks++;                                                                                  \
        if (!(cond)) {                                                                             \
            failures++;                                                                            \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);               \
        }                                                                                          \
    } while (0)

static char dir[256];

static const char *in_dir(const char *name)
{
    static char paths[8][512];
    static int next;
    char *p = paths[next++ % 8];
    snprintf(p, 512, "%s/%s", dir, name);
    return p;
}

/* Whole file (malloc'ed, NUL-terminated) or NULL. */
static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap);
    for (size_t got; b && (got = fread(b + n, 1, cap - n - 1, f)) > 0;) {
        n += got;
        if (n + 1 == cap) b = realloc(b, cap *= 2);
    }
    fclose(f);
    if (b) b[n] = '\0';
    if (len) *len = n;
    return b;
}

static void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

static int file_is(const char *path, const char *want)
{
    size_t n;
    char *got = slurp(path, &n);
    int same = got && n == strlen(want) && memcmp(got, want, n) == 0;
    if (!same)
        fprintf(stderr, "%s holds:\n%s\n--- expected:\n%s\n", path, got ? got : "(none)", want);
    free(got);
    return same;
}

/* Files in the test folder whose name contains ".tmp." (left-over temporaries). */
static int temporaries(void)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) n += strstr(e->d_name, ".tmp.") != NULL;
    if (d) closedir(d);
    return n;
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* --- an independent .npy reader ---------------------------------------------------- */

typedef struct npy_read {
    int ndim;
    long shape[2];
    long count;
    double *data;
    size_t data_at;
} npy_read;

/* Parse "(a, b)", "(a,)" after "'shape': ". */
static int parse_shape(const char *s, npy_read *r)
{
    s = strstr(s, "'shape': (");
    if (!s) return -1;
    s += strlen("'shape': (");
    r->ndim = 0;
    while (*s != ')') {
        char *end;
        long v = strtol(s, &end, 10);
        if (end == s || r->ndim == 2) return -1;
        r->shape[r->ndim++] = v;
        s = end;
        if (*s == ',') s++;
        while (*s == ' ') s++;
    }
    return 0;
}

static double le_double(const unsigned char *b)
{
    uint64_t u = 0;
    for (int i = 7; i >= 0; i--) u = u << 8 | b[i];
    double d;
    memcpy(&d, &u, 8);
    return d;
}

/* Read a '<f8' C-order .npy file; 0 or −1 (layout broken). */
static int npy_load(const char *path, npy_read *r)
{
    size_t len;
    unsigned char *b = (unsigned char *)slurp(path, &len);
    memset(r, 0, sizeof *r);
    if (!b || len < 10 || memcmp(b, "\x93NUMPY\x01\x00", 8) != 0) return free(b), -1;
    size_t hlen = b[8] | (size_t)b[9] << 8;
    r->data_at = 10 + hlen;
    char *head = (char *)b + 10;
    int ok = r->data_at <= len && r->data_at % 64 == 0 && head[hlen - 1] == '\n' &&
             memchr(head, '\0', hlen) == NULL;
    if (ok) head[hlen - 1] = '\0';
    ok = ok && strncmp(head, "{'descr': '<f8', 'fortran_order': False, 'shape': (", 51) == 0 &&
         parse_shape(head, r) == 0;
    r->count = ok ? (r->ndim == 1 ? r->shape[0] : r->shape[0] * r->shape[1]) : 0;
    ok = ok && len == r->data_at + 8 * (size_t)r->count;
    if (ok && r->count) r->data = malloc(8 * (size_t)r->count);
    for (long i = 0; ok && i < r->count; i++) r->data[i] = le_double(b + r->data_at + 8 * i);
    free(b);
    return ok ? 0 : -1;
}

/* --- npy tests --------------------------------------------------------------------- */

#define SPACES10 "          "

static void test_npy_header_bytes(void)
{
    char err[256];
    const double a[6] = {1, 2, 3, 4, 5, 6};
    CHECK(npy_write_f64(in_dir("a.npy"), a, 2, 3, err, sizeof err) == 0);
    /* 10 preamble bytes + 59 dict + 58 spaces + '\n' = 128: data at 128. */
    const char want[] =
        "\x93NUMPY\x01\x00\x76\x00"
        "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }" SPACES10 SPACES10 SPACES10
            SPACES10 SPACES10 "        \n";
    size_t len;
    char *got = slurp(in_dir("a.npy"), &len);
    CHECK(sizeof want - 1 == 128);
    CHECK(got && len == 128 + 6 * 8);
    CHECK(got && memcmp(got, want, 128) == 0);
    /* 1.0 as little-endian binary64: 00 00 00 00 00 00 f0 3f. */
    CHECK(got && memcmp(got + 128, "\0\0\0\0\0\0\xf0\x3f", 8) == 0);
    free(got);

    const double v[5] = {0.5, -1, 1e300, 0, 3};
    CHECK(npy_write_f64(in_dir("v.npy"), v, 5, 0, err, sizeof err) == 0);
    const char want1[] =
        "\x93NUMPY\x01\x00\x76\x00"
        "{'descr': '<f8', 'fortran_order': False, 'shape': (5,), }" SPACES10 SPACES10 SPACES10
            SPACES10 SPACES10 SPACES10 "\n";
    got = slurp(in_dir("v.npy"), &len);
    CHECK(sizeof want1 - 1 == 128);
    CHECK(got && len == 128 + 5 * 8 && memcmp(got, want1, 128) == 0);
    free(got);
}

static void test_npy_round_trip(void)
{
    char err[256];
    double a[6] = {1.0 / 3, -0.0, 1e-300, DBL_MAX, 5e-324, NAN};
    CHECK(npy_write_f64(in_dir("r.npy"), a, 2, 3, err, sizeof err) == 0);
    npy_read r;
    CHECK(npy_load(in_dir("r.npy"), &r) == 0);
    CHECK(r.ndim == 2 && r.shape[0] == 2 && r.shape[1] == 3 && r.data_at == 128);
    for (int i = 0; i < 6 && r.count == 6; i++) CHECK(same_bits(r.data[i], a[i]));
    free(r.data);

    CHECK(npy_write_f64(in_dir("v.npy"), a, 6, 0, err, sizeof err) == 0);
    CHECK(npy_load(in_dir("v.npy"), &r) == 0);
    CHECK(r.ndim == 1 && r.shape[0] == 6);
    for (int i = 0; i < 6 && r.count == 6; i++) CHECK(same_bits(r.data[i], a[i]));
    free(r.data);

    CHECK(npy_write_f64(in_dir("e.npy"), NULL, 0, 4, err, sizeof err) == 0);
    CHECK(npy_load(in_dir("e.npy"), &r) == 0 && r.ndim == 2 && r.shape[0] == 0 && r.count == 0);
    CHECK(npy_write_f64(in_dir("bad.npy"), a, -1, 3, err, sizeof err) == -1);
    CHECK(strstr(err, "bad array shape") != NULL);
}

static void test_npy_stream(void)
{
    char err[256];
    npy_stream *s = npy_stream_open(in_dir("s.npy"), 3, err, sizeof err);
    CHECK(s != NULL);
    double rows[3 * 7];
    long k = 0;
    while (k < 1000) {
        long m = k % 2 ? 1 : 7; /* chunks of 1 and 7 rows */
        if (m > 1000 - k) m = 1000 - k;
        for (long i = 0; i < m; i++)
            for (int j = 0; j < 3; j++) rows[3 * i + j] = (double)(k + i) + j / 10.0;
        CHECK(npy_stream_rows(s, rows, m) == 0);
        k += m;
    }
    CHECK(npy_stream_count(s) == 1000);
    CHECK(npy_stream_close(s, 1, err, sizeof err) == 0);
    npy_read r;
    CHECK(npy_load(in_dir("s.npy"), &r) == 0);
    CHECK(r.ndim == 2 && r.shape[0] == 1000 && r.shape[1] == 3);
    int bad = 0;
    for (long i = 0; i < r.count; i++) bad += r.data[i] != (double)(i / 3) + (i % 3) / 10.0;
    CHECK(r.count == 3000 && bad == 0);
    free(r.data);

    s = npy_stream_open(in_dir("s1.npy"), 0, err, sizeof err); /* 1-D */
    for (int i = 0; i < 5; i++) {
        double x = i * 0.5;
        CHECK(npy_stream_rows(s, &x, 1) == 0);
    }
    CHECK(npy_stream_close(s, 1, err, sizeof err) == 0);
    CHECK(npy_load(in_dir("s1.npy"), &r) == 0 && r.ndim == 1 && r.shape[0] == 5);
    CHECK(r.count == 5 && r.data[4] == 2.0);
    free(r.data);
}

/* --- CSV tables -------------------------------------------------------------------- */

static void test_csv_round_trip(void)
{
    char err[256];
    const char *names[3] = {"t_s", "a,b", "say \"hi\""};
    const double v[][3] = {{1e-300, -0.0, NAN},
                           {1.0 / 3, DBL_MAX, 5e-324},
                           {-2.5e-308, INFINITY, 0.1},
                           {123456789012345678.0, -1.0 / 7, 1e22}};
    tab_writer *t = tab_open(in_dir("rt.csv"), 3, names, NULL, err, sizeof err);
    CHECK(t != NULL);
    for (int i = 0; i < 4; i++) CHECK(tab_row(t, v[i]) == 0);
    CHECK(tab_rows(t) == 4);
    CHECK(tab_close(t, 1, err, sizeof err) == 0);

    char *text = slurp(in_dir("rt.csv"), NULL);
    const char *head = "t_s,\"a,b\",\"say \"\"hi\"\"\"\n1e-300,-0,nan\n";
    CHECK(text && strncmp(text, head, strlen(head)) == 0);
    free(text);
    for (int c = 0; c < 3; c++) {
        double *col;
        long n;
        CHECK(tab_read_column(in_dir("rt.csv"), names[c], &col, &n, err, sizeof err) == 0);
        CHECK(n == 4);
        for (int i = 0; i < 4 && n == 4; i++)
            CHECK(isnan(v[i][c]) ? isnan(col[i]) : same_bits(col[i], v[i][c]));
        free(col);
    }
    double *col = NULL;
    long n = 7;
    CHECK(tab_read_column(in_dir("rt.csv"), "nope", &col, &n, err, sizeof err) == -1);
    CHECK(col == NULL && n == 0 && strstr(err, "no column \"nope\"") != NULL);
    const char *bad[2] = {"x", "line\nbreak"};
    CHECK(tab_open(in_dir("bad.csv"), 2, bad, NULL, err, sizeof err) == NULL);
    CHECK(access(in_dir("bad.csv"), F_OK) != 0);
}

/* tab_write_rows: 6 000 rows of 13 columns (about 1.3 MB of text, so many
   chunks), given in pieces of 1, 7, 2 500 rows and the rest, against the
   text made by snprintf's "%.17g" field by field ("nan" for a NaN, as the
   header says), byte for byte; the same rows through an append-mode
   writer (which writes row by row) too. */
static void test_csv_block_rows(void)
{
    enum { ROWS = 6000, COLS = 13 };
    char err[256], cell[64];
    const char *names[COLS];
    for (int c = 0; c < COLS; c++) names[c] = tab_name("c%d", c);
    double *v = malloc(sizeof(double) * ROWS * COLS);
    size_t cap = (size_t)ROWS * COLS * 26 + 4096, n = 0;
    char *want = malloc(cap);
    n += (size_t)snprintf(want, cap, "c0");
    for (int c = 1; c < COLS; c++) n += (size_t)snprintf(want + n, cap - n, ",c%d", c);
    want[n++] = '\n';
    const double odd[] = {NAN, INFINITY, -INFINITY, -0.0, 0.0, 5e-324, DBL_MAX, 1e16, 1e-5};
    uint64_t r = 88172645463325252u;
    for (long i = 0; i < ROWS * COLS; i++) {
        r ^= r << 13, r ^= r >> 7, r ^= r << 17;
        double x = (double)(r >> 11) / 9007199254740992.0;
        v[i] = i % 37 == 0 ? odd[i / 37 % 9] : (r & 1 ? -1 : 1) * pow(10, -12 + 20 * x);
        if (isnan(v[i]))
            strcpy(cell, "nan");
        else
            snprintf(cell, sizeof cell, "%.17g", v[i]);
        n += (size_t)snprintf(want + n, cap - n, "%s%c", cell, i % COLS + 1 < COLS ? ',' : '\n');
    }
    const long piece[] = {1, 7, 2500, ROWS - 2508};
    tab_writer *t = tab_open(in_dir("block.csv"), COLS, names, NULL, err, sizeof err);
    tab_writer *a =
        tab_open_append(in_dir("block_append.csv"), COLS, names, NULL, NULL, err, sizeof err);
    CHECK(t != NULL && a != NULL);
    for (int k = 0, at = 0; k < 4 && t && a; at += (int)piece[k++]) {
        CHECK(tab_write_rows(t, v + (size_t)at * COLS, piece[k]) == piece[k]);
        CHECK(tab_write_rows(a, v + (size_t)at * COLS, piece[k]) == piece[k]);
    }
    CHECK(tab_rows(t) == ROWS && tab_rows(a) == ROWS);
    CHECK(tab_close(t, 1, err, sizeof err) == 0 && tab_close(a, 1, err, sizeof err) == 0);
    for (int f = 0; f < 2; f++) {
        size_t len = 0;
        char *got = slurp(in_dir(f ? "block_append.csv" : "block.csv"), &len);
        CHECK(got && len == n && memcmp(got, want, n) == 0);
        free(got);
    }
    for (int c = 0; c < COLS; c++) free((void *)names[c]);
    free(want), free(v);
}

/* The summary's column statistics (runstats.h) over rows k = 1 .. 1001 of
   (time, k, 2k or NaN for odd k, k or ±inf every 10th, −k): by hand, the
   mean of 1 .. N is (N + 1)/2 and the population std sqrt((N² − 1)/12) —
   501 and sqrt(83500) for N = 1001; of the 500 even k (2k = 4j, j = 1 ..
   500), 4 · 250.5 and 4 · sqrt((500² − 1)/12); the non-finite values are
   left out (901 finite in the fourth column).  The block
   update (rstat_cols_rows, in two pieces) gives the same bits as the row
   update. */
static void test_run_stats(void)
{
    enum { N = 1001, C = 5 };
    double rows[N][C];
    for (int k = 1; k <= N; k++) {
        double *r = rows[k - 1];
        r[0] = 0.1 * k, r[1] = k, r[2] = k % 2 ? NAN : 2.0 * k, r[4] = -k;
        r[3] = k % 10 ? (double)k : k % 20 ? INFINITY : -INFINITY;
    }
    rstat_cols a, b;
    CHECK(rstat_cols_init(&a, C) == 0 && rstat_cols_init(&b, C) == 0);
    for (int k = 0; k < N; k++) rstat_cols_row(&a, rows[k]);
    rstat_cols_rows(&b, rows[0], 400);
    rstat_cols_rows(&b, rows[400], N - 400);
    CHECK(a.nrows == N && b.nrows == N);
    CHECK(fabs(a.mean[1] - 501) < 1e-12 * 501 &&
          fabs(sqrt(a.m2[1] / a.count[1]) - sqrt(83500.0)) < 1e-12 * 289);
    CHECK(a.count[2] == 500 && fabs(a.mean[2] - 1002) < 1e-12 * 1002);
    CHECK(fabs(sqrt(a.m2[2] / a.count[2]) - 4 * sqrt((500.0 * 500 - 1) / 12)) < 1e-12 * 578);
    CHECK(a.count[3] == N - 100 && a.lo[3] == 1 && a.hi[3] == N);
    CHECK(a.lo[1] == 1 && a.hi[1] == N && a.lo[4] == -N && a.hi[4] == -1);
    for (int c = 1; c < C; c++)
        CHECK(same_bits(a.mean[c], b.mean[c]) && same_bits(a.m2[c], b.m2[c]) &&
              same_bits(a.lo[c], b.lo[c]) && same_bits(a.hi[c], b.hi[c]) &&
              a.count[c] == b.count[c]);
    rstat_cols_free(&a), rstat_cols_free(&b);
}

/* Units in the header: "name [unit]" cells, read back as the bare name
   (tab_read_column) and as name and unit apart (tab_read_header); a
   column without a unit is its bare name; a unit with a bracket is
   refused (it would not read back). */
static void test_csv_units(void)
{
    char err[256];
    const char *names[4] = {"t", "JR.C.x", "a,b", "point"}, *units[4] = {"s", "m", "N*m", NULL};
    const double row[4] = {0.5, 1e-6, 2, 3};
    tab_writer *t = tab_open(in_dir("units.csv"), 4, names, units, err, sizeof err);
    CHECK(t != NULL && tab_row(t, row) == 0 && tab_close(t, 1, err, sizeof err) == 0);
    char *text = slurp(in_dir("units.csv"), NULL);
    CHECK(text &&
          !strcmp(text, "t [s],JR.C.x [m],\"a,b [N*m]\",point\n0.5,9.9999999999999995e-07,2,3\n"));
    free(text);
    double *col;
    long n;
    CHECK(tab_read_column(in_dir("units.csv"), "JR.C.x", &col, &n, err, sizeof err) == 0 &&
          n == 1 && col[0] == 1e-6);
    free(col);
    CHECK(tab_read_column(in_dir("units.csv"), "a,b", &col, &n, err, sizeof err) == 0 && n == 1 &&
          col[0] == 2);
    free(col);
    char **nm, **un;
    int nc;
    CHECK(tab_read_header(in_dir("units.csv"), &nm, &un, &nc, err, sizeof err) == 0 && nc == 4);
    for (int c = 0; c < 4 && nc == 4; c++) {
        CHECK(!strcmp(nm[c], names[c]));
        CHECK(units[c] ? un[c] && !strcmp(un[c], units[c]) : un[c] == NULL);
    }
    tab_header_free(nm, un, nc);
    const char *bad[1] = {"[m]"};
    CHECK(tab_open(in_dir("bad.csv"), 1, names, bad, err, sizeof err) == NULL);
}

static void test_csv_append(void)
{
    char err[256];
    const char *names[2] = {"speed_rpm", "f_hz"};
    const char *path = in_dir("sweep.csv");
    long present = -1;
    tab_writer *t = tab_open_append(path, 2, names, NULL, &present, err, sizeof err);
    CHECK(t != NULL && present == 0);
    for (int i = 0; i < 3; i++) {
        double row[2] = {1000.0 * i, 0.25 + i};
        CHECK(tab_row(t, row) == 0);
    }
    /* Synced as written: readable before the close. */
    double *col;
    long n;
    CHECK(tab_read_column(path, "f_hz", &col, &n, err, sizeof err) == 0 && n == 3);
    free(col);
    CHECK(tab_close(t, 1, err, sizeof err) == 0);
    const char *three = "speed_rpm,f_hz\n0,0.25\n1000,1.25\n2000,2.25\n";
    CHECK(file_is(path, three));

    /* A crash in the middle of the fourth row. */
    FILE *f = fopen(path, "a");
    fputs("3000,3.2", f);
    fclose(f);
    CHECK(tab_read_column(path, "speed_rpm", &col, &n, err, sizeof err) == 0 && n == 3);
    free(col);
    t = tab_open_append(path, 2, names, NULL, &present, err, sizeof err);
    CHECK(t != NULL && present == 3);
    CHECK(file_is(path, three));
    double row[2] = {3000, 3.25};
    CHECK(tab_row(t, row) == 0);
    CHECK(tab_close(t, 1, err, sizeof err) == 0);
    CHECK(file_is(path, "speed_rpm,f_hz\n0,0.25\n1000,1.25\n2000,2.25\n3000,3.25\n"));
    CHECK(temporaries() == 0);
}

static void test_csv_append_refusals(void)
{
    char err[256];
    const char *names[2] = {"speed_rpm", "f_hz"};
    const char *other[2] = {"speed_rpm", "zeta"};
    const char *path = in_dir("sweep2.csv");
    long present = -1;
    const char *text = "speed_rpm,f_hz\n0,0.25\n1000,1.25\n";
    spit(path, text);
    CHECK(tab_open_append(path, 2, other, NULL, &present, err, sizeof err) == NULL);
    CHECK(strstr(err, "columns differ") != NULL && file_is(path, text));

    const char *broken = "speed_rpm,f_hz\n0,0.25\n1000\n2000,2.25\n1e3";
    spit(path, broken);
    CHECK(tab_open_append(path, 2, names, NULL, &present, err, sizeof err) == NULL);
    CHECK(strstr(err, "line 3 is not a row of 2 numbers") != NULL && file_is(path, broken));

    spit(path, "speed_r"); /* a header cut short: written anew */
    tab_writer *t = tab_open_append(path, 2, names, NULL, &present, err, sizeof err);
    CHECK(t != NULL && present == 0);
    CHECK(tab_close(t, 1, err, sizeof err) == 0);
    CHECK(file_is(path, "speed_rpm,f_hz\n"));
}

/* A writer that is aborted or fails leaves the old file and no temporary. */
static void test_atomicity(void)
{
    char err[256];
    const char *names[1] = {"x"};
    const char *path = in_dir("keep.csv");
    spit(path, "x\n42\n");
    tab_writer *t = tab_open(path, 1, names, NULL, err, sizeof err);
    double one = 1;
    CHECK(t && tab_row(t, &one) == 0);
    CHECK(file_is(path, "x\n42\n")); /* not yet in place */
    CHECK(temporaries() == 1);
    CHECK(tab_close(t, 0, err, sizeof err) == 0);
    CHECK(file_is(path, "x\n42\n") && temporaries() == 0);

    spit(in_dir("keep.npy"), "old");
    npy_stream *s = npy_stream_open(in_dir("keep.npy"), 2, err, sizeof err);
    double row[2] = {1, 2};
    CHECK(s && npy_stream_rows(s, row, 1) == 0);
    CHECK(npy_stream_close(s, 0, err, sizeof err) == 0);
    CHECK(file_is(in_dir("keep.npy"), "old") && temporaries() == 0);

    /* The name is a folder: refused at once (whirl replaces only regular
       files), no temporary left. */
    mkdir(in_dir("adir"), 0777);
    err[0] = '\0';
    CHECK(npy_write_f64(in_dir("adir"), row, 2, 0, err, sizeof err) == -1);
    CHECK(strstr(err, "adir") != NULL && temporaries() == 0);
    t = tab_open(in_dir("adir"), 1, names, NULL, err, sizeof err);
    CHECK(!t && strstr(err, "cannot write") && strstr(err, "not a regular file"));
    CHECK(temporaries() == 0);
    CHECK(npy_write_f64(in_dir("no/such/dir/x.npy"), row, 2, 0, err, sizeof err) == -1);
    CHECK(strstr(err, "No such file") != NULL);
}

/* --- progress bar ------------------------------------------------------------------ */

static void test_prog_format(void)
{
    char buf[128];
    CHECK(strcmp(prog_format(buf, sizeof buf, "modes", 420, 1000, 10.0),
                 "modes [##########--------------]  42% 420/1000 ETA 0:14") == 0);
    CHECK(strcmp(prog_format(buf, sizeof buf, "sweep", 1, 1000, 10.0),
                 "sweep [------------------------]   0% 1/1000 ETA 2:46:30") == 0);
    CHECK(strcmp(prog_format(buf, sizeof buf, "x", 0, 8, 0.0),
                 "x [------------------------]   0% 0/8 ETA --:--") == 0);
    CHECK(strcmp(prog_format(buf, sizeof buf, "x", 8, 8, 3.0),
                 "x [########################] 100% 8/8 ETA 0:00") == 0);
}

/* stderr sent to a file: the bar stays silent (not a TTY) and is NULL. */
static void test_prog_quiet(void)
{
    fflush(stderr);
    int saved = dup(STDERR_FILENO);
    int fd = open(in_dir("stderr.txt"), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    dup2(fd, STDERR_FILENO);
    close(fd);
    prog_bar *on = prog_start("on", 10, 1), *off = prog_start("off", 10, 0);
    for (int i = 1; i <= 10; i++) {
        prog_update(on, i);
        prog_add(off, 1);
    }
    prog_finish(on);
    prog_finish(off);
    fflush(stderr);
    dup2(saved, STDERR_FILENO);
    close(saved);
    CHECK(on == NULL && off == NULL && prog_done(on) == 0);
    CHECK(file_is(in_dir("stderr.txt"), ""));
}

/* Open a pseudo-terminal for stderr; the master's fd, or −1. */
static int pty_stderr(int *saved)
{
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0 || grantpt(m) != 0 || unlockpt(m) != 0) return m >= 0 ? close(m), -1 : -1;
    int s = open(ptsname(m), O_RDWR | O_NOCTTY);
    if (s < 0) return close(m), -1;
    fflush(stderr);
    *saved = dup(STDERR_FILENO);
    dup2(s, STDERR_FILENO);
    close(s);
    fcntl(m, F_SETFL, fcntl(m, F_GETFL) | O_NONBLOCK);
    return m;
}

/* What the terminal received, NUL-terminated (waits for 0.2 s of quiet). */
static size_t drain(int m, char *out, size_t size)
{
    size_t n = 0;
    struct pollfd pf = {.fd = m, .events = POLLIN};
    while (n + 1 < size && poll(&pf, 1, 200) > 0) {
        ssize_t got = read(m, out + n, size - n - 1);
        if (got <= 0) break;
        n += (size_t)got;
    }
    out[n] = '\0';
    return n;
}

enum { PER_THREAD = 200000, SLOW_ITEMS = 100 };

static void *worker(void *arg)
{
    for (int i = 0; i < PER_THREAD; i++) prog_add(arg, 1);
    return NULL;
}

static void *slow_worker(void *arg)
{
    for (int i = 0; i < SLOW_ITEMS; i++) {
        nanosleep(&(struct timespec){0, 3000000}, NULL);
        prog_add(arg, 1);
    }
    return NULL;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int count_draws(const char *out)
{
    int draws = 0;
    for (const char *c = out; (c = strchr(c, '\r')); c++) draws++;
    return draws;
}

/* Items done at a slow pace: redrawn along the way, at most ~10 times a second. */
static void test_prog_rate(void)
{
    int saved = -1, m = pty_stderr(&saved);
    if (m < 0) return;
    double t0 = now_s();
    prog_bar *p = prog_start("rate", 2 * SLOW_ITEMS, 1);
    pthread_t a, b;
    pthread_create(&a, NULL, slow_worker, p);
    pthread_create(&b, NULL, slow_worker, p);
    pthread_join(a, NULL);
    pthread_join(b, NULL);
    prog_finish(p);
    double elapsed = now_s() - t0;
    fflush(stderr);
    dup2(saved, STDERR_FILENO);
    close(saved);
    char out[8192];
    drain(m, out, sizeof out);
    close(m);
    int draws = count_draws(out);
    if (getenv("WHIRL_TEST_VERBOSE")) fprintf(stderr, "rate: %d draws in %.3f s\n", draws, elapsed);
    CHECK(draws >= 3);                     /* start, at least one update, clear */
    CHECK(draws <= 2 + 1 + elapsed / 0.1); /* start, clear, ≤ 10 a second */
}

/* Two threads count into one bar drawn on a pseudo-terminal. */
static void test_prog_threads(void)
{
    int saved = -1, m = pty_stderr(&saved);
    if (m < 0) {
        fprintf(stderr, "note: no pseudo-terminal, two-thread test on a disabled bar\n");
    }
    prog_bar *p = prog_start("threads", 2L * PER_THREAD, 1);
    pthread_t a, b;
    pthread_create(&a, NULL, worker, p);
    pthread_create(&b, NULL, worker, p);
    pthread_join(a, NULL);
    pthread_join(b, NULL);
    long done = prog_done(p);
    nanosleep(&(struct timespec){0, 150000000}, NULL);
    prog_update(p, done); /* 100% shown now if the rate limit held it back */
    prog_finish(p);
    if (m < 0) return;
    fflush(stderr);
    dup2(saved, STDERR_FILENO);
    close(saved);
    char out[8192];
    size_t n = drain(m, out, sizeof out);
    close(m);
    if (getenv("WHIRL_TEST_VERBOSE")) fprintf(stderr, "pty: %zu bytes: %s\n", n, out);
    CHECK(p != NULL && done == 2L * PER_THREAD);
    CHECK(strncmp(out, "\rthreads [", 10) == 0);
    CHECK(strstr(out, "] 100% 400000/400000 ETA 0:00\033[K\r") != NULL);
    CHECK(n >= 4 && strcmp(out + n - 4, "\r\033[K") == 0);
    int draws = count_draws(out);
    CHECK(draws >= 2 && draws <= 102); /* start + percent changes (rate-limited) + clear */
}

/* --- run metadata ------------------------------------------------------------------ */

static void test_run_meta(void)
{
    char *argv[] = {"whirl", "campbell", "models/dual_rotor.rotor", "--set", "N1=9000rpm", NULL};
    run_meta m;
    run_meta_init(&m, "campbell", 5, argv);
    CHECK(m.duration_s < 0 && m.started > 0);
    m.model_path = "models/dual_rotor.rotor";
    m.model_hash = "0123456789abcdef";
    m.solver = "LAPACK dggev";
    CHECK(run_meta_number(&m, "tolerance", 1e-9, NULL) == 0);
    CHECK(run_meta_number(&m, "max_step", 2.5e-4, "s") == 0);
    CHECK(run_meta_text(&m, "ordering", "frequency") == 0);
    m.started = 86400 + 3661; /* 1970-01-02T01:01:01Z */
    m.duration_s = 1.5;

    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    jw w;
    jw_init(&w, f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_int(&w, "ndof", 40);
    jw_end(&w);
    jw_finish(&w);
    fclose(f);
    const char *want = "{\n"
                       "  \"whirl_version\": \"" WHIRL_VERSION "\",\n"
                       "  \"analysis\": \"campbell\",\n"
                       "  \"model\": \"models/dual_rotor.rotor\",\n"
                       "  \"model_hash\": \"0123456789abcdef\",\n"
                       "  \"solver\": \"LAPACK dggev\",\n"
                       "  \"solver_settings\": {\n"
                       "    \"tolerance\": {\n"
                       "      \"value\": 1e-09,\n"
                       "      \"unit\": \"1\"\n"
                       "    },\n"
                       "    \"max_step\": {\n"
                       "      \"value\": 0.00025,\n"
                       "      \"unit\": \"s\"\n"
                       "    },\n"
                       "    \"ordering\": \"frequency\"\n"
                       "  },\n"
                       "  \"command_line\": [\n"
                       "    \"whirl\",\n"
                       "    \"campbell\",\n"
                       "    \"models/dual_rotor.rotor\",\n"
                       "    \"--set\",\n"
                       "    \"N1=9000rpm\"\n"
                       "  ],\n"
                       "  \"started_utc\": \"1970-01-02T01:01:01Z\",\n"
                       "  \"duration_s\": 1.5,\n"
                       "  \"warnings\": [],\n"
                       "  \"ndof\": 40\n"
                       "}\n";
    CHECK(text && strcmp(text, want) == 0);
    if (text && strcmp(text, want) != 0) fprintf(stderr, "got:\n%s", text);
    free(text);

    for (int i = m.nsettings; i < RUN_MAX_SETTINGS; i++) CHECK(run_meta_text(&m, "k", "v") == 0);
    CHECK(run_meta_text(&m, "k", "v") == -1 && errno == ENOSPC);
    char when[RUN_TIME_LEN];
    CHECK(strcmp(run_format_utc(0, when), "1970-01-01T00:00:00Z") == 0);
}

/* --- the run's warnings ------------------------------------------------------------ */

static char *warnings_json(const rwarn_list *l)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    jw w;
    jw_init(&w, f);
    jw_object(&w, NULL);
    rwarn_write(&w, l);
    jw_end(&w);
    jw_finish(&w);
    fclose(f);
    return text;
}

typedef struct warn_thread {
    rwarn_list *l;
    int id;
} warn_thread;

static void *add_warnings(void *arg)
{
    const warn_thread *t = arg;
    for (int k = 0; k < 1000; k++) /* one keyed sentence per thread, updated 1000 times */
        rwarn_add(t->l, t->id ? "clamp1" : "clamp0", "the clamp of thread %d acted %d times.",
                  t->id, k + 1);
    return NULL;
}

static void test_warnings(void)
{
    char *text = warnings_json(NULL); /* no list: an empty array, still written */
    CHECK(text && strcmp(text, "{\n  \"warnings\": []\n}\n") == 0);
    free(text);

    rwarn_list l;
    CHECK(rwarn_init(&l) == 0);
    rwarn_add(&l, NULL, "the step gives %.2g steps per period.", 1.5);
    rwarn_add(&l, "k", "first %d.", 1);
    rwarn_add(&l, "k", "second %d.", 2); /* replaces "first" in its place */
    CHECK(rwarn_count(&l) == 2);
    CHECK(!strcmp(rwarn_text(&l, 0), "the step gives 1.5 steps per period."));
    CHECK(!strcmp(rwarn_text(&l, 1), "second 2."));
    CHECK(!strcmp(rwarn_text(&l, 2), ""));

    pthread_t th[2];
    warn_thread arg[2] = {{&l, 0}, {&l, 1}};
    for (int i = 0; i < 2; i++) pthread_create(&th[i], NULL, add_warnings, &arg[i]);
    for (int i = 0; i < 2; i++) pthread_join(th[i], NULL);
    CHECK(rwarn_count(&l) == 4);
    int seen = 0;
    for (int i = 2; i < 4; i++)
        seen += !strcmp(rwarn_text(&l, i), "the clamp of thread 0 acted 1000 times.") ||
                !strcmp(rwarn_text(&l, i), "the clamp of thread 1 acted 1000 times.");
    CHECK(seen == 2);

    for (int i = 0; i < RWARN_MAX + 3; i++) rwarn_add(&l, NULL, "w%d.", i); /* past the bound */
    CHECK(rwarn_count(&l) == RWARN_MAX);
    text = warnings_json(&l);
    CHECK(text && strstr(text, "\"7 more warnings were left out (only the first 32 are kept)\"\n"));
    free(text);

    char *out = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&out, &len);
    rwarn_print(f, NULL, &l);
    fclose(f);
    const char *head = "warning: the step gives 1.5 steps per period.\nwarning: second 2.\n";
    CHECK(out && !strncmp(out, head, strlen(head)));
    free(out);
    rwarn_free(&l);
}

static void test_results_dir(void)
{
    char out[512], err[256], stem[64];
    CHECK(run_model_stem("models/dual_rotor.rotor", stem, sizeof stem) == 0);
    CHECK(strcmp(stem, "dual_rotor") == 0);
    CHECK(run_model_stem("jeffcott", stem, sizeof stem) == 0 && strcmp(stem, "jeffcott") == 0);
    CHECK(run_model_stem("a/b.c.rotor", stem, sizeof stem) == 0 && strcmp(stem, "b.c") == 0);
    CHECK(run_model_stem("models/", stem, sizeof stem) == -1);
    CHECK(run_model_stem("models/x.rotor", stem, 1) == -1);

    CHECK(run_results_dir(in_dir("results/"), stem, "campbell", out, sizeof out, err, sizeof err) ==
          0);
    CHECK(strcmp(out, in_dir("results/b.c/campbell")) == 0);
    struct stat st;
    CHECK(stat(out, &st) == 0 && S_ISDIR(st.st_mode));
    CHECK(run_results_dir(in_dir("results"), stem, "campbell", out, sizeof out, err, sizeof err) ==
          0); /* exists: fine */
    CHECK(run_results_dir(in_dir("results"), "..", "modes", out, sizeof out, err, sizeof err) ==
          -1);
    CHECK(run_results_dir(in_dir("results"), "a/b", "modes", out, sizeof out, err, sizeof err) ==
          -1);
    CHECK(run_results_dir(in_dir("results"), "m", "modes", out, 8, err, sizeof err) == -1);
    CHECK(errno == ENAMETOOLONG);
    spit(in_dir("plain"), "x");
    CHECK(run_results_dir(in_dir("plain"), "m", "modes", out, sizeof out, err, sizeof err) == -1);
    CHECK(strstr(err, "cannot create results folder") != NULL);
}

/* --- driver ------------------------------------------------------------------------ */

/* rm -r of the test folder (two levels of sub-folders are enough here). */
static void remove_tree(const char *path, int depth)
{
    DIR *d = opendir(path);
    for (struct dirent *e; d && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char sub[1024];
        if (snprintf(sub, sizeof sub, "%s/%s", path, e->d_name) >= (int)sizeof sub) continue;
        if (unlink(sub) != 0 && depth < 4) remove_tree(sub, depth + 1);
    }
    if (d) closedir(d);
    rmdir(path);
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/whirl_results_io_XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_npy_header_bytes();
    test_npy_round_trip();
    test_npy_stream();
    test_csv_round_trip();
    test_csv_block_rows();
    test_run_stats();
    test_csv_units();
    test_csv_append();
    test_csv_append_refusals();
    test_atomicity();
    test_prog_format();
    test_prog_quiet();
    test_prog_threads();
    test_prog_rate();
    test_run_meta();
    test_warnings();
    test_results_dir();
    if (!failures) remove_tree(dir, 0);
    printf("test_results_io: %d checks, %d failed%s%s\n", checks, failures,
           failures ? "; files kept in " : "", failures ? dir : "");
    return failures != 0;
}
