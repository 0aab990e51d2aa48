/*
 * test_nl_ports.c — the interpreter's element glue (runtime/nlel.c's
 * nl_eval: T's nonzero terms gathered and scattered, one copy of the
 * evaluation per common shape, a loop without Jacobians for explicit
 * methods) against the dense products it replaced: every port coordinate
 * p = T x and every force Tᵀ f by nl_port.h's loops over all of T, each
 * element's kernel called directly, and the Jacobians by
 * nl_port_scatter_jacobian.  Bit for bit (memcmp), on the models named on
 * the command line, at states that include exact zeros of both signs:
 *
 *  1. forces alone (a = NULL, no Jacobians: RK4's and DP54's call);
 *  2. forces with Jq, Jv (Newmark's call), and with outputs;
 *  3. the port motion each kernel is handed (pq, pv, logged by a kernel
 *     wrapping the element's own), sign of zero included;
 *  4. the shapes met: the models must reach each of nlel.c's shapes with
 *     a station offset (nd 4, m 2; nd 8, m 4), a node without tilt (2, 2)
 *     and one taking the general (dense) path.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/kinds.h"
#include "runtime/nlel.h"
#include "runtime/numerics/nl_port.h"
#include "runtime/tsys.h"

#include <stdlib.h>
#include <string.h>

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) free(s), s = NULL;
    if (s) s[n] = 0;
    fclose(f);
    return s;
}

/* State k of n DOFs: for k = 0 and 1 all −0 (products ±0 that the dense
   sums, started at +0, turn into +0), then values of a few µm and mm/s
   with every third an exact zero, of the sign k's parity gives. */
static void state(int n, int k, double *q, double *v)
{
    srand(11u + (unsigned)k);
    double zero = k % 2 ? -0.0 : 0.0;
    for (int i = 0; i < n; i++) {
        q[i] = k < 2 ? -0.0 : 2e-5 * ((double)rand() / RAND_MAX - 0.5);
        v[i] = k < 2 ? -0.0 : 2e-2 * ((double)rand() / RAND_MAX - 0.5);
        if (k >= 2 && i % 3 == k % 3) q[i] = zero;
        if (k >= 2 && i % 3 == (k + 1) % 3) v[i] = -zero;
    }
}

/* nl_eval's answer recomputed with T's dense products. */
static int reference(const nl_set *set, double t, const double *q, const double *v,
                     const nl_rotors *rot, double *fS, double *Jq, double *Jv, double *out)
{
    int ns = set->ns, contacts = 0, beyond = 0;
    memset(fS, 0, (size_t)ns * sizeof *fS);
    if (Jq)
        memset(Jq, 0, (size_t)ns * ns * sizeof *Jq), memset(Jv, 0, (size_t)ns * ns * sizeof *Jv);
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        int m = e->kind->coords * law_ports(e->kind);
        double pq[NL_MAX_COORD] = {0}, pv[NL_MAX_COORD] = {0}, pa[NL_MAX_COORD] = {0};
        nl_port_gather(e->T, e->dof, e->ndof, m, q, v, pq, pv);
        law_motion mo = {.q = pq,
                         .v = pv,
                         .a = pa,
                         .omega = rot->w[e->rotor],
                         .alpha = rot->alpha[e->rotor],
                         .theta = rot->theta[e->rotor],
                         .theta2 = rot->theta[e->rotor2],
                         .t = t,
                         .ctx = e->ctx,
                         .jacobian = Jq != NULL};
        double f[NL_MAX_COORD], dq[64], dv[64], da[64] = {0}, o[NL_MAX_OUT];
        int k = e->kind->kernel(e->param, &mo, f, dq, dv, e->kind->inertia ? da : NULL, o);
        for (int r = 0; r < m; r++)
            if (!isfinite(f[r])) return NL_NOT_FINITE;
        beyond |= k == LAW_BEYOND;
        int c = k == LAW_BEYOND ? 1 : k;
        if (out) memcpy(out + i * NL_MAX_OUT, o, (size_t)e->kind->nout * sizeof *o);
        nl_port_scatter_force(e->T, e->s, e->ndof, m, f, fS);
        if (Jq && c) nl_port_scatter_jacobian(e->T, e->s, e->ndof, m, ns, dq, dv, Jq, Jv);
        contacts += c;
    }
    return beyond ? NL_BEYOND : contacts;
}

/* Each kernel call's port motion (pq, pv), logged by a kernel that wraps
   the element's own: the coordinates themselves are compared, down to the
   sign of a zero, which a force may not show. */
enum { LOG_MAX = 1 << 14, WRAP_MAX = 16 };
static double motion_log[LOG_MAX];
static int log_n;
static const nl_set *wrapped;
static law_kernel wrapped_kernel[WRAP_MAX];
static law_kind wrapped_kind[WRAP_MAX];

static int logging_kernel(const double *p, const law_motion *mo, double *f, double *dq, double *dv,
                          double *da, double *out)
{
    int i = 0;
    while (i < wrapped->count && wrapped->el[i].param != p) i++;
    int m = wrapped_kind[i].coords * law_ports(&wrapped_kind[i]);
    for (int r = 0; r < m && log_n + 2 <= LOG_MAX; r++)
        motion_log[log_n++] = mo->q[r], motion_log[log_n++] = mo->v[r];
    return wrapped_kernel[i](p, mo, f, dq, dv, da, out);
}

static void wrap_kernels(nl_set *set)
{
    wrapped = set;
    for (int i = 0; i < set->count && i < WRAP_MAX; i++) {
        wrapped_kind[i] = *set->el[i].kind;
        wrapped_kernel[i] = wrapped_kind[i].kernel;
        wrapped_kind[i].kernel = logging_kernel;
        set->el[i].kind = &wrapped_kind[i];
    }
}

static int same_bits(const double *a, const double *b, size_t n)
{
    return memcmp(a, b, n * sizeof *a) == 0;
}

/* The shapes of nlel.c (nd, m, terms a row, terms a column) this test
   must meet, and the general one. */
static int shape_4_2, shape_8_4, shape_2_2, shape_general;

static void case_model(const char *path)
{
    char *text = read_text(path);
    CHECK(text != NULL);
    if (!text) return;
    ir_model *ir = test_compile(text);
    free(text);
    CHECK(ir != NULL);
    if (!ir) return;
    ts_system sys;
    char err[256];
    int built = ts_build(ir, &sys, err, sizeof err);
    CHECK(built == 0);
    if (built) {
        fprintf(stderr, "%s: %s\n", path, err);
        ir_free(ir);
        return;
    }
    const nl_set *set = &sys.nl;
    CHECK(set->count <= WRAP_MAX);
    wrap_kernels(&sys.nl);
    double *log1 = malloc(LOG_MAX * sizeof *log1);
    int n1 = 0, logs_same = 0;
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        int m = e->kind->coords * law_ports(e->kind);
        shape_4_2 += e->ndof == 4 && m == 2 && e->kg == 2 && e->ks == 1;
        shape_8_4 += e->ndof == 8 && m == 4 && e->kg == 2 && e->ks == 1;
        shape_2_2 += e->ndof == 2 && m == 2 && e->kg == 1 && e->ks == 1;
        shape_general += m > 4 || m == 3;
    }
    int n = sys.n, ns = set->ns, same = 0, runs = 0, contacts = 0;
    size_t nn = (size_t)ns * ns, no = (size_t)set->count * NL_MAX_OUT;
    double *q = calloc((size_t)n, sizeof *q), *v = calloc((size_t)n, sizeof *v);
    double *f1 = calloc((size_t)ns, sizeof *f1), *f2 = calloc((size_t)ns, sizeof *f2);
    double *J1 = calloc(4 * nn, sizeof *J1), *o1 = calloc(no, sizeof *o1),
           *o2 = calloc(no, sizeof *o2);
    double w[IR_MAX_ROTORS + 1] = {0}, al[IR_MAX_ROTORS + 1] = {0}, th[IR_MAX_ROTORS + 1] = {0};
    for (int r = 0; r < sys.nrot; r++) w[r] = 300.0 + 40 * r, th[r] = 0.7 + 1.3 * r;
    nl_rotors rot = {w, al, th, NULL};
    for (int k = 0; k < 24; k++) { /* scaled up to reach contact in every element */
        state(n, k, q, v);
        for (int i = 0; i < n; i++) q[i] *= 1 + k, v[i] *= 1 + k;
        int bad = -1;
        /* 1: forces alone */
        log_n = 0;
        int c1 = nl_eval(set, 0.01 * k, q, v, NULL, &rot, f1, NULL, NULL, NULL, o1, &bad);
        memcpy(log1, motion_log, (size_t)log_n * sizeof *log1), n1 = log_n, log_n = 0;
        int c2 = reference(set, 0.01 * k, q, v, &rot, f2, NULL, NULL, o2);
        logs_same += n1 == log_n && same_bits(log1, motion_log, (size_t)n1);
        same += c1 == c2 && same_bits(f1, f2, (size_t)ns) && same_bits(o1, o2, no);
        runs++;
        contacts += c1 > 0;
        /* 2: with Jacobians */
        double *Jq1 = J1, *Jv1 = J1 + nn, *Jq2 = J1 + 2 * nn, *Jv2 = J1 + 3 * nn;
        log_n = 0;
        c1 = nl_eval(set, 0.01 * k, q, v, NULL, &rot, f1, Jq1, Jv1, NULL, o1, &bad);
        memcpy(log1, motion_log, (size_t)log_n * sizeof *log1), n1 = log_n, log_n = 0;
        c2 = reference(set, 0.01 * k, q, v, &rot, f2, Jq2, Jv2, o2);
        logs_same += n1 == log_n && same_bits(log1, motion_log, (size_t)n1);
        same += c1 == c2 && same_bits(f1, f2, (size_t)ns) && same_bits(Jq1, Jq2, nn) &&
                same_bits(Jv1, Jv2, nn) && same_bits(o1, o2, no);
        runs++;
    }
    printf("%s: port motion bit for bit in %d of %d evaluations\n", path, logs_same, runs);
    CHECK(logs_same == runs);
    free(log1);
    printf("%s: %d elements, %d of %d evaluations bit for bit, %d states in contact\n", path,
           set->count, same, runs, contacts);
    CHECK(same == runs);
    CHECK(contacts > 0);
    free(q), free(v), free(f1), free(f2), free(J1), free(o1), free(o2);
    ts_free(&sys);
    ir_free(ir);
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) case_model(argv[i]);
    printf("shapes: 4x2 %d, 8x4 %d, 2x2 %d, general %d\n", shape_4_2, shape_8_4, shape_2_2,
           shape_general);
    CHECK(shape_4_2 > 0 && shape_8_4 > 0 && shape_2_2 > 0 && shape_general > 0);
    return test_report("unit_nl_ports");
}
