/*
 * test_rub.c — the radial rub kernel and rubbing rotors.
 *
 * 1. Kernel values by hand (runtime/laws/rub.h): δ = 0.1 mm, k = 1e7 N/m,
 *    μ = 0.1, R = 50 mm, the rotor centre at r = 0.3 mm, 30° from x, at
 *    rest, spinning at +100 rad/s (surface speed 5 m/s ≫ v_ε = 1 mm/s, so
 *    s = 1):  p = 0.2 mm, F_n = k p = 2000 N, n = (cos 30°, sin 30°) =
 *    (0.866025, 0.5), t = (−0.5, 0.866025),
 *    f = −F_n (n + μ t) = −2000 (0.816025, 0.586603) = (−1632.05, −1173.21) N,
 *    torque −μ F_n R = −10 N·m; spinning the other way flips the friction:
 *    f = −2000 (0.916025, 0.413397).  Inside the clearance the force is 0;
 *    just outside it is k times the penetration.  Jacobians match central
 *    differences at several states.
 * 2. A clearance larger than the orbit: the rub never engages and the
 *    response equals the rub-free model's (to the last bit).
 * 3. Force balance at one instant of a rubbing Jeffcott rotor, by hand:
 *    m ẍ + c ẋ + k x = m e (Ω² cos Ωt) + f_rub,x, with f_rub computed here
 *    from the state with the formula above, not by the kernel.
 */
#include "tests/support/testlib.h"

#include "runtime/integ.h"
#include "runtime/laws/rub.h"

#include <stdlib.h>
#include <string.h>

static const double P[RUB_NPARAM] = {1e-4, 1e7, 0.1, 0, 0.05, 0, 0, 1e-3};

static void hand_values(void)
{
    double c30 = cos(M_PI / 6), s30 = 0.5;
    double q[2] = {3e-4 * c30, 3e-4 * s30}, v[2] = {0, 0}, f[2], J[4], Jv[4], out[RUB_NOUT];
    CHECK(rub_contact(P, q, v, 100.0, f, J, Jv, out) == 1);
    CHECK_CLOSE(out[0], 2000.0, 1e-12);
    CHECK_CLOSE(f[0], -2000.0 * (c30 - 0.1 * s30), 1e-12);
    CHECK_CLOSE(f[1], -2000.0 * (s30 + 0.1 * c30), 1e-12);
    CHECK_NEAR(f[0], -1632.05, 0.01);
    CHECK_NEAR(f[1], -1173.21, 0.01);
    CHECK_CLOSE(out[3], -10.0, 1e-12);
    CHECK(rub_contact(P, q, v, -100.0, f, J, Jv, out) == 1); /* friction opposes the spin */
    CHECK_CLOSE(f[0], -2000.0 * (c30 + 0.1 * s30), 1e-12);
    CHECK_CLOSE(f[1], -2000.0 * (s30 - 0.1 * c30), 1e-12);
    CHECK_CLOSE(out[3], 10.0, 1e-12);
    /* the boundary */
    double in[2] = {1e-4 * (1 - 1e-12), 0}, at[2] = {1e-4 * (1 + 1e-6), 0};
    CHECK(rub_contact(P, in, v, 100.0, f, J, Jv, out) == 0);
    CHECK(f[0] == 0 && f[1] == 0);
    CHECK(rub_contact(P, at, v, 100.0, f, J, Jv, out) == 1);
    CHECK_CLOSE(-f[0], 1e7 * 1e-10, 1e-6);
    /* stator offset: the contact is measured from the stator's centre */
    double Po[RUB_NPARAM] = {1e-4, 1e7, 0, 0, 0.05, 5e-5, 0, 1e-3}, qo[2] = {1.2e-4, 0};
    CHECK(rub_contact(Po, qo, v, 0, f, J, Jv, out) == 0); /* 0.07 mm from the stator centre */
    qo[0] = -6e-5;
    CHECK(rub_contact(Po, qo, v, 0, f, J, Jv, out) == 1); /* 0.11 mm away, to the left */
    CHECK_CLOSE(f[0], 1e7 * 1e-5, 1e-9);
}

static void jacobians(void)
{
    /* with damping and a whirl velocity, near the friction's regularisation */
    double Pd[RUB_NPARAM] = {1e-4, 1e7, 0.2, 300, 0.05, 1e-5, -2e-5, 1e-3};
    double states[3][4] = {
        {2.5e-4, 1e-4, 0.02, -0.03}, {-1e-4, -1.6e-4, -0.1, 0.05}, {1.3e-4, 0, 0, 5e-4}};
    double omegas[3] = {300, -50, 0.0};
    for (int s = 0; s < 3; s++) {
        double q[2] = {states[s][0], states[s][1]}, v[2] = {states[s][2], states[s][3]};
        double f[2], J[4], Jv[4], out[RUB_NOUT];
        rub_contact(Pd, q, v, omegas[s], f, J, Jv, out);
        for (int j = 0; j < 2; j++) {
            double hq = 1e-10, hv = 1e-7, fp[2], fm[2], d[4], dv[4], o[RUB_NOUT];
            double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, vp[2] = {v[0], v[1]},
                   vm[2] = {v[0], v[1]};
            qp[j] += hq, qm[j] -= hq;
            rub_contact(Pd, qp, v, omegas[s], fp, d, dv, o);
            rub_contact(Pd, qm, v, omegas[s], fm, d, dv, o);
            for (int i = 0; i < 2; i++)
                CHECK_NEAR(J[2 * i + j], (fp[i] - fm[i]) / (2 * hq), 1e-5 * 1e7);
            vp[j] += hv, vm[j] -= hv;
            rub_contact(Pd, q, vp, omegas[s], fp, d, dv, o);
            rub_contact(Pd, q, vm, omegas[s], fm, d, dv, o);
            for (int i = 0; i < 2; i++)
                CHECK_NEAR(Jv[2 * i + j], (fp[i] - fm[i]) / (2 * hv), 1e-4 * (300 + 2e5));
        }
    }
}

static const char *jeffcott =
    "rigid JR { speed 2900 rpm; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 mm;\n"
    "  unbalance 200 g*mm at 0 deg; station A at -100 mm; station B at 100 mm; station C at 0 mm; "
    "}\n"
    "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\nbearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; "
    "}\n";

/* Run n Newmark steps of model text; copy the final x history into hist. */
static void run(const char *text, int n, double *hist, nm_state *keep, ts_system *sys_out,
                ir_model **ir_out)
{
    ir_model *ir = test_compile(text);
    ts_system sys;
    char err[256];
    if (ts_build(ir, &sys, err, sizeof err)) exit(2);
    nm_opts o = nm_defaults(2e-5);
    nm_state nm;
    if (nm_init(&nm, &sys, &o, NULL, NULL, 0.0, err, sizeof err)) exit(2);
    int dx = ir->nodes[0].dof[IR_UX];
    for (int i = 0; i < n; i++) {
        if (nm_step(&nm, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            exit(2);
        }
        if (hist) hist[i] = nm.q[dx];
    }
    if (keep) {
        *keep = nm;
        *sys_out = sys;
        *ir_out = ir;
        return;
    }
    nm_free(&nm);
    ts_free(&sys);
    ir_free(ir);
}

static void wide_clearance(void)
{
    char with[2048];
    snprintf(with, sizeof with,
             "%srub R1 at JR.C { clearance 1 m; stiffness 1e7 N/m; friction 0.1; radius 50 mm; }\n",
             jeffcott);
    int n = 5000;
    double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
    run(jeffcott, n, a, NULL, NULL, NULL);
    run(with, n, b, NULL, NULL, NULL);
    int same = 1;
    for (int i = 0; i < n; i++) same &= a[i] == b[i];
    CHECK(same);
    CHECK(fabs(a[n - 1]) > 1e-6); /* it does move */
    free(a), free(b);
}

static void force_balance(void)
{
    char with[2048];
    snprintf(
        with, sizeof with,
        "%srub R1 at JR.C { clearance 0.1 mm; stiffness 1e7 N/m; friction 0.1; radius 50 mm; }\n",
        jeffcott);
    nm_state nm;
    ts_system sys;
    ir_model *ir;
    /* 0.3 s: the orbit has grown into the clearance */
    run(with, 15000, NULL, &nm, &sys, &ir);
    int dx = ir->nodes[0].dof[IR_UX], dy = ir->nodes[0].dof[IR_UY];
    double x = nm.q[dx], y = nm.q[dy], vx = nm.v[dx], vy = nm.v[dy], ax = nm.a[dx];
    double r = hypot(x, y), W = 2900 * M_PI / 30, t = nm.t;
    CHECK(r > 1e-4); /* in contact at this instant */
    /* by hand: F_n = k (r − δ), friction −μ F_n t̂ (Ω R ≫ v_ε) */
    double Fn = 1e7 * (r - 1e-4), nx = x / r, ny = y / r, tx = -ny;
    double frub_x = -Fn * (nx + 0.1 * tx);
    double lhs = 10 * ax + 200 * vx + 1e6 * x;
    double rhs = 0.2e-3 * W * W * cos(W * t) + frub_x;
    printf("force balance at t = %.5f s: m a + c v + k x = %.6f N, unbalance + rub = %.6f N (F_n "
           "%.3f N)\n",
           t, lhs, rhs, Fn);
    CHECK_CLOSE(lhs, rhs, 1e-8);
    (void)vy;
    nm_free(&nm);
    ts_free(&sys);
    ir_free(ir);
}

int main(void)
{
    hand_values();
    jacobians();
    wide_clearance();
    force_balance();
    return test_report("rub");
}
