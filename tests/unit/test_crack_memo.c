/*
 * test_crack_memo.c — the crack's compliance computed once per depth
 * (runtime/laws/crack.h, crack_compliance_once) and the two-pass Jacobian
 * scatter (runtime/numerics/nl_port.h) give the numbers of the direct
 * computations.
 *
 *  1. Twelve cracks (more than the CRACK_MEMO rows kept; pairs of the
 *     same depth in shafts of 40 and 50 mm), visited in a
 *     shuffled order three times over, as a model with several cracks or
 *     an event that changes a depth does: each compliance is bit for bit
 *     crack_compliance's (the quadrature of (9k.1) done afresh).
 *  2. Tᵀ D T scattered through W = D T against the quadruple sum
 *     Σ_rc T_ri D_rc T_cj, with a dense T (no zeros to skip) and with
 *     T's zeros (a port's selection): to 1e-14 of the largest entry.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/crack.h"
#include "runtime/numerics/nl_port.h"

#include <stdlib.h>
#include <string.h>

static void case_memo(void)
{
    double depth[12], Ds[12], E = 200e9, nu = 0.3;
    for (int i = 0; i < 12; i++) depth[i] = 0.0005 + 0.003 * (i / 2), Ds[i] = i % 2 ? 0.04 : 0.05;
    int same = 0;
    for (int pass = 0; pass < 3; pass++)
        for (int j = 0; j < 12; j++) {
            int i = (5 * j + pass) % 12;
            double cn, ct, wn, wt;
            crack_compliance_once(depth[i], Ds[i], E, nu, &cn, &ct);
            crack_compliance(depth[i], Ds[i], E, nu, &wn, &wt);
            same += cn == wn && ct == wt;
            /* the same crack again: now from the memo */
            crack_compliance_once(depth[i], Ds[i], E, nu, &cn, &ct);
            same += cn == wn && ct == wt;
        }
    printf("memo: %d of 72 compliances bit for bit\n", same);
    CHECK(same == 72);
}

static void case_scatter(int zeros)
{
    enum { M = 8, ND = 10, NS = 12 };
    double T[M * NL_PORT_MAXDOF] = {0}, Dm[M * M], J[NS * NS] = {0}, want[NS * NS] = {0};
    int s[ND];
    for (int j = 0; j < ND; j++) s[j] = (7 * j + 3) % NS;
    srand(7);
    for (int r = 0; r < M; r++)
        for (int j = 0; j < ND; j++)
            T[r * NL_PORT_MAXDOF + j] =
                zeros && (r + j) % 3 ? 0.0 : (double)rand() / RAND_MAX - 0.5;
    for (int i = 0; i < M * M; i++) Dm[i] = (double)rand() / RAND_MAX - 0.5;
    nl_port_scatter_one(T, s, ND, M, NS, Dm, J);
    double big = 0, err = 0;
    for (int i = 0; i < ND; i++)
        for (int j = 0; j < ND; j++) {
            double acc = 0;
            for (int r = 0; r < M; r++)
                for (int c = 0; c < M; c++)
                    acc += T[r * NL_PORT_MAXDOF + i] * Dm[r * M + c] * T[c * NL_PORT_MAXDOF + j];
            want[s[j] * NS + s[i]] += acc;
        }
    for (int i = 0; i < NS * NS; i++) big = fmax(big, fabs(want[i]));
    for (int i = 0; i < NS * NS; i++) err = fmax(err, fabs(J[i] - want[i]));
    printf("scatter (%s T): largest %.3g, off by %.3g\n", zeros ? "sparse" : "dense", big, err);
    CHECK(big > 0.1);
    CHECK(err <= 1e-14 * big);
}

int main(void)
{
    case_memo();
    case_scatter(0);
    case_scatter(1);
    return test_report("unit_crack_memo");
}
