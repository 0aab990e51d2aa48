/*
 * test_static_seals.c — a seal left out of a static analysis on request
 * (`analysis static { seals exclude; }`, runtime/statics.h,
 * sta_solve_seals; docs/analyses.md, "Static deflection").
 *
 * A simply supported steel shaft (L = 1 m, d = 40 mm, E = 200 GPa,
 * ν = 0.3, Timoshenko, 8 elements) on rigid end supports, a force
 * F = 1000 N along −y at mid-span, and a seal of k_s = 2 MN/m to ground at
 * mid-span.  The shaft's own mid-span stiffness is
 *     1/k_b = L³/(48 E I) + L/(4 κ G A),  κ = 6(1 + ν)/(7 + 6ν),
 * so by statics (the seal a spring in parallel at the loaded point):
 *     seals include:  δ = F/(k_b + k_s), the seal's reaction k_s δ, the ends
 *                     (F − k_s δ)/2 each;
 *     seals exclude:  δ = F/k_b, the seal's reaction 0, the ends F/2 each.
 * Both to 1e-9.  On rigid supports a seal included becomes a support
 * (mid-span held: δ = 0); excluded it is none (δ = F/k_b again).  The
 * IR carries `exclude_seals`; a seal with a coefficient table against
 * speed is left out the same way.
 */
#include "tests/support/testlib.h"

#include "runtime/statics.h"

#include <stdio.h>
#include <string.h>

static const double L = 1.0, d = 0.040, E = 200e9, nu = 0.3, F = 1000, ks = 2e6;

static double shaft_k(void)
{
    double Iz = M_PI * pow(d, 4) / 64, A = M_PI * d * d / 4, G = E / (2 * (1 + nu));
    double kappa = 6 * (1 + nu) / (7 + 6 * nu);
    return 1 / (L * L * L / (48 * E * Iz) + L / (4 * kappa * G * A));
}

/* Mid-span deflection (−y) and the seal's and first end's reactions (y). */
static void solve(const char *seal, const char *analysis, double *delta, double *rs, double *ra)
{
    char text[2048];
    snprintf(text, sizeof text,
             "material steel { density 0 kg/m^3; E 200 GPa; poisson 0.3; }\n"
             "rotor R { speed 3000 rpm;\n"
             "  shaft steel { section 1 m od 40 mm elements 8; }\n"
             "  station M at 500 mm; }\n"
             "bearing A at R:0 mm { rigid; } bearing B at R:1 m { rigid; }\n"
             "seal S at R:500 mm { %s }\n"
             "force P at R.M { amplitude 1000 N; frequency 0 rad/s; direction -y; }\n"
             "analysis static { %s }\n",
             seal, analysis);
    ir_model *ir = test_compile(text);
    *delta = *rs = *ra = NAN;
    CHECK(ir != NULL);
    if (!ir) return;
    const ir_analysis *a = &ir->analyses[ir->nanalyses - 1];
    CHECK(a->kind == IR_ANALYSIS_STATIC);
    sta_result r;
    char err[512] = "";
    int rc = sta_solve_seals(ir, a->rigid_supports, 1, a->exclude_seals, &r, err, sizeof err);
    if (rc) fprintf(stderr, "%s\n", err);
    CHECK(rc == 0);
    for (int k = 0; rc == 0 && k < ir->nnodes; k++)
        if (fabs(sta_node_z(ir, k) - L / 2) < 1e-12) *delta = -r.q[ir->nodes[k].dof[IR_UY]];
    for (int b = 0; rc == 0 && b < ir->nbearings; b++) {
        if (!strcmp(ir->bearings[b].name, "S")) *rs = r.reaction[b][1];
        if (!strcmp(ir->bearings[b].name, "A")) *ra = r.reaction[b][1];
    }
    if (rc == 0) sta_result_free(&r);
    ir_free(ir);
}

int main(void)
{
    double kb = shaft_k(), dl, rs, ra;
    const char *spring = "k 2 MN/m;";
    const char *table = "k table { point 1000 rpm, 2 MN/m; point 5000 rpm, 2 MN/m; }";
    solve(spring, "", &dl, &rs, &ra);
    printf("seal included: sag %.10g m (hand %.10g), seal %.6g N, end %.6g N\n", dl, F / (kb + ks),
           rs, ra);
    CHECK_CLOSE(dl, F / (kb + ks), 1e-9);
    CHECK_CLOSE(fabs(rs), ks * F / (kb + ks), 1e-9);
    CHECK_CLOSE(fabs(ra), (F - ks * F / (kb + ks)) / 2, 1e-9);
    for (int t = 0; t < 2; t++) {
        solve(t ? table : spring, "seals exclude;", &dl, &rs, &ra);
        printf("seal excluded (%s): sag %.10g m (hand %.10g), seal %.6g N, end %.6g N\n",
               t ? "table" : "constant", dl, F / kb, rs, ra);
        CHECK_CLOSE(dl, F / kb, 1e-9);
        CHECK(rs == 0.0);
        CHECK_CLOSE(fabs(ra), F / 2, 1e-9);
    }
    solve(spring, "supports rigid;", &dl, &rs, &ra);
    printf("rigid supports, seal included: sag %.3g m\n", dl);
    CHECK(fabs(dl) < 1e-12);
    solve(spring, "supports rigid; seals exclude;", &dl, &rs, &ra);
    printf("rigid supports, seal excluded: sag %.10g m (hand %.10g)\n", dl, F / kb);
    CHECK_CLOSE(dl, F / kb, 1e-9);
    CHECK(rs == 0.0);
    return test_report("validation_static_seals");
}
