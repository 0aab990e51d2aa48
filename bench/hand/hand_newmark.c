/*
 * hand_newmark.c — the hand-written baseline of the transient benchmark.
 *
 * What a competent engineer would write by hand for "this rotor model,
 * Newmark average acceleration, with rub": the generated solvers of whirl
 * are timed against it, and their final state is checked against its own.
 * It reads the linear system a generated solver writes with
 * `./solver --write-system FILE` (format below) and integrates
 *
 *     M q'' + D q' + K q = f(t) + f_rub(q, q'),   D = C + sum_r w_r G_r,
 *
 * at constant rotor speeds w_r, from q(0) = q0, q'(0) = 0, by the method
 * of the interpreter (runtime/newmark.c, docs/physics.md section 10):
 * A = K + g/(b h) D + M/(b h^2) factorised once (LAPACK dgbtrf), and
 * Newton's method condensed on the DOFs S the rub elements touch,
 * q = y + Z f_S with y = A^-1 b and Z = A^-1 P_S precomputed, so that an
 * iteration costs a few rub evaluations and an |S| x |S| dense solve.
 * Newton terminates by the interpreter's criterion (docs/physics.md section
 * 10, "Newton's termination"), written again here: an iterate is converged
 * when its residual is within reach -- 1e-10 of the scale |q_S|inf + the
 * largest clearance, or the rounding floor 32 eps |J|inf of that scale when
 * larger -- and its error is within 1e-10 of the scale, the error judged
 * by the last increment or, failing that, by the simplified Newton
 * correction -J^-1 g with the last factors (Deuflhard, Newton Methods for
 * Nonlinear Problems, 2004, section 2.1.2: error-oriented termination); a
 * step without contact is linear and its predictor taken as it is; at most
 * 30 iterations.  The rub force is the shared kernel runtime/laws/rub.h;
 * everything else is here.
 *
 * A step is one pass for the predictor, the right-hand side as one dot
 * product a row over M and D stored side by side (rows padded to a multiple
 * of 4), one band solve, the Newton iterations, and the correction y += Z f_S
 * on steps in contact.  The band solves are written for latency (the chain
 * of unknowns is what limits them): the next unknown is carried in a
 * register and U's diagonal is applied as a reciprocal.  No BLAS in the time
 * loop, no allocation, and only the loop is timed.  Operation order differs
 * from the interpreter's, so results agree to rounding, not bit for bit
 * (about 1e-10 relative after 1000 steps of bench/models/fe_shaft_200;
 * rub contacts amplify it to a few 1e-8 after 60000).
 *
 * Build and run (from bench/hand/):
 *     cc -O2 -Wall -Wextra -Werror hand_newmark.c -llapacke -llapack -lm -o hand_newmark
 *     ./hand_newmark SYSTEM_FILE [--steps N] [--out FILE] [--stats]
 * runs N steps (default: the whole steps in the duration, as the
 * interpreter), prints `steps N wall_s W steps_per_s R`; --out writes the
 * final q, one %.17g a line; --stats adds Newton iteration and contact
 * counts on stderr.  Exit status 0; 1 for a bad command line or system
 * file (the message names the token and what was expected); 2 if the
 * integration fails (singular matrix, Newton diverges, q not finite).
 *
 * The system file: whitespace-separated tokens,
 *     whirl-system 2
 *     n N k K ld LD nrot R
 *     speeds w_0 .. w_{R-1}
 *     step H beta BETA gamma GAMMA duration T
 *     M <LD*N>   C <LD*N>   K <LD*N>   G <LD*N>  (the G block R times; the
 *                word G before each, or only before the first)
 *     gravity <N>
 *     unbalance U   then U times: dx dy rotor me phase
 *     rub E         then E times: rotor ndof dof.. Tx.. Ty.. params P KEY VALUE ..
 *     q0 <N>
 *     end
 * The version (2) changes whenever the format does; a reader refuses any
 * other.  Version 1 gave a rub's first eight parameters by position; now
 * each rub names its P parameters by their keys in runtime/laws/rub.h
 * (`whirl ir`'s JSON keys: clearance_m, stiffness_N_m, ...), every one of
 * its law's, so a parameter added to the law reaches the file with its
 * name.  A key this reader does not know is an error; one the file leaves
 * out takes the law's default.  Only linear full-ring rubs (law 0, no
 * sector) are integrated here.  docs/codegen.md describes the format too.
 * A matrix is its LAPACK band array (kl = ku = K plus K fill rows) in
 * memory order: the number at position r + j*LD (0-based) is A(i, j) with
 * i = r - 2K + j; positions outside the band or the matrix must be 0.
 */
#define _POSIX_C_SOURCE 200809L

#include "runtime/laws/angle.h"
#include "runtime/laws/rub.h"

#include <errno.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

_Static_assert(sizeof(lapack_int) == sizeof(int), "LAPACK integers must be C ints");

enum { SYSTEM_FORMAT = 2 }; /* the version of the system file this reader knows */
enum { RUB_MAX_DOF = 4 };   /* one port: x, y and the two tilts */
enum { NEWTON_MAX_ITER = 30 };
static const double NEWTON_TOL = 1e-10;
/* ulps of margin on the residual's rounding floor |J| eps (the residual of
   an iterate within one rounding of the solution) */
static const double NEWTON_ROUNDING = 32.0;

/* ---------------------------------------------------------------- model --- */

typedef struct {
    int dx, dy, rotor;
    double me, phase;
} unbalance;

typedef struct {
    int rotor, ndof;
    int dof[RUB_MAX_DOF]; /* global DOFs */
    int s[RUB_MAX_DOF];   /* their positions in S */
    double Tx[RUB_MAX_DOF], Ty[RUB_MAX_DOF];
    double p[RUB_NPARAM];
} rub_el;

typedef struct {
    int n, k, ld, nrot;
    double *w; /* rad/s */
    double h, beta, gamma, duration;
    double *M, *C, *K, **G; /* LAPACK band arrays, ld x n */
    double *fgrav;
    unbalance *ub;
    int nub;
    rub_el *rub;
    int nrub;
    double *q0;
} model;

/* --------------------------------------------------------------- reader --- */

typedef struct {
    const char *path;
    const char *buf;
    size_t len, pos;
    int line;   /* line of the last token read */
    long index; /* its number, from 1 */
    const char *tok;
    size_t toklen;
} reader;

static void fail_file(const reader *r, const char *fmt, ...)
{
    char what[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (r->tok)
        fprintf(stderr, "hand_newmark: %s:%d: token %ld '%.*s': expected %s\n", r->path, r->line,
                r->index, (int)(r->toklen > 40 ? 40 : r->toklen), r->tok, what);
    else
        fprintf(stderr, "hand_newmark: %s:%d: the file ends after token %ld: expected %s\n",
                r->path, r->line, r->index, what);
    exit(1);
}

/* Next token, or r->tok = NULL at the end of the file. */
static void next_token(reader *r)
{
    while (r->pos < r->len) {
        char c = r->buf[r->pos];
        if (c == '\n') r->line++;
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') break;
        r->pos++;
    }
    if (r->pos >= r->len) {
        r->tok = NULL;
        r->toklen = 0;
        return;
    }
    size_t start = r->pos;
    while (r->pos < r->len) {
        char c = r->buf[r->pos];
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
        r->pos++;
    }
    r->tok = r->buf + start;
    r->toklen = r->pos - start;
    r->index++;
}

static int token_is(const reader *r, const char *word)
{
    return r->tok && r->toklen == strlen(word) && memcmp(r->tok, word, r->toklen) == 0;
}

static void expect_word(reader *r, const char *word, const char *context)
{
    next_token(r);
    if (!token_is(r, word)) fail_file(r, "'%s' (%s)", word, context);
}

/* The token as a C string (numbers are short). */
static const char *token_cstr(const reader *r, char *tmp, size_t size, const char *what)
{
    if (!r->tok) fail_file(r, "%s", what);
    if (r->toklen >= size) fail_file(r, "%s (the token is too long for a number)", what);
    memcpy(tmp, r->tok, r->toklen);
    tmp[r->toklen] = '\0';
    return tmp;
}

/* The next token as a finite number: 0, or -1 (the caller says what it expected). */
static int next_double(reader *r, double *x)
{
    char tmp[64];
    next_token(r);
    if (!r->tok || r->toklen >= sizeof tmp) return -1;
    memcpy(tmp, r->tok, r->toklen);
    tmp[r->toklen] = '\0';
    char *end;
    *x = strtod(tmp, &end);
    return end != tmp && *end == '\0' && isfinite(*x) ? 0 : -1;
}

static double read_double(reader *r, const char *what)
{
    double x;
    if (next_double(r, &x)) fail_file(r, "%s (a finite number)", what);
    return x;
}

static long read_int(reader *r, const char *what, long lo, long hi)
{
    char tmp[64];
    next_token(r);
    const char *s = token_cstr(r, tmp, sizeof tmp, what);
    char *end;
    errno = 0;
    long x = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE) fail_file(r, "%s (an integer)", what);
    if (x < lo || x > hi) fail_file(r, "%s (an integer in %ld..%ld)", what, lo, hi);
    return x;
}

static void *xcalloc(size_t count, size_t size)
{
    void *p = calloc(count ? count : 1, size);
    if (!p) {
        fprintf(stderr, "hand_newmark: out of memory\n");
        exit(1);
    }
    return p;
}

static void read_vector(reader *r, const char *name, double *x, int n)
{
    for (int i = 0; i < n; i++)
        if (next_double(r, &x[i]))
            fail_file(r, "entry %d of the %d of '%s' (a finite number)", i, n, name);
}

/* A band array; what lies outside the band or the matrix must be zero. */
static void read_band(reader *r, const char *name, int which, const model *m, double *a)
{
    int n = m->n, k = m->k, ld = m->ld;
    char label[32];
    if (which >= 0)
        snprintf(label, sizeof label, "%s of rotor %d", name, which);
    else
        snprintf(label, sizeof label, "%s", name);
    for (int j = 0; j < n; j++)
        for (int row = 0; row < ld; row++) {
            int i = row - 2 * k + j;
            double x;
            if (next_double(r, &x))
                fail_file(r, "band entry %d of column %d of %s (A(%d, %d)), a finite number", row,
                          j, label, i, j);
            if (x != 0.0 && (row < k || i < 0 || i >= n))
                fail_file(r, "0 at band entry %d of column %d of %s: it lies %s", row, j, label,
                          row < k ? "in the LU fill rows 0..K-1" : "outside the matrix");
            a[row + (size_t)j * ld] = x;
        }
}

/* The rub law's parameters, by the keys of its schema (runtime/laws/rub.h):
   the file names each parameter it gives, so a law that gains one does not
   shift the others.  Parameters the file leaves out take their defaults. */
static const law_param rub_schema[RUB_NPARAM] = {RUB_PARAMS(LAW_ROW)};

static void read_rub_params(reader *r, rub_el *el, int e)
{
    char what[96];
    snprintf(what, sizeof what, "the parameter count of rub %d", e);
    expect_word(r, "params", what);
    int np = (int)read_int(r, what, 0, 1000);
    for (int j = 0; j < RUB_NPARAM; j++) el->p[j] = rub_schema[j].dflt;
    int seen[RUB_NPARAM] = {0};
    for (int j = 0; j < np; j++) {
        snprintf(what, sizeof what, "the key of parameter %d of rub %d", j, e);
        next_token(r);
        if (!r->tok) fail_file(r, "%s", what);
        int slot = -1;
        for (int q = 0; q < RUB_NPARAM && slot < 0; q++)
            if (token_is(r, rub_schema[q].json)) slot = q;
        if (slot < 0) fail_file(r, "a rub parameter key of runtime/laws/rub.h (%s)", what);
        if (seen[slot]) fail_file(r, "each key once (rub %d)", e);
        seen[slot] = 1;
        snprintf(what, sizeof what, "the value of %s of rub %d", rub_schema[slot].json, e);
        el->p[slot] = read_double(r, what);
    }
    if (el->p[RUB_LAW] != RUB_LINEAR || el->p[RUB_SECTOR_SPAN] > 0)
        fail_file(r, "a linear full-ring rub (rub %d): this baseline integrates no other", e);
}

static void read_model(const char *path, model *m)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        fprintf(stderr, "hand_newmark: cannot open %s: %s\n", path, strerror(errno));
        exit(1);
    }
    size_t cap = 1 << 20, len = 0;
    char *buf = xcalloc(cap, 1);
    for (;;) {
        if (len == cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) {
                fprintf(stderr, "hand_newmark: out of memory reading %s\n", path);
                exit(1);
            }
            buf = nb;
        }
        size_t got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (got == 0) break;
    }
    if (ferror(fp)) {
        fprintf(stderr, "hand_newmark: cannot read %s\n", path);
        exit(1);
    }
    fclose(fp);

    reader rd = {path, buf, len, 0, 1, 0, NULL, 0}, *r = &rd;
    memset(m, 0, sizeof *m);
    expect_word(r, "whirl-system", "the first word of a system file");
    if (read_int(r, "the format version", 0, 1000000) != SYSTEM_FORMAT)
        fail_file(r,
                  "format version %d (the only one this reader knows: rebuild the solver "
                  "with this whirl and write the system again)",
                  SYSTEM_FORMAT);

    expect_word(r, "n", "the size line 'n N k K ld LD nrot R'");
    m->n = (int)read_int(r, "the number of DOFs N", 1, 10000000);
    expect_word(r, "k", "the size line 'n N k K ld LD nrot R'");
    m->k = (int)read_int(r, "the half-bandwidth K (below N)", 0, m->n - 1);
    expect_word(r, "ld", "the size line 'n N k K ld LD nrot R'");
    m->ld = (int)read_int(r, "the band array's leading dimension LD", 1, 1000000000);
    if (m->ld != 3 * m->k + 1) fail_file(r, "LD = 3K + 1 = %d", 3 * m->k + 1);
    expect_word(r, "nrot", "the size line 'n N k K ld LD nrot R'");
    m->nrot = (int)read_int(r, "the number of rotors R", 0, 100000);
    if ((double)m->ld * m->n > 1e9) fail_file(r, "a smaller system (LD*N above 1e9)");

    expect_word(r, "speeds", "the rotor speeds");
    m->w = xcalloc((size_t)m->nrot, sizeof *m->w);
    read_vector(r, "speeds", m->w, m->nrot);

    expect_word(r, "step", "the line 'step H beta BETA gamma GAMMA duration T'");
    m->h = read_double(r, "the time step H (s)");
    if (!(m->h > 0)) fail_file(r, "a positive time step H");
    expect_word(r, "beta", "the line 'step H beta BETA gamma GAMMA duration T'");
    m->beta = read_double(r, "Newmark's beta");
    if (!(m->beta > 0)) fail_file(r, "a positive beta");
    expect_word(r, "gamma", "the line 'step H beta BETA gamma GAMMA duration T'");
    m->gamma = read_double(r, "Newmark's gamma");
    if (!(m->gamma > 0)) fail_file(r, "a positive gamma");
    expect_word(r, "duration", "the line 'step H beta BETA gamma GAMMA duration T'");
    m->duration = read_double(r, "the duration T (s)");
    if (!(m->duration >= 0)) fail_file(r, "a duration T >= 0");

    size_t band = (size_t)m->ld * m->n;
    m->M = xcalloc(band, sizeof *m->M);
    m->C = xcalloc(band, sizeof *m->C);
    m->K = xcalloc(band, sizeof *m->K);
    m->G = xcalloc((size_t)m->nrot, sizeof *m->G);
    expect_word(r, "M", "the mass matrix");
    read_band(r, "M", -1, m, m->M);
    expect_word(r, "C", "the damping matrix");
    read_band(r, "C", -1, m, m->C);
    expect_word(r, "K", "the stiffness matrix");
    read_band(r, "K", -1, m, m->K);
    for (int g = 0; g < m->nrot; g++) {
        m->G[g] = xcalloc(band, sizeof *m->G[g]);
        if (g == 0) {
            expect_word(r, "G", "the gyroscopic matrix of rotor 0");
        } else { /* the word before each further block is optional */
            size_t pos = rd.pos;
            int line = rd.line;
            long index = rd.index;
            next_token(r);
            if (!token_is(r, "G")) rd.pos = pos, rd.line = line, rd.index = index;
        }
        read_band(r, "G", g, m, m->G[g]);
    }

    expect_word(r, "gravity", "the gravity load vector");
    m->fgrav = xcalloc((size_t)m->n, sizeof *m->fgrav);
    read_vector(r, "gravity", m->fgrav, m->n);

    expect_word(r, "unbalance", "the unbalance count");
    m->nub = (int)read_int(r, "the number of unbalances U", 0, 1000000);
    if (m->nub > 0 && m->nrot == 0) fail_file(r, "0 unbalances: the system has no rotors");
    m->ub = xcalloc((size_t)m->nub, sizeof *m->ub);
    for (int u = 0; u < m->nub; u++) {
        char what[96];
        unbalance *b = &m->ub[u];
        snprintf(what, sizeof what, "dx of unbalance %d (a DOF, -1 if absent)", u);
        b->dx = (int)read_int(r, what, -1, m->n - 1);
        snprintf(what, sizeof what, "dy of unbalance %d (a DOF, -1 if absent)", u);
        b->dy = (int)read_int(r, what, -1, m->n - 1);
        snprintf(what, sizeof what, "the rotor of unbalance %d", u);
        b->rotor = (int)read_int(r, what, 0, m->nrot - 1);
        snprintf(what, sizeof what, "m*e of unbalance %d (kg m)", u);
        b->me = read_double(r, what);
        snprintf(what, sizeof what, "the phase of unbalance %d (rad)", u);
        b->phase = read_double(r, what);
    }

    expect_word(r, "rub", "the rub element count");
    m->nrub = (int)read_int(r, "the number of rub elements E", 0, 1000000);
    if (m->nrub > 0 && m->nrot == 0) fail_file(r, "0 rub elements: the system has no rotors");
    m->rub = xcalloc((size_t)m->nrub, sizeof *m->rub);
    for (int e = 0; e < m->nrub; e++) {
        char what[96];
        rub_el *el = &m->rub[e];
        snprintf(what, sizeof what, "the rotor of rub %d", e);
        el->rotor = (int)read_int(r, what, 0, m->nrot - 1);
        snprintf(what, sizeof what, "the DOF count of rub %d", e);
        el->ndof = (int)read_int(r, what, 0, RUB_MAX_DOF);
        for (int j = 0; j < el->ndof; j++) {
            snprintf(what, sizeof what, "DOF %d of rub %d", j, e);
            el->dof[j] = (int)read_int(r, what, 0, m->n - 1);
            for (int i = 0; i < j; i++)
                if (el->dof[i] == el->dof[j])
                    fail_file(r, "DOF %d of rub %d to differ from its DOF %d", j, e, i);
        }
        for (int j = 0; j < el->ndof; j++) {
            snprintf(what, sizeof what, "Tx_%d of rub %d", j, e);
            el->Tx[j] = read_double(r, what);
        }
        for (int j = 0; j < el->ndof; j++) {
            snprintf(what, sizeof what, "Ty_%d of rub %d", j, e);
            el->Ty[j] = read_double(r, what);
        }
        read_rub_params(r, el, e);
        if (!(el->p[RUB_CLEARANCE] >= 0)) fail_file(r, "a clearance >= 0 for rub %d", e);
        if (!(el->p[RUB_FRICTION_VELOCITY] > 0)) fail_file(r, "a positive v_eps for rub %d", e);
    }

    expect_word(r, "q0", "the initial displacement");
    m->q0 = xcalloc((size_t)m->n, sizeof *m->q0);
    read_vector(r, "q0", m->q0, m->n);
    expect_word(r, "end", "the end of the system");
    next_token(r);
    if (r->tok) fail_file(r, "nothing after 'end'");
    free(buf);
}

/* ------------------------------------------------------------ band algebra --- */

/* y += a x over len entries, four a pass, which GCC and Clang pair into
   SSE2 vectors at -O2 (a plain loop, of run-time length, stays scalar). */
static inline void axpy(int len, double a, const double *restrict x, double *restrict y)
{
    int i = 0;
    for (; i + 4 <= len; i += 4) {
        double y0 = y[i] + a * x[i], y1 = y[i + 1] + a * x[i + 1];
        double y2 = y[i + 2] + a * x[i + 2], y3 = y[i + 3] + a * x[i + 3];
        y[i] = y0, y[i + 1] = y1, y[i + 2] = y2, y[i + 3] = y3;
    }
    for (; i < len; i++) y[i] += a * x[i];
}

/* sum of a1 x1 + a2 x2 over len entries, len a multiple of 4 (the rows
   are padded), in four partial sums that GCC and Clang pair into vectors. */
static inline double dot2(int len, const double *restrict a1, const double *restrict x1,
                          const double *restrict a2, const double *restrict x2)
{
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (int i = 0; i < len; i += 4) {
        s0 += a1[i] * x1[i] + a2[i] * x2[i];
        s1 += a1[i + 1] * x1[i + 1] + a2[i + 1] * x2[i + 1];
        s2 += a1[i + 2] * x1[i + 2] + a2[i + 2] * x2[i + 2];
        s3 += a1[i + 3] * x1[i + 3] + a2[i + 3] * x2[i + 3];
    }
    return (s0 + s1) + (s2 + s3);
}

/* A band matrix factorised by dgbtrf (A = P L U), rearranged for the
   solves: L unit lower with k multipliers a column and the row interchanges
   ipiv; U upper, stored compactly with its actual upper bandwidth ku (k
   when dgbtrf did not pivot, up to 2k when it did): U(i, j) at
   u[(ku + i - j) + j (ku + 1)], and the reciprocals of its diagonal. */
typedef struct {
    int n, k, ku;
    double *l;     /* k x n: L(j + 1 .. j + k, j) */
    double *u;     /* (ku + 1) x n */
    double *rdiag; /* 1 / U(j, j) */
    int *ipiv;     /* 0-based */
    int pivoted;
} band_lu;

static int band_factor(int n, int k, int ld, const double *a, band_lu *f)
{
    double *w = xcalloc((size_t)ld * n, sizeof *w);
    int *ipiv = xcalloc((size_t)n, sizeof *ipiv);
    memcpy(w, a, (size_t)ld * n * sizeof *w);
    int info = LAPACKE_dgbtrf(LAPACK_COL_MAJOR, n, n, k, k, w, ld, ipiv);
    if (info != 0) {
        free(w);
        free(ipiv);
        return info;
    }
    int ku = 0, kd = 2 * k;
    for (int j = 0; j < n; j++)
        for (int d = 2 * k < j ? 2 * k : j; d > ku; d--)
            if (w[(kd - d) + (size_t)j * ld] != 0.0) { /* U(j - d, j) */
                ku = d;
                break;
            }
    f->n = n, f->k = k, f->ku = ku, f->pivoted = 0;
    f->l = xcalloc((size_t)k * n, sizeof *f->l);
    f->u = xcalloc((size_t)(ku + 1) * n, sizeof *f->u);
    f->rdiag = xcalloc((size_t)n, sizeof *f->rdiag);
    f->ipiv = ipiv;
    for (int j = 0; j < n; j++) {
        ipiv[j] -= 1;
        if (ipiv[j] != j) f->pivoted = 1;
        for (int i = 1; i <= k; i++) f->l[(i - 1) + (size_t)j * k] = w[(kd + i) + (size_t)j * ld];
        for (int d = 0; d <= ku; d++)
            f->u[(ku - d) + (size_t)j * (ku + 1)] = d <= j ? w[(kd - d) + (size_t)j * ld] : 0.0;
        f->rdiag[j] = 1.0 / w[kd + (size_t)j * ld];
    }
    free(w);
    return 0;
}

static void band_lu_free(band_lu *f)
{
    free(f->l), free(f->u), free(f->rdiag), free(f->ipiv);
}

/* Solve A x = b in place.  Both sweeps are chains (each unknown needs the
   one before), so their speed is the latency of a link: the next unknown is
   updated first and carried in a register, then the rest of the column, and
   U's diagonal is applied as a product, not a division.  The column updates
   stay scalar: the window they update slides by one entry a column, so a
   vector load would straddle the previous column's vector stores, which
   defeats store-to-load forwarding (a 15 % slower solve when paired). */
static inline void band_solve(const band_lu *f, double *restrict b)
{
    const int n = f->n, k = f->k, ku = f->ku;
    const double *restrict l = f->l, *restrict u = f->u, *restrict rd = f->rdiag;
    double bj = b[0];
    /* L, with the interchanges */
    for (int j = 0; k > 0 && j < n - 1; j++) {
        if (f->pivoted) {
            int p = f->ipiv[j];
            if (p != j) { /* p > j: b[p] in memory is current */
                double t = b[p];
                b[p] = bj, bj = t;
            }
        }
        b[j] = bj;
        const double *restrict col = l + (size_t)j * k; /* col[i - 1] = L(j + i, j) */
        int lm = k < n - 1 - j ? k : n - 1 - j;
        double next = b[j + 1] - col[0] * bj;
        for (int i = 2; i <= lm; i++) b[j + i] -= col[i - 1] * bj;
        bj = next;
    }
    if (k > 0) b[n - 1] = bj;
    bj = b[n - 1];
    /* U */
    for (int j = n - 1; j >= 0; j--) {
        const double *restrict col = u + (size_t)j * (ku + 1) + ku - j; /* col[i] = U(i, j) */
        double t = bj * rd[j];
        b[j] = t;
        if (j == 0) break;
        if (ku == 0) {
            bj = b[j - 1];
            continue;
        }
        int lo = j - ku > 0 ? j - ku : 0;
        bj = b[j - 1] - col[j - 1] * t;
        for (int i = lo; i < j - 1; i++) b[i] -= col[i] * t;
    }
}

/* y += A x for a band array (setup only). */
static void band_matvec_add(int n, int k, int ld, const double *a, const double *x, double *y)
{
    for (int j = 0; j < n; j++) {
        const double *col = a + (size_t)j * ld + 2 * k - j; /* col[i] = A(i, j) */
        int lo = j - k > 0 ? j - k : 0, hi = j + k < n - 1 ? j + k : n - 1;
        for (int i = lo; i <= hi; i++) y[i] += col[i] * x[j];
    }
}

/* ------------------------------------------------------------------ solver --- */

typedef struct {
    const model *m;
    int n, k;
    /* c0 = 1/(b h^2), c1 = g/(b h), gh = g h, qa = h^2 (1/2 - b), va = (1 - g) h */
    double h, c0, c1, gh, qa, va;
    /* the right-hand side: rows of M and D side by side, M(i, i - k .. i + k)
       padded with zeros to wp = 2k + 1 rounded up to a multiple of 4, then
       D's; the vectors they multiply, c0 qt and c1 qt - vt, with k zeros
       before and wp - k - 1 after */
    int wp;
    double *mdr, *xm, *xd;
    band_lu A;
    double *b, *qt, *vt, *y; /* y: the solution of the step */
    /* the rub DOFs S and the condensed Newton iteration */
    int ns;
    int *S;
    double *Z; /* n x ns: A^-1 P_S */
    double *W; /* ns x ns: P_S^T Z */
    double *qS, *vS, *fS, *g, *dS, *J, *Jt;
    int *piv;
    double L; /* length scale of the convergence test */
    long newton_iterations, contact_steps;
    int max_iterations;
} solver;

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return x < y ? -1 : x > y;
}

/* The rub forces at (qS, vS): fS and, if Jt, the tangent Jt = df/dq + c1 df/dv
   (ns x ns, column-major).  Returns the number of elements in contact, or -1
   if a force is not finite. */
static int rub_forces(solver *s, const double *qS, const double *vS, double *fS, double *Jt)
{
    const model *m = s->m;
    int ns = s->ns, contacts = 0;
    memset(fS, 0, (size_t)ns * sizeof *fS);
    if (Jt) memset(Jt, 0, (size_t)ns * ns * sizeof *Jt);
    for (int e = 0; e < m->nrub; e++) {
        const rub_el *el = &m->rub[e];
        double x[2] = {0, 0}, v[2] = {0, 0}, f[2], dq[4], dv[4], out[RUB_NOUT];
        for (int j = 0; j < el->ndof; j++) {
            x[0] += el->Tx[j] * qS[el->s[j]];
            x[1] += el->Ty[j] * qS[el->s[j]];
            v[0] += el->Tx[j] * vS[el->s[j]];
            v[1] += el->Ty[j] * vS[el->s[j]];
        }
        int c = rub_contact(el->p, x, v, m->w[el->rotor], f, dq, dv, out);
        if (!isfinite(f[0]) || !isfinite(f[1])) return -1;
        for (int j = 0; j < el->ndof; j++) fS[el->s[j]] += el->Tx[j] * f[0] + el->Ty[j] * f[1];
        if (!c) continue;
        contacts++;
        if (!Jt) continue;
        double t[4]; /* port tangent, row-major */
        for (int i = 0; i < 4; i++) t[i] = dq[i] + s->c1 * dv[i];
        for (int jj = 0; jj < el->ndof; jj++) {
            /* column jj of T^T t T: t T(:, jj) first */
            double cx = t[0] * el->Tx[jj] + t[1] * el->Ty[jj];
            double cy = t[2] * el->Tx[jj] + t[3] * el->Ty[jj];
            for (int ii = 0; ii < el->ndof; ii++)
                Jt[(size_t)el->s[jj] * ns + el->s[ii]] += el->Tx[ii] * cx + el->Ty[ii] * cy;
        }
    }
    return contacts;
}

/* Small dense LU with partial pivoting (column-major), and its solve. */
static int dense_factor(int n, double *a, int *piv)
{
    for (int j = 0; j < n; j++) {
        int p = j;
        double big = fabs(a[j * n + j]);
        for (int i = j + 1; i < n; i++)
            if (fabs(a[j * n + i]) > big) big = fabs(a[j * n + i]), p = i;
        piv[j] = p;
        if (big == 0.0) return j + 1;
        if (p != j)
            for (int c = 0; c < n; c++) {
                double t = a[c * n + j];
                a[c * n + j] = a[c * n + p], a[c * n + p] = t;
            }
        double inv = 1.0 / a[j * n + j];
        for (int i = j + 1; i < n; i++) a[j * n + i] *= inv;
        for (int c = j + 1; c < n; c++) {
            double ajc = a[c * n + j];
            for (int i = j + 1; i < n; i++) a[c * n + i] -= a[j * n + i] * ajc;
        }
    }
    return 0;
}

static void dense_solve(int n, const double *lu, const int *piv, double *b)
{
    for (int j = 0; j < n; j++)
        if (piv[j] != j) {
            double t = b[j];
            b[j] = b[piv[j]], b[piv[j]] = t;
        }
    for (int j = 0; j < n; j++)
        for (int i = j + 1; i < n; i++) b[i] -= lu[j * n + i] * b[j];
    for (int j = n - 1; j >= 0; j--) {
        b[j] /= lu[j * n + j];
        for (int i = 0; i < j; i++) b[i] -= lu[j * n + i] * b[j];
    }
}

static double inf_norm(const double *x, int n)
{
    double r = 0;
    for (int i = 0; i < n; i++) r = fmax(r, fabs(x[i]));
    return r;
}

static int solver_init(solver *s, const model *m, double *q, double *v, double *a)
{
    int n = m->n, k = m->k, ld = m->ld, w2 = 2 * k + 1;
    memset(s, 0, sizeof *s);
    s->m = m, s->n = n, s->k = k;
    double h = m->h, be = m->beta, ga = m->gamma;
    s->h = h;
    s->c0 = 1.0 / (be * h * h);
    s->c1 = ga / (be * h);
    s->gh = ga * h;
    s->qa = h * h * (0.5 - be);
    s->va = (1.0 - ga) * h;

    /* D = C + sum w_r G_r, A = K + c1 D + c0 M */
    size_t band = (size_t)ld * n;
    double *D = xcalloc(band, sizeof *D), *Ab = xcalloc(band, sizeof *Ab);
    for (size_t i = 0; i < band; i++) {
        double d = m->C[i];
        for (int r = 0; r < m->nrot; r++) d += m->w[r] * m->G[r][i];
        D[i] = d;
        Ab[i] = m->K[i] + s->c1 * d + s->c0 * m->M[i];
    }
    int wp = s->wp = (w2 + 3) / 4 * 4;
    s->mdr = xcalloc((size_t)2 * wp * n, sizeof *s->mdr);
    for (int i = 0; i < n; i++)
        for (int r = 0; r < w2; r++) { /* A(i, j), j = i - k + r */
            int j = i - k + r;
            if (j < 0 || j >= n) continue;
            s->mdr[(size_t)i * 2 * wp + r] = m->M[(2 * k + i - j) + (size_t)j * ld];
            s->mdr[(size_t)i * 2 * wp + wp + r] = D[(2 * k + i - j) + (size_t)j * ld];
        }
    s->xm = xcalloc((size_t)n + wp - 1, sizeof *s->xm);
    s->xd = xcalloc((size_t)n + wp - 1, sizeof *s->xd);

    s->b = xcalloc((size_t)n, sizeof *s->b);
    s->qt = xcalloc((size_t)n, sizeof *s->qt);
    s->vt = xcalloc((size_t)n, sizeof *s->vt);
    s->y = xcalloc((size_t)n, sizeof *s->y);

    /* S: the union of the rub elements' DOFs */
    int nall = 0;
    for (int e = 0; e < m->nrub; e++) nall += m->rub[e].ndof;
    s->S = xcalloc((size_t)nall, sizeof *s->S);
    for (int e = 0; e < m->nrub; e++)
        for (int j = 0; j < m->rub[e].ndof; j++) s->S[s->ns++] = m->rub[e].dof[j];
    qsort(s->S, (size_t)s->ns, sizeof *s->S, cmp_int);
    int ns = 0;
    for (int i = 0; i < s->ns; i++)
        if (ns == 0 || s->S[i] != s->S[ns - 1]) s->S[ns++] = s->S[i];
    s->ns = ns;
    for (int e = 0; e < m->nrub; e++) {
        rub_el *el = &m->rub[e];
        for (int j = 0; j < el->ndof; j++) {
            int *hit = bsearch(&el->dof[j], s->S, (size_t)ns, sizeof *s->S, cmp_int);
            el->s[j] = (int)(hit - s->S);
        }
    }
    s->qS = xcalloc((size_t)ns, sizeof *s->qS);
    s->vS = xcalloc((size_t)ns, sizeof *s->vS);
    s->fS = xcalloc((size_t)ns, sizeof *s->fS);
    s->g = xcalloc((size_t)ns, sizeof *s->g);
    s->dS = xcalloc((size_t)ns, sizeof *s->dS);
    s->J = xcalloc((size_t)ns * ns, sizeof *s->J);
    s->Jt = xcalloc((size_t)ns * ns, sizeof *s->Jt);
    s->W = xcalloc((size_t)ns * ns, sizeof *s->W);
    s->Z = xcalloc((size_t)n * ns, sizeof *s->Z);
    s->piv = xcalloc((size_t)ns, sizeof *s->piv);
    s->L = 0;
    for (int e = 0; e < m->nrub; e++) s->L = fmax(s->L, m->rub[e].p[RUB_CLEARANCE]);
    if (s->L == 0) s->L = 1e-6;

    /* initial acceleration: M a0 = f(0) - K q0 - D v0 + f_rub(q0, v0), v0 = 0 */
    memcpy(q, m->q0, (size_t)n * sizeof *q);
    memset(v, 0, (size_t)n * sizeof *v);
    for (int i = 0; i < ns; i++) s->qS[i] = q[s->S[i]], s->vS[i] = 0.0;
    if (rub_forces(s, s->qS, s->vS, s->fS, NULL) < 0) {
        fprintf(stderr, "hand_newmark: the rub force is not finite at t = 0\n");
        return -1;
    }
    for (int i = 0; i < n; i++) a[i] = m->fgrav[i];
    for (int u = 0; u < m->nub; u++) {
        const unbalance *ub = &m->ub[u];
        double W = m->w[ub->rotor], ph = ub->phase; /* theta(0) = 0 */
        double c, sn;
        angle_sincos(ph, &sn, &c); /* as whirl's unbalance (runtime/laws/excite.h) */
        if (ub->dx >= 0) a[ub->dx] += ub->me * (W * W * c);
        if (ub->dy >= 0) a[ub->dy] += ub->me * (W * W * sn);
    }
    for (int i = 0; i < n; i++) s->b[i] = 0.0;
    band_matvec_add(n, k, ld, m->K, q, s->b);
    for (int i = 0; i < n; i++) a[i] -= s->b[i];
    for (int i = 0; i < ns; i++) a[s->S[i]] += s->fS[i];
    band_lu Mf;
    int info = band_factor(n, k, ld, m->M, &Mf);
    if (info != 0) { /* as the interpreter: massless DOFs start from rest */
        fprintf(stderr, "hand_newmark: M is singular (DOF %d): starting from zero acceleration\n",
                info - 1);
        memset(a, 0, (size_t)n * sizeof *a);
    } else {
        band_solve(&Mf, a);
        band_lu_free(&Mf);
    }

    info = band_factor(n, k, ld, Ab, &s->A);
    if (info != 0) {
        fprintf(stderr, "hand_newmark: the Newmark matrix A is singular (DOF %d)\n", info - 1);
        return -1;
    }
    for (int j = 0; j < ns; j++) {
        double *zj = s->Z + (size_t)j * n;
        zj[s->S[j]] = 1.0;
        band_solve(&s->A, zj);
        for (int i = 0; i < ns; i++) s->W[(size_t)j * ns + i] = zj[s->S[i]];
    }
    free(D);
    free(Ab);
    return 0;
}

/* b = f(t): gravity and the unbalances at time t (angle w t, no angular
   acceleration at constant speed). */
static inline void load_at(const solver *s, double t, double *restrict b)
{
    const model *m = s->m;
    memcpy(b, m->fgrav, (size_t)s->n * sizeof *b);
    for (int u = 0; u < m->nub; u++) {
        const unbalance *ub = &m->ub[u];
        double W = m->w[ub->rotor], ph = W * t + ub->phase;
        double c, sn;
        angle_sincos(ph, &sn, &c); /* as whirl's unbalance (runtime/laws/excite.h) */
        if (ub->dx >= 0) b[ub->dx] += ub->me * (W * W * c);
        if (ub->dy >= 0) b[ub->dy] += ub->me * (W * W * sn);
    }
}

/* The predictor of DOF j from q, v, a at the step's start, and the vectors
   the right-hand side multiplies. */
static inline void predict(const solver *s, int j, double qj, double vj, double aj)
{
    double qt = qj + s->h * vj + s->qa * aj, vt = vj + s->va * aj;
    s->qt[j] = qt;
    s->vt[j] = vt;
    s->xm[s->k + j] = s->c0 * qt;
    s->xd[s->k + j] = s->c1 * qt - vt;
}

/* b += c0 M qt + D (c1 qt - vt), row by row: each row a dot product over
   the band, so nothing is stored while the window slides. */
static inline void rhs(const solver *s, double *restrict b)
{
    const int n = s->n, wp = s->wp;
    const double *restrict xm = s->xm, *restrict xd = s->xd;
    for (int i = 0; i < n; i++) {
        const double *restrict rm = s->mdr + (size_t)i * 2 * wp, *restrict rdm = rm + wp;
        b[i] += dot2(wp, rm, xm + i, rdm, xd + i);
    }
}

/* |J|inf of the ns x ns column-major J: its largest row sum. */
static double row_norm(const double *J, int ns)
{
    double r = 0;
    for (int i = 0; i < ns; i++) {
        double sum = 0;
        for (int j = 0; j < ns; j++) sum += fabs(J[j * ns + i]);
        r = fmax(r, sum);
    }
    return r;
}

/* Is the iterate whose residual is g within tol of the solution?  Yes when
   the increment that led to it (dnorm) is, or when the simplified Newton
   correction -J^-1 g, solved with the factors of the last Newton matrix
   (in s->J, s->piv), is: that correction estimates the iterate's own
   error, where the increment before it estimates the previous one's. */
static int newton_settled(solver *s, const double *g, double dnorm, double tol)
{
    if (dnorm <= tol) return 1;
    for (int i = 0; i < s->ns; i++) s->dS[i] = -g[i];
    dense_solve(s->ns, s->J, s->piv, s->dS);
    return inf_norm(s->dS, s->ns) <= tol;
}

/* Newton on q_S (see runtime/newmark.h): y holds A^-1 b; on return fS is
   the rub force of the step.  Terminates as the file's top comment says.
   0, or -1 with a message. */
static int newton(solver *s, double t)
{
    const int ns = s->ns;
    const double *W = s->W, c1 = s->c1;
    double *qS = s->qS, *vS = s->vS, *fS = s->fS, *g = s->g;
    /* predictor: the last step's forces */
    for (int i = 0; i < ns; i++) {
        double acc = s->y[s->S[i]];
        for (int j = 0; j < ns; j++) acc += W[j * ns + i] * fS[j];
        qS[i] = acc;
    }
    double dnorm = INFINITY, jnorm = 0; /* the last increment, the last Newton matrix's norm */
    int it;
    for (it = 0; it <= NEWTON_MAX_ITER; it++) {
        for (int i = 0; i < ns; i++) {
            int d = s->S[i];
            vS[i] = s->vt[d] + c1 * (qS[i] - s->qt[d]);
        }
        int contacts = rub_forces(s, qS, vS, fS, s->Jt);
        if (contacts < 0) {
            fprintf(stderr, "hand_newmark: the rub force is not finite at t = %.9g s\n", t);
            return -1;
        }
        for (int i = 0; i < ns; i++) {
            double acc = qS[i] - s->y[s->S[i]];
            for (int j = 0; j < ns; j++) acc -= W[j * ns + i] * fS[j];
            g[i] = acc;
        }
        double scale = inf_norm(qS, ns) + s->L, tol = NEWTON_TOL * scale;
        double reach = fmax(NEWTON_TOL, NEWTON_ROUNDING * DBL_EPSILON * jnorm) * scale;
        if (inf_norm(g, ns) <= reach &&
            ((it > 0 && newton_settled(s, g, dnorm, tol)) || (it == 0 && contacts == 0)))
            break; /* without contact the step is linear: the predictor is the solution */
        if (it == NEWTON_MAX_ITER) break;
        /* J = I - W Jt, J d = -g */
        for (int j = 0; j < ns; j++)
            for (int i = 0; i < ns; i++) {
                double acc = i == j ? 1.0 : 0.0;
                for (int l = 0; l < ns; l++) acc -= W[l * ns + i] * s->Jt[j * ns + l];
                s->J[j * ns + i] = acc;
            }
        jnorm = row_norm(s->J, ns);
        for (int i = 0; i < ns; i++) s->dS[i] = -g[i];
        if (dense_factor(ns, s->J, s->piv) != 0) break;
        dense_solve(ns, s->J, s->piv, s->dS);
        for (int i = 0; i < ns; i++) qS[i] += s->dS[i];
        dnorm = inf_norm(s->dS, ns);
        s->newton_iterations++;
    }
    if (it > s->max_iterations) s->max_iterations = it;
    if (!(inf_norm(g, ns) <= NEWTON_TOL * (inf_norm(qS, ns) + s->L))) {
        fprintf(stderr,
                "hand_newmark: Newton's method did not converge at t = %.9g s (residual %.3g m "
                "after %d iterations)\n",
                t, inf_norm(g, ns), it);
        return -1;
    }
    return 0;
}

/* nsteps steps from q, v, a at t = 0; the final q in s->y (q itself if no
   steps).  0, or -1 with a message. */
static int integrate(solver *s, long nsteps, const double *q, const double *v, const double *a)
{
    const int n = s->n, ns = s->ns;
    const double h = s->h, c0 = s->c0, gh = s->gh;
    double *restrict b = s->b, *restrict y = s->y;
    memcpy(y, q, (size_t)n * sizeof *y);
    if (nsteps <= 0) return 0;
    double t = 0.0;
    load_at(s, t + h, b);
    for (int j = 0; j < n; j++) predict(s, j, q[j], v[j], a[j]);
    rhs(s, b);
    for (long step = 1;; step++) {
        /* y = A^-1 b, then the rub */
        memcpy(y, b, (size_t)n * sizeof *y);
        band_solve(&s->A, y);
        if (ns) {
            if (newton(s, t + h)) return -1;
            int contact = 0;
            for (int j = 0; j < ns; j++) {
                double fj = s->fS[j];
                if (fj == 0.0) continue;
                contact = 1;
                const double *restrict zj = s->Z + (size_t)j * n;
                axpy(n, fj, zj, y);
            }
            s->contact_steps += contact;
        }
        t = step * h; /* no drift from summing h */
        /* a, v at t and the next step's predictor in one pass, then its right-hand side */
        double sum = 0;
        if (step < nsteps) {
            for (int j = 0; j < n; j++) {
                double a1 = c0 * (y[j] - s->qt[j]), v1 = s->vt[j] + gh * a1;
                sum += y[j];
                predict(s, j, y[j], v1, a1);
            }
            load_at(s, t + h, b);
            rhs(s, b);
        } else {
            for (int j = 0; j < n; j++) sum += y[j];
        }
        if (!isfinite(sum)) {
            fprintf(stderr, "hand_newmark: the solution is not finite at t = %.9g s (step %ld)\n",
                    t, step);
            return -1;
        }
        if (step == nsteps) return 0;
    }
}

static void solver_free(solver *s)
{
    double *bufs[] = {s->mdr, s->xm, s->xd, s->b,  s->qt, s->vt, s->y, s->Z,
                      s->W,   s->qS, s->vS, s->fS, s->g,  s->dS, s->J, s->Jt};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
    band_lu_free(&s->A);
    free(s->S);
    free(s->piv);
}

static void model_free(model *m)
{
    for (int r = 0; r < m->nrot; r++) free(m->G[r]);
    double *bufs[] = {m->w, m->M, m->C, m->K, m->fgrav, m->q0};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
    free(m->G);
    free(m->ub);
    free(m->rub);
}

/* -------------------------------------------------------------------- main --- */

static void usage(void)
{
    fprintf(stderr, "usage: hand_newmark SYSTEM_FILE [--steps N] [--out FILE] [--stats]\n");
    exit(1);
}

int main(int argc, char **argv)
{
    const char *path = NULL, *out = NULL;
    long nsteps = -1;
    int stats = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
            char *end;
            errno = 0;
            nsteps = strtol(argv[++i], &end, 10);
            if (end == argv[i] || *end || errno || nsteps < 0) {
                fprintf(stderr, "hand_newmark: --steps expects a whole number >= 0, not '%s'\n",
                        argv[i]);
                return 1;
            }
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out = argv[++i];
        } else if (strcmp(argv[i], "--stats") == 0) {
            stats = 1;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "hand_newmark: unknown or incomplete option '%s'\n", argv[i]);
            usage();
        } else if (!path) {
            path = argv[i];
        } else {
            usage();
        }
    }
    if (!path) usage();

    model m;
    read_model(path, &m);
    if (nsteps < 0) { /* as the interpreter: the whole steps within the duration */
        double ns = floor(m.duration / m.h + 1e-9);
        if (ns > 1e15) {
            fprintf(stderr, "hand_newmark: duration/step = %g steps is too many\n", ns);
            return 1;
        }
        nsteps = (long)ns;
    }

    solver s;
    double *q = xcalloc((size_t)m.n, sizeof *q), *v = xcalloc((size_t)m.n, sizeof *v),
           *a = xcalloc((size_t)m.n, sizeof *a);
    if (solver_init(&s, &m, q, v, a)) return 2;

    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int rc = integrate(&s, nsteps, q, v, a);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (rc == 0) {
        double wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
        printf("steps %ld wall_s %.9g steps_per_s %.9g\n", nsteps, wall,
               wall > 0 ? (double)nsteps / wall : 0.0);
        if (stats)
            fprintf(stderr,
                    "hand_newmark: %d DOFs, band %d (U %d), %d rub DOFs; %ld Newton iterations "
                    "(at most %d a step), %ld steps in contact\n",
                    m.n, m.k, s.A.ku, s.ns, s.newton_iterations, s.max_iterations, s.contact_steps);
    } else {
        rc = 2;
    }
    if (rc == 0 && out) {
        FILE *fp = fopen(out, "w");
        if (!fp) {
            fprintf(stderr, "hand_newmark: cannot write %s: %s\n", out, strerror(errno));
            rc = 1;
        } else {
            for (int i = 0; i < m.n; i++) fprintf(fp, "%.17g\n", s.y[i]);
            if (fclose(fp) != 0) {
                fprintf(stderr, "hand_newmark: cannot write %s\n", out);
                rc = 1;
            }
        }
    }
    free(q), free(v), free(a);
    solver_free(&s);
    model_free(&m);
    return rc;
}
