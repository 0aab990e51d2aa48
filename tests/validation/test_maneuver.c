/*
 * test_maneuver.c — a rotor in a maneuvering frame against closed forms
 * (docs/physics.md §9j).  The rotor: a rigid body, m = 10 kg, Id = 0.5,
 * Ip = 0.2 kg·m², its centre of mass midway between two bearings k = 1e6 N/m
 * at ±a = ±0.2 m, so that translation (k_x = 2k) and tilt (k_t = 2 k a²)
 * decouple.
 *
 * 1. Steady turn about y, radius R, rate w: the static offset along x is
 *    −m R w² / (2k − m w²) (the centrifugal load over the stiffness less its
 *    own centrifugal softening), the same at every spin Ω; the tilt is
 *    θx = −Ip Ω w / (k_t − (Ip − Id) w²), linear in Ω (Euler's equations in
 *    the turning frame: the maneuver gyroscopic moment Ip Ω w about x).
 * 2. Roll at w_r about the shaft axis: in the frame, translation whirls at
 *    λ = ±√(2k/m) − w_r (m(z̈ + 2i w ż − w² z) + 2k z = 0 for z = x + iy), so
 *    the frequencies are ωn − w_r and ωn + w_r exactly, centrifugal softening
 *    included; tilt whirls at μ − w_r with μ the inertial whirl roots of a
 *    rotor spinning at Ω + w_r: −Id μ² + Ip (Ω + w_r) μ + k_t = 0.
 * 3. Overload N gn along −y is gravity N gn along −y: the same static state,
 *    on a flexible shaft with disks and a pedestal (consistent loads).
 * 4. A turn ramped in and out by its profile: back in level flight the
 *    state returns to the level static state.
 * 5. A general maneuver (a_b, ω_b with all components, X ≠ 0) under a
 *    ramped profile: Newmark converges at order 2 and RK4 at order 4 to
 *    the same motion (errors against RK4 at h/8).
 * 6. The profile kernel: s, ṡ and ∫s of a piecewise-linear table.
 * 8. A casing (a non-spinning rigid body on its own mounts, a rub's second
 *    port) moves with the frame and takes its own inertial load: in a turn
 *    rotor and casing offset by their own m a / (k − m w²), so they close
 *    the rub's clearance on one side only (the paper's local rub).
 * 9. Torsion: a non-spinning rotor with a drive K_d in a turn about y at w.
 *    Its small rotation φ in the frame, from Euler's equations with the
 *    inertia tensor turned by φ (I + [φ×]I − I[φ×], a derivation apart from
 *    the tilted-axis one of runtime/laws/maneuver.h), obeys
 *        Id φ̈x + Ip w φ̇z + (k_t − (Ip − Id) w²) φx = 0,
 *        Ip φ̈z − Ip w φ̇x + K_d φz = 0,
 *    so (k' − Id ν²)(K_d − Ip ν²) = Ip² w² ν² gives two frequencies ν; the
 *    others are √((2k − m w²)/m), √(2k/m) and √(k_t/Id).  And a roll ramped
 *    in at ṡ ω_z needs the torque Ip ṡ ω_z: the static twist is
 *    −Ip ṡ ω_z / K_d.
 * 10. The body kernel (runtime/laws/maneuver.h) against Euler's equations
 *    written another way: the torque a spinning axisymmetric body needs,
 *    H = I_B (ω_b + φ̇ + Ω n), I_B = I + [φ×]I − I[φ×], n = ẑ + φ × ẑ,
 *    M = Ḣ + ω_b × H, differentiated numerically in φ, φ̇ at φ = 0: its
 *    damping, stiffness and constant torque equal s D + Ω G, ṡ K1 + s² K2 +
 *    s Ω K3 and −(ṡ f_α + s² f_c + s Ω f_g) for every ω_0, s, ṡ, Ω.
 * 11. Axial DOFs (`dofs all`), the same body on an axial spring k_z at A
 *    (and a drive K_d on its twist), in a frame yawing steadily at w about
 *    y with an axial acceleration a_z, its origin at X = (X0, 0, Z0) from
 *    the centre (the body's centre at r = X + 0.2 m ẑ).  The translational
 *    equation m(ü + 2ω×u̇ + ω×(ω×u)) + K u = −m(a + ω×(ω×r)) with ω = w ŷ,
 *    ω×u̇ = w(ż, 0, −ẋ), ω×(ω×u) = −w²(x, 0, z), reads
 *        m ẍ + 2m w ż + (2k − m w²) x = m w² r_x
 *        m z̈ − 2m w ẋ + (k_z − m w²) z = −m a_z + m w² r_z
 *        m ÿ + 2k y = 0
 *    so the static offsets are x = m w² r_x/(2k − m w²) and
 *    z = m (w² r_z − a_z)/(k_z − m w²), and for x, z ∝ e^{iνt}
 *        (k_x' − m ν²)(k_z' − m ν²) − 4 m² w² ν² = 0,
 *    k_x' = 2k − m w², k_z' = k_z − m w²: a quadratic in ν², whose two
 *    roots (the Coriolis-coupled pair) and √(2k/m) must be modes.  And a
 *    frame pitched by φ about x (a pull-up's ∫ω) sees gravity −g ŷ turned
 *    to (0, −g cos φ, g sin φ): the axial load m g sin φ (the change from
 *    level flight) on the body's axial DOF.
 * 7. Energy: an undamped spinning rotor under a pure translational
 *    acceleration a_b(t) (a load −M u_a s(t), no frame rotation): average-
 *    acceleration Newmark keeps ½vᵀMv + ½qᵀKq − Σ Δqᵀ(f_n + f_n+1)/2
 *    constant to rounding (the gyroscopic power vᵀGv is zero).
 */
#include "runtime/integ.h"
#include "runtime/laws/maneuver.h"
#include "runtime/tsys.h"
#include "tests/support/testlib.h"

#include <stdlib.h>
#include <string.h>

static const double m = 10, Id = 0.5, Ip = 0.2, k = 1e6, a = 0.2;

/* The rigid rotor at spin W (rad/s) with `extra` appended (maneuvers, damping). */
static ir_model *rigid(double W, const char *bearing_c, const char *extra)
{
    char text[2048];
    snprintf(text, sizeof text,
             "rigid R { speed %.17g rad/s; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
             "  station A at 0 mm; station B at 400 mm; }\n"
             "bearing BA at R.A { k 1e6 N/m; %s }\n"
             "bearing BB at R.B { k 1e6 N/m; %s }\n%s",
             W, bearing_c, bearing_c, extra);
    ir_model *ir = test_compile(text);
    if (!ir) exit(2);
    return ir;
}

/* The static state of ir under the maneuver of its first analysis. */
static void static_state(const ir_model *ir, double *q)
{
    ts_system s;
    char err[256];
    const ir_maneuver *mv = ir->nanalyses ? ir_maneuver_of(ir, &ir->analyses[0]) : NULL;
    if (ts_build_maneuver(ir, mv, &s, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    CHECK(integ_static_start(&s, q) == 0);
    ts_free(&s);
}

static void steady_turn(void)
{
    const double R = 500, w = 0.2, kt = 2 * k * a * a;
    const char *turn = "maneuver T { turn { radius 500 m; rate 0.2 rad/s; axis y; } }\n"
                       "analysis transient { duration 1 ms; step 1 ms; maneuver T; }\n";
    static const double spins[] = {0, 300, 600, -450};
    for (int i = 0; i < 4; i++) {
        double W = spins[i], q[4];
        ir_model *ir = rigid(W, "", turn);
        static_state(ir, q);
        const int *d = ir->nodes[0].dof;
        CHECK_CLOSE(q[d[IR_UX]], -m * R * w * w / (2 * k - m * w * w), 1e-12);
        CHECK_NEAR(q[d[IR_UY]], 0.0, 1e-18);
        CHECK_NEAR(q[d[IR_RY]], 0.0, 1e-18);
        double tilt = -Ip * W * w / (kt - (Ip - Id) * w * w);
        if (W == 0)
            CHECK_NEAR(q[d[IR_RX]], 0.0, 1e-18);
        else
            CHECK_CLOSE(q[d[IR_RX]], tilt, 1e-12);
        ir_free(ir);
    }
}

static int near_any(double f, const double *want, int n, double tol)
{
    for (int i = 0; i < n; i++)
        if (fabs(f - want[i]) <= tol * want[i]) return 1;
    return 0;
}

static void rolling_frame(void)
{
    const double wr = 40, kt = 2 * k * a * a, wn = sqrt(2 * k / m);
    static const double spins[] = {0, 500};
    for (int i = 0; i < 2; i++) {
        double W = spins[i], Wi = W + wr;
        ir_model *ir = rigid(W, "",
                             "maneuver RL { roll { rate 40 rad/s; } }\n"
                             "analysis modes { modes 4; maneuver RL; }\n");
        double root = sqrt(Ip * Ip * Wi * Wi + 4 * Id * kt);
        double mu1 = (Ip * Wi + root) / (2 * Id), mu2 = (Ip * Wi - root) / (2 * Id);
        double want[4] = {wn - wr, wn + wr, fabs(mu1 - wr), fabs(mu2 - wr)};
        asm_system sys;
        CHECK(asm_build(ir, &sys) == 0);
        char err[256];
        CHECK(asm_set_maneuver(&sys, ir, ir_maneuver_of(ir, &ir->analyses[0]), err, sizeof err) ==
              0);
        double speeds[1] = {W};
        modal_result mr;
        CHECK(modal_solve(ir, &sys, speeds, 1, 4, &mr, err, sizeof err) == 0);
        CHECK(mr.nmodes == 4);
        int found = 0;
        for (int j = 0; j < mr.nmodes; j++) {
            int ok = near_any(mr.modes[j].freq, want, 4, 1e-9);
            if (!ok) fprintf(stderr, "roll, spin %g: mode at %.12g rad/s\n", W, mr.modes[j].freq);
            found += ok;
        }
        CHECK(found == 4);
        modal_free(&mr);
        /* without the maneuver, the ground's frequencies: the test can fail */
        asm_set_maneuver(&sys, ir, NULL, err, sizeof err);
        CHECK(modal_solve(ir, &sys, speeds, 1, 4, &mr, err, sizeof err) == 0);
        CHECK(!near_any(mr.modes[0].freq, want, 2, 1e-9));
        modal_free(&mr);
        asm_free(&sys);
        ir_free(ir);
    }
}

static const char *flexible =
    "material steel { density 7810 kg/m^3; E 211 GPa; G 81.2 GPa; }\n"
    "rotor R { speed 4000 rpm;\n"
    "  shaft steel { section 600 mm od 40 mm elements 4; section 600 mm od 50 mm elements 4; }\n"
    "  disk D1 at 400 mm { od 250 mm; id 40 mm; width 40 mm; material steel; }\n"
    "  disk D2 at 900 mm { mass 12 kg; Id 0.08 kg*m^2; Ip 0.15 kg*m^2; } }\n"
    "bearing B1 at R:0 mm { k 2e7 N/m; }\n"
    "bearing B2 at R:1200 mm { k 3e7 N/m; pedestal { mass 25 kg; k 5e7 N/m; } }\n";

static void overload_is_gravity(void)
{
    char text[2048];
    snprintf(text, sizeof text, "%sgravity 10 gn direction -y;\n", flexible);
    ir_model *g = test_compile(text);
    snprintf(text, sizeof text,
             "%smaneuver O { overload 10 gn direction -y; }\n"
             "analysis transient { duration 1 ms; step 1 ms; maneuver O; }\n",
             flexible);
    ir_model *o = test_compile(text);
    if (!g || !o) exit(2);
    int n = g->ndof;
    CHECK(n == o->ndof);
    double *qg = calloc((size_t)n, sizeof *qg), *qo = calloc((size_t)n, sizeof *qo);
    static_state(g, qg);
    static_state(o, qo);
    double big = 0, diff = 0;
    for (int i = 0; i < n; i++)
        big = fmax(big, fabs(qg[i])), diff = fmax(diff, fabs(qg[i] - qo[i]));
    CHECK(big > 1e-5); /* it sags */
    CHECK(diff <= 1e-12 * big);
    free(qg), free(qo);
    ir_free(g), ir_free(o);
}

/* Integrate ir's first analysis's maneuver from the static state to T with
   method `method` and step h; q at T into q. */
static void integrate(const ir_model *ir, ir_method method, double h, double T, double *q)
{
    ts_system s;
    char err[512];
    if (ts_build_maneuver(ir, ir_maneuver_of(ir, &ir->analyses[0]), &s, err, sizeof err)) exit(2);
    double *q0 = calloc((size_t)s.n + 1, sizeof *q0);
    integ_static_start(&s, q0);
    integ_settings st = {.method = method, .h = h, .beta = 0.25, .gamma = 0.5};
    integ g;
    if (integ_init(&g, &s, &st, q0, NULL, 0.0, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    long steps = lround(T / h);
    for (long i = 0; i < steps; i++)
        if (integ_step(&g, T, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            exit(2);
        }
    integ_sample(&g, integ_time(&g));
    memcpy(q, g.qs, (size_t)s.n * sizeof *q);
    integ_free(&g);
    free(q0);
    ts_free(&s);
}

static void ramp_in_and_out(void)
{
    const char *damping = "c 2000 N*s/m;";
    ir_model *lvl = rigid(300, damping, "gravity 1 gn direction -y;\n");
    ir_model *ir = rigid(300, damping,
                         "gravity 1 gn direction -y;\n"
                         "maneuver T { turn { radius 200 m; rate 0.5 rad/s; }\n"
                         "  profile { point 0 s, 0; point 50 ms, 1; point 100 ms, 1;"
                         " point 150 ms, 0; } }\n"
                         "analysis transient { duration 1 ms; step 1 ms; maneuver T; }\n");
    double ql[4], qh[4], qe[4];
    static_state(lvl, ql);
    integrate(ir, IR_NEWMARK, 1e-4, 0.1, qh); /* holding the turn: near its offset */
    integrate(ir, IR_NEWMARK, 1e-4, 0.5, qe); /* long after leaving it */
    const int *d = ir->nodes[0].dof;
    double turn = -m * 200 * 0.25 / (2 * k - m * 0.25);
    CHECK(fabs(qh[d[IR_UX]] - turn) < 0.05 * fabs(turn));
    double excursion = 0, back = 0;
    for (int i = 0; i < 4; i++) {
        excursion = fmax(excursion, fabs(qh[i] - ql[i]));
        back = fmax(back, fabs(qe[i] - ql[i]));
    }
    CHECK(excursion > 1e-5);
    CHECK(back <= 1e-9 * excursion);
    ir_free(lvl), ir_free(ir);
}

static const char *general = "gravity 1 gn direction -y;\n"
                             "maneuver G { acceleration 5 m/s^2, -3 m/s^2, 0 m/s^2;\n"
                             "  angular_velocity 3 rad/s, -2 rad/s, 25 rad/s; at 1 m, 2 m, 0.5 m;\n"
                             "  profile { point 0 s, 0; point 20 ms, 1; point 30 ms, 0.4; } }\n"
                             "analysis transient { duration 1 ms; step 1 ms; maneuver G; }\n";

/* Newmark and RK4 on ir's maneuver: orders 2 and 4 towards RK4 at h/32. */
static void convergence_of(ir_model *ir, const char *what)
{
    const double T = 0.04, h0 = 4e-4;
    enum { MAXN = 6 };
    double ref[MAXN], qn[3][MAXN], qr[3][MAXN];
    int nq = ir->ndof;
    if (nq > MAXN) exit(2);
    integrate(ir, IR_RK4, h0 / 32, T, ref);
    double en[3], er[3];
    for (int j = 0; j < 3; j++) {
        double h = h0 / (1 << j);
        integrate(ir, IR_NEWMARK, h, T, qn[j]);
        integrate(ir, IR_RK4, h, T, qr[j]);
        en[j] = er[j] = 0;
        for (int i = 0; i < nq; i++) {
            en[j] = fmax(en[j], fabs(qn[j][i] - ref[i]));
            er[j] = fmax(er[j], fabs(qr[j][i] - ref[i]));
        }
    }
    double scale = 0;
    for (int i = 0; i < nq; i++) scale = fmax(scale, fabs(ref[i]));
    printf("maneuver convergence, %s: |q| %.3e; Newmark errors %.3e %.3e %.3e; RK4 %.3e %.3e "
           "%.3e\n",
           what, scale, en[0], en[1], en[2], er[0], er[1], er[2]);
    for (int j = 0; j < 2; j++) {
        double pn = log2(en[j] / en[j + 1]), pr = log2(er[j] / er[j + 1]);
        CHECK(pn > 1.9 && pn < 2.1);
        CHECK(pr > 3.8 && pr < 4.3);
    }
    CHECK(er[2] < 1e-6 * scale);
    ir_free(ir);
}

static void convergence(void)
{
    convergence_of(rigid(400, "c 300 N*s/m;", general), "lateral");
}

static void profile_kernel(void)
{
    const double t[3] = {1, 2, 4}, s[3] = {0, 2, 1};
    double sc, sd, in;
    maneuver_profile(3, t, s, 0.5, 1, &sc, &sd, &in);
    CHECK(sc == 0 && sd == 0 && in == 0);
    maneuver_profile(3, t, s, 1.5, 1, &sc, &sd, &in);
    CHECK_CLOSE(sc, 1.0, 1e-15);
    CHECK_CLOSE(sd, 2.0, 1e-15);
    CHECK_CLOSE(in, 0.25, 1e-15); /* ∫₁^1.5 2(τ − 1) dτ */
    maneuver_profile(3, t, s, 2, -1, &sc, &sd, &in);
    CHECK(sc == 2 && sd == 2);
    maneuver_profile(3, t, s, 2, 1, &sc, &sd, &in);
    CHECK(sc == 2 && sd == -0.5);
    maneuver_profile(3, t, s, 5, 1, &sc, &sd, &in);
    CHECK(sc == 1 && sd == 0);
    CHECK_CLOSE(in, 1.0 + 3.0 + 1.0, 1e-15); /* 1 + (2 + 1)/2·2 + 1 */
    maneuver_profile(0, NULL, NULL, 3, 1, &sc, &sd, &in);
    CHECK(sc == 1 && sd == 0 && in == 3);
}

static double energy(const ts_system *s, const double *q, const double *v, double *tmp)
{
    double e = 0;
    band_matvec(s->M, 0.5, v, 0.0, tmp);
    for (int i = 0; i < s->n; i++) e += v[i] * tmp[i];
    band_matvec(s->K, 0.5, q, 0.0, tmp);
    for (int i = 0; i < s->n; i++) e += q[i] * tmp[i];
    return e;
}

static void energy_balance(void)
{
    ir_model *ir =
        rigid(500, "",
              "maneuver A { acceleration 30 m/s^2, -20 m/s^2, 0 m/s^2; at 0 m, 0 m, 1 m;\n"
              "  profile { point 0 s, 0; point 10 ms, 1; point 25 ms, -0.5; } }\n"
              "analysis transient { duration 1 ms; step 1 ms; maneuver A; }\n");
    ts_system s;
    char err[256];
    if (ts_build_maneuver(ir, ir_maneuver_of(ir, &ir->analyses[0]), &s, err, sizeof err)) exit(2);
    int n = s.n;
    double q0[4] = {0}, qp[4], f0[4], f1[4], tmp[4], w[2], al[2], th[2];
    integ_settings st = {.method = IR_NEWMARK, .h = 1e-4, .beta = 0.25, .gamma = 0.5};
    integ g;
    if (integ_init(&g, &s, &st, q0, NULL, 0.0, err, sizeof err)) exit(2);
    ts_speeds_at(&s, 0.0, 1, w, al, th);
    ts_external(&s, 0.0, w, al, th, f0);
    double e0 = energy(&s, g.nm.q, g.nm.v, tmp), work = 0, emax = 0;
    for (int step = 0; step < 400; step++) {
        memcpy(qp, g.nm.q, sizeof qp);
        if (integ_step(&g, 1.0, err, sizeof err)) exit(2);
        double t = integ_time(&g);
        ts_speeds_at(&s, t, -1, w, al, th);
        ts_external(&s, t, w, al, th, f1);
        for (int i = 0; i < n; i++) work += (g.nm.q[i] - qp[i]) * 0.5 * (f0[i] + f1[i]);
        memcpy(f0, f1, sizeof f0);
        emax = fmax(emax, energy(&s, g.nm.q, g.nm.v, tmp));
    }
    double e1 = energy(&s, g.nm.q, g.nm.v, tmp);
    CHECK(emax > 1e-6);
    CHECK(fabs(e1 - e0 - work) <= 1e-12 * emax);
    integ_free(&g);
    ts_free(&s);
    ir_free(ir);
}

static void casing_offsets(void)
{
    const double R = 100, w = 0.9, acc = w * w * R;
    ir_model *ir =
        test_compile("rigid JR { speed 2900 rpm; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
                     "  station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
                     "rigid CASE { speed 0 rpm; mass 20 kg; Id 0.1 kg*m^2; Ip 0.15 kg*m^2;\n"
                     "  station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
                     "bearing BA at JR.A { k 5e5 N/m; } bearing BB at JR.B { k 5e5 N/m; }\n"
                     "bearing MA at CASE.A { k 2e6 N/m; } bearing MB at CASE.B { k 2e6 N/m; }\n"
                     "rub R1 at JR.C { clearance 0.1 mm; stiffness 1e7 N/m; casing CASE.C; }\n"
                     "maneuver T { turn { radius 100 m; rate 0.9 rad/s; axis y; } }\n"
                     "analysis transient { duration 1 ms; step 1 ms; maneuver T; }\n");
    if (!ir) exit(2);
    double q[8];
    static_state(ir, q);
    double xr = q[ir->nodes[ir->rotors[0].first_node].dof[IR_UX]];
    double xc = q[ir->nodes[ir->rotors[1].first_node].dof[IR_UX]];
    CHECK_CLOSE(xr, -10 * acc / (1e6 - 10 * w * w), 1e-12);
    CHECK_CLOSE(xc, -20 * acc / (4e6 - 20 * w * w), 1e-12);
    CHECK(fabs(xr - xc) > 1e-4); /* beyond the clearance: contact on the outer side */
    ir_free(ir);
}

/* The torsion model at a spin (printf format: the speed, then the rest). */
static const char *torsion_fmt =
    "dofs lateral + torsion;\n"
    "rigid R { speed %s; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
    "  station A at 0 mm; station B at 400 mm; }\n"
    "bearing BA at R.A { k 1e6 N/m; } bearing BB at R.B { k 1e6 N/m; }\n"
    "drive DR at R.A { stiffness 2e4 N*m/rad; }\n%s";

static void torsion_turn(void)
{
    const double w = 3, kt = 2 * k * a * a, Kd = 2e4, kp = kt - (Ip - Id) * w * w;
    char text[2048];
    snprintf(text, sizeof text, torsion_fmt, "0 rpm",
             "maneuver T { turn { radius 500 m; rate 3 rad/s; axis y; } }\n"
             "analysis modes { modes 6; maneuver T; }\n");
    ir_model *ir = test_compile(text);
    if (!ir) exit(2);
    /* Id Ip ν⁴ − (Id K_d + Ip k' + Ip² w²) ν² + k' K_d = 0 */
    double A = Id * Ip, B = -(Id * Kd + Ip * kp + Ip * Ip * w * w), C = kp * Kd;
    double disc = sqrt(B * B - 4 * A * C);
    double want[5] = {sqrt((-B + disc) / (2 * A)), sqrt((-B - disc) / (2 * A)),
                      sqrt((2 * k - m * w * w) / m), sqrt(2 * k / m), sqrt(kt / Id)};
    asm_system sys;
    char err[256];
    CHECK(asm_build(ir, &sys) == 0);
    CHECK(asm_set_maneuver(&sys, ir, ir_maneuver_of(ir, &ir->analyses[0]), err, sizeof err) == 0);
    double speeds[1] = {0};
    modal_result mr;
    CHECK(modal_solve(ir, &sys, speeds, 1, 6, &mr, err, sizeof err) == 0);
    CHECK(mr.nmodes == 5);
    int found = 0;
    for (int j = 0; j < mr.nmodes; j++) {
        int ok = near_any(mr.modes[j].freq, want, 5, 1e-9);
        if (!ok) fprintf(stderr, "torsion turn: mode at %.12g rad/s\n", mr.modes[j].freq);
        found += ok;
    }
    CHECK(found == 5);
    modal_free(&mr);
    asm_free(&sys);
    ir_free(ir);

    snprintf(text, sizeof text, torsion_fmt, "0 rpm",
             "maneuver RL { roll { rate 10 rad/s; } profile { point 0 s, 0; point 2 s, 1; } }\n"
             "analysis transient { duration 1 ms; step 1 ms; maneuver RL; }\n");
    ir = test_compile(text);
    if (!ir) exit(2);
    double q[5];
    static_state(ir, q);
    CHECK_CLOSE(q[ir->nodes[0].dof[IR_RZ]], -Ip * 0.5 * 10 / Kd, 1e-12);
    ir_free(ir);

    /* every term at once, spinning, with the twist: the integrators agree */
    snprintf(text, sizeof text, torsion_fmt, "4000 rpm", general);
    ir = test_compile(text);
    if (!ir) exit(2);
    convergence_of(ir, "with torsion");
}

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* I_B v with I_B = I + [φ×]I − I[φ×]: (I v) + φ × (I v) − I (φ × v). */
static void turned_inertia(const double p[3], const double v[3], double out[3])
{
    double Iv[3] = {Id * v[0], Id * v[1], Ip * v[2]}, a[3], pv[3];
    cross3(p, Iv, a);
    cross3(p, v, pv);
    double Ipv[3] = {Id * pv[0], Id * pv[1], Ip * pv[2]};
    for (int i = 0; i < 3; i++) out[i] = Iv[i] + a[i] - Ipv[i];
}

/* The torque on the body at φ, φ̇ (φ̈ = 0) in a frame at w, ẇ, spin W. */
static void euler_torque(const double w[3], const double dw[3], double W, const double p[3],
                         const double pd[3], double M[3])
{
    const double z[3] = {0, 0, 1};
    double pz[3], pdz[3], wt[3], dwt[3], H[3], dH1[3], dH2[3], a[3];
    cross3(p, z, pz);
    cross3(pd, z, pdz);
    for (int i = 0; i < 3; i++) {
        wt[i] = w[i] + pd[i] + W * (z[i] + pz[i]);
        dwt[i] = dw[i] + W * pdz[i];
    }
    turned_inertia(p, wt, H);
    /* Ḣ = ([φ̇×]I − I[φ̇×]) ω_t + I_B ω̇_t */
    double Iw[3] = {Id * wt[0], Id * wt[1], Ip * wt[2]}, pw[3], b[3];
    cross3(pd, Iw, a);
    cross3(pd, wt, pw);
    for (int i = 0; i < 3; i++) b[i] = (i < 2 ? Id : Ip) * pw[i];
    for (int i = 0; i < 3; i++) dH1[i] = a[i] - b[i];
    turned_inertia(p, dwt, dH2);
    cross3(w, H, a);
    for (int i = 0; i < 3; i++) M[i] = dH1[i] + dH2[i] + a[i];
}

static void body_kernel(void)
{
    const double w0[3] = {3, -2, 25}, sc = 0.7, sd = 1.3, W = 300, e = 1e-6;
    double w[3], dw[3], zero[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++) w[i] = sc * w0[i], dw[i] = sd * w0[i];
    double D[36] = {0}, K1[36] = {0}, K2[36] = {0}, K3[36] = {0};
    double fa[6] = {0}, fd[6] = {0}, fc[6] = {0}, fg[6] = {0}, r[3] = {0, 0, 0};
    maneuver_body_blocks(m, Id, Ip, w0, D, K1, K2, K3);
    maneuver_body_loads(m, Id, Ip, Ip, zero, w0, r, fa, fd, fc, fg);
    double M0[3];
    euler_torque(w, dw, W, zero, zero, M0);
    for (int i = 0; i < 3; i++) /* rows θx, θy, θz: body coordinates 2, 3, 4 */
        CHECK_NEAR(M0[i], -(sd * fd[2 + i] + sc * sc * fc[2 + i] + sc * W * fg[2 + i]), 1e-9);
    for (int j = 0; j < 3; j++) {
        double up[3] = {0, 0, 0}, um[3] = {0, 0, 0}, Mp[3], Mm[3], Dp[3], Dm[3];
        up[j] = e, um[j] = -e;
        euler_torque(w, dw, W, up, zero, Mp);
        euler_torque(w, dw, W, um, zero, Mm);
        euler_torque(w, dw, W, zero, up, Dp);
        euler_torque(w, dw, W, zero, um, Dm);
        for (int i = 0; i < 3; i++) {
            int at = (2 + i) * MAN_NC + (2 + j);
            double G = (i == 0 && j == 1) ? Ip : (i == 1 && j == 0) ? -Ip : 0; /* disk.h */
            double kw = sd * K1[at] + sc * sc * K2[at] + sc * W * K3[at];
            CHECK_NEAR((Mp[i] - Mm[i]) / (2 * e), kw, 1e-6 * (1 + fabs(kw)));
            CHECK_NEAR((Dp[i] - Dm[i]) / (2 * e), sc * D[at] + W * G, 1e-6 * (1 + W * Ip));
        }
    }
}

static const char *axial_fmt =
    "dofs all;\n"
    "rigid R { speed %s; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
    "  station A at 0 mm; station B at 400 mm; }\n"
    "bearing BA at R.A { k 1e6 N/m; kzz 5e5 N/m; } bearing BB at R.B { k 1e6 N/m; }\n"
    "drive DR at R.A { stiffness 2e4 N*m/rad; }\n%s";

static void axial_dofs(void)
{
    const double w = 20, kz = 5e5, az = 30, rx = 0.5, rz = 1.0 + 0.2, g = 9.80665;
    const char *yaw = "maneuver Y { acceleration 0 m/s^2, 0 m/s^2, 30 m/s^2;\n"
                      "  angular_velocity 0 rad/s, 20 rad/s, 0 rad/s; at 0.5 m, 0 m, 1 m; }\n"
                      "analysis modes { modes 6; maneuver Y; }\n";
    char text[2048];
    static const double spins[] = {0, 400};
    for (int i = 0; i < 2; i++) {
        char sp[64];
        snprintf(sp, sizeof sp, "%g rad/s", spins[i]);
        snprintf(text, sizeof text, axial_fmt, sp, yaw);
        ir_model *ir = test_compile(text);
        if (!ir) exit(2);
        CHECK(ir->ndof == 6);
        CHECK(fabs(ir->nodes[0].z - 0.2) < 1e-15); /* the body's node at its centre */
        double q[6];
        static_state(ir, q);
        const int *d = ir->nodes[0].dof;
        CHECK_CLOSE(q[d[IR_UX]], m * w * w * rx / (2 * k - m * w * w), 1e-12);
        CHECK_CLOSE(q[d[IR_UZ]], m * (w * w * rz - az) / (kz - m * w * w), 1e-12);
        CHECK_NEAR(q[d[IR_UY]], 0.0, 1e-18);
        ir_free(ir);
    }
    snprintf(text, sizeof text, axial_fmt, "0 rpm", yaw);
    ir_model *ir = test_compile(text);
    if (!ir) exit(2);
    double kx = 2 * k - m * w * w, kzp = kz - m * w * w;
    double B = -(m * kx + m * kzp + 4 * m * m * w * w), disc = sqrt(B * B - 4 * m * m * kx * kzp);
    double want[3] = {sqrt((-B + disc) / (2 * m * m)), sqrt((-B - disc) / (2 * m * m)),
                      sqrt(2 * k / m)};
    asm_system sys;
    char err[256];
    CHECK(asm_build(ir, &sys) == 0);
    CHECK(asm_set_maneuver(&sys, ir, ir_maneuver_of(ir, &ir->analyses[0]), err, sizeof err) == 0);
    double speeds[1] = {0};
    modal_result mr;
    CHECK(modal_solve(ir, &sys, speeds, 1, 6, &mr, err, sizeof err) == 0);
    int found[3] = {0, 0, 0};
    for (int j = 0; j < mr.nmodes; j++)
        for (int i = 0; i < 3; i++) found[i] += fabs(mr.modes[j].freq - want[i]) <= 1e-9 * want[i];
    printf("axial yaw: coupled pair %.12g, %.12g rad/s (uncoupled %.12g, %.12g)\n", want[0],
           want[1], sqrt(kx / m), sqrt(kzp / m));
    for (int i = 0; i < 3; i++) CHECK(found[i] == 1);
    CHECK(fabs(want[1] - sqrt(kzp / m)) > 1e-4 * want[1]); /* the coupling is seen */
    modal_free(&mr);
    asm_free(&sys);
    ir_free(ir);

    /* a pitch about x: gravity turns into the axial direction */
    snprintf(text, sizeof text, axial_fmt, "0 rpm",
             "gravity 1 gn direction -y;\n"
             "maneuver P { angular_velocity 0.5 rad/s, 0 rad/s, 0 rad/s; }\n"
             "analysis transient { duration 1 ms; step 1 ms; maneuver P; }\n");
    ir = test_compile(text);
    if (!ir) exit(2);
    ts_system ts;
    CHECK(ts_build_maneuver(ir, ir_maneuver_of(ir, &ir->analyses[0]), &ts, err, sizeof err) == 0);
    double f[6] = {0}, f0[6] = {0}, spin[1] = {0}, T = 1.3, phi = 0.5 * T;
    mv_loads(ts.man, 1.0, 0.0, T, spin, f);
    mv_loads(ts.man, 1.0, 0.0, 0.0, spin, f0);
    const int *d = ir->nodes[0].dof;
    CHECK_CLOSE(f[d[IR_UZ]] - f0[d[IR_UZ]], m * g * sin(phi), 1e-12);
    CHECK_CLOSE(f[d[IR_UY]] - f0[d[IR_UY]], -m * g * (cos(phi) - 1), 1e-12);
    ts_free(&ts);
    ir_free(ir);
    /* every term at once, spinning, with the axial DOF: the integrators agree */
    snprintf(text, sizeof text, axial_fmt, "4000 rpm", general);
    ir = test_compile(text);
    if (!ir) exit(2);
    convergence_of(ir, "with axial DOFs");
}

int main(void)
{
    profile_kernel();
    steady_turn();
    rolling_frame();
    overload_is_gravity();
    ramp_in_and_out();
    convergence();
    energy_balance();
    casing_offsets();
    torsion_turn();
    body_kernel();
    axial_dofs();
    return test_report("validation_maneuver");
}
