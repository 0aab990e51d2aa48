/*
 * test_events.c — event timelines (`events { at T { ... } }`) against
 * independent values.
 *
 * 1. A sudden unbalance step on a linear Jeffcott rotor.  A rigid rotor of
 *    m = 10 kg between two isotropic bearings (k_b = 5e5 N/m, c_b = 100
 *    N·s/m) at ±100 mm from its centre of mass: the unbalance acts at the
 *    centre, so the tilt is not excited and the centre C obeys, with
 *    z = x + i y, k = 2 k_b, c = 2 c_b,
 *
 *        m z̈ + c ż + k z = U(t) Ω² e^{i Ω t},
 *
 *    U(t) = U₀ = 200 g·mm · e^{i 0} before t_s and U₁ = 1000 g·mm · e^{i 60°}
 *    after (the force of excite_forces at constant speed Ω = 1500 rpm).
 *    The equation is linear, so the response from rest is the superposition
 *    of (a) the response to U₀ from rest at t = 0, for all t (the old
 *    steady state and its start-up), and (b) the response to the step
 *    (U₁ − U₀) Ω² e^{iΩt} from rest at t_s: each is "free plus forced",
 *
 *        z(t) = Z e^{iΩt} + A e^{λ₊ s} + B e^{λ₋ s},   s = t − τ,
 *        Z = F / (k − mΩ² + i c Ω),   λ± = −σ ± i ω_d,
 *        σ = c / 2m,   ω_d = sqrt(k/m − σ²),
 *
 *    with A + B = −Z e^{iΩτ} and λ₊A + λ₋B = −iΩ Z e^{iΩτ} (rest at τ).
 *    Newmark's average acceleration errs in phase by about (ωh)²/12 per
 *    radian: at ω_n = 316 rad/s and h = 5 µs that is 2.1e-7 per radian,
 *    2e-5 over the 95 radians of 0.3 s.  The test requires that bound,
 *    2e-5 of the largest amplitude (measured: 1.3e-6).
 * 2. The step lands at its exact time: t_s = 0.1000025 s is half a step off
 *    the grid and between two output samples (every 10 steps).  The split
 *    step is counted (split_steps = 1); and the same superposition with the
 *    step moved to the nearest grid time differs from the exact one by more
 *    than five times the tolerance (measured: 3.0e-4), so landing on the
 *    grid instead would fail check 1.  And the error keeps Newmark's order
 *    2 across the split step: halving the step (10 → 5 µs, the event off
 *    both grids) divides it by 4 (measured order 2.00).
 * 3. A bearing stiffness step refactorises and follows the new system: at
 *    t_b both bearings go from 5e5 to 2e5 N/m (k = 1e6 → 4e5).  After t_b
 *    the motion is the forced response of the new system plus the free
 *    vibration that takes it from the state at t_b (continuous z, ż; the
 *    old solution of check 1 gives it):
 *        z = Z' e^{iΩt} + A' e^{λ'₊ s} + B' e^{λ'₋ s},
 *        A' + B' = z(t_b) − Z' e^{iΩt_b},  λ'₊A' + λ'₋B' = ż(t_b) − iΩZ' e^{iΩt_b}.
 *    On the grid (t_b = 0.1 s) the Newmark matrix is factorised once more
 *    (2 in all); between two steps (0.1000025 s) for each part of the split
 *    step and again after (4).  A clearance ramp (check 4) factorises nothing.
 * 4. A conditional event fires when it should: the rotor of check 1 runs in
 *    a ring of 40 µm clearance whose contact is negligible (1e-3 N/m, no
 *    friction), and `when R1.penetration above 0 m` puts the unbalance back
 *    to 200 g·mm at 0°.  The orbit |z(t)| of check 1's exact solution first
 *    reaches 40 µm at t_c (found by bisection); the trigger fires at the end
 *    of the step in which that happens, t_c ≤ t_f < t_c + h, and after it the
 *    motion is the superposition of check 1 and a third step, (U₀ − U₁) Ω²
 *    e^{iΩt} from rest at t_f (t_f on the grid: no split).
 * 5. A clearance ramp that never reaches contact changes nothing: the rub's
 *    clearance goes from 1 mm to 0.2 mm over 0.1 s (and back up) while the
 *    orbit stays below 50 µm (about 12 µm: the start-up's beat); the rows equal those without
 * events, bit for bit (a parameter of a law out of contact enters no arithmetic, and a ramp does
 * not split steps).
 * 6. A re-armed trigger fires as often as the hand count of its crossings says.  The rotor of
 *    check 1 from rest with U₀ alone: its orbit |z| = |Z e^{iΩt} + A e^{λ₊t} + B e^{λ₋t}| beats
 *    (the forward and backward free whirls against the forced one), decaying as e^{−σt}.  Its
 *    extrema from this closed form, sampled at the step ends t_k = k·20 µs: above 8 µm the peaks
 *    8.87, 11.91, 8.04, 10.15, 8.96, 8.16 µm at 0.010, 0.020, 0.030, 0.060, 0.099, 0.139 s; the
 *    troughs between them 8.18, 7.76, 2.16, 3.61, 4.58 µm (0.013, 0.027, 0.040, 0.080, 0.119 s),
 *    none below 5.2 µm after.  In a ring of 3 µm whose contact is negligible (1e-3 N/m: the
 *    penetration is |z| − 3 µm), `when R1.penetration above 5 um rearm 1 um` fires when |z|
 *    exceeds 8 µm and re-arms once it is below 4 µm: 3 times (0.010, 0.060, 0.099 s; the trough
 *    of 4.58 µm does not re-arm it); `rearm 5 um` (no hysteresis) re-arms below 8 µm: 5 times
 *    (0.010, 0.030, 0.060, 0.099, 0.139 s); without `rearm`, once.  The test also counts by the
 *    same rule over the exact |z(t_k)| and over Newmark's rows, and shows the count decided: the
 *    same with both thresholds moved by twice the integration's largest error.
 * 7. A bearing-stiffness ramp is not factorised at every step: both bearings (here with c_b =
 *    1000 N·s/m, σ = c/2m = 100 s⁻¹) soften from 5e5 to 2e5 N/m over 0.1 s from t = 0.05 s.
 *    K moves by at most 6e5 N/m against A's diagonal of about 4m/h² = 1e11: the drift
 *    contraction 6e-6 stays below the core's 1e-4, so the step iterates on ΔK q on the first
 *    factorisation (1 in all; 5000 before this change) instead.  After the ramp the motion is the
 *    new system's forced response plus a free vibration decaying as e^{−σ(t − 0.15)}; from
 *    0.27 s on (e^{−12} = 6e-6 of it left) the orbit is Z' e^{iΩt}, Z' = F/(k' − mΩ² + icΩ),
 *    k' = 4e5, to 2e-5 of |Z'| (Newmark's phase error over 0.3 s, check 1, plus that residue).
 * 8. Disabling a linear spring is a stiffness step: the bearings of check 1 at 4e5 N/m each and a
 *    spring `bearing BC at JR.C { k 2e5 N/m; }` (k = 1e6 in all, check 1's system) until
 *    `disable BC;` at 0.1000025 s, half a step off the grid; after it k' = 8e5 and the motion is
 *    check 3's superposition (the new forced response plus the free vibration from the state
 *    then), to 2e-5 of the peak; the split step's parts and the steps after are factorised (4).
 * 9. A disabled nonlinear element has no force: a stiff ring (5 µm, 1e7 N/m) that the orbit of
 *    check 1 (|Z| = 6.5 µm from rest, beating up to 13 µm) would hit is disabled half a step
 *    in, before the orbit reaches it, and enabled at 0.2000025 s.  Until then the orbit is the
 *    linear response of check 1 (U₀ alone) to 2e-5 of its peak and the ring's outputs are 0;
 *    after, it is in contact (a normal force).
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/transient.h"

#include <complex.h>
#include <stdlib.h>
#include <string.h>

#define JEFFCOTT                                                                                   \
    "rigid JR {\n"                                                                                 \
    "    speed 1500 rpm;\n"                                                                        \
    "    mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 mm;\n"                                   \
    "    unbalance 200 g*mm at 0 deg;\n"                                                           \
    "    station A at -100 mm; station B at 100 mm; station C at 0 mm;\n"                          \
    "}\n"                                                                                          \
    "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\n"                                             \
    "bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }\n"

enum { MAXROWS = 70000 };

typedef struct rows {
    int n, ncols;
    double *v; /* n × ncols */
} rows;

static int keep(void *ctx, const double *row, int ncols)
{
    rows *r = ctx;
    if (r->n >= MAXROWS) return 1;
    r->ncols = ncols;
    memcpy(r->v + (size_t)r->n * ncols, row, (size_t)ncols * sizeof *row);
    r->n++;
    return 0;
}

/* The model's first analysis, its rows into r; the summary into s. */
static int run(const char *text, rows *r, tr_summary *s)
{
    ir_model *ir = test_compile(text);
    if (!ir) return -1;
    r->n = 0;
    char err[512];
    int rc = tr_simulate(ir, &ir->analyses[0], 0, keep, r, s, err, sizeof err);
    if (rc) fprintf(stderr, "transient: %s\n", err);
    ir_free(ir);
    return rc;
}

/* The response at t to F e^{iΩt} from rest at tau (0 before it). */
static double complex respond(double complex F, double tau, double t)
{
    const double m = 10, k = 1e6, c = 200, W = 1500 * M_PI / 30;
    if (t < tau) return 0;
    double sg = c / (2 * m), wd = sqrt(k / m - sg * sg);
    double complex Z = F / (k - m * W * W + I * c * W), lp = -sg + I * wd, lm = -sg - I * wd;
    double complex d0 = -Z * cexp(I * W * tau), d1 = -I * W * Z * cexp(I * W * tau);
    double complex A = (d1 - lm * d0) / (lp - lm), B = d0 - A;
    double s = t - tau;
    return Z * cexp(I * W * t) + A * cexp(lp * s) + B * cexp(lm * s);
}

static double complex exact(double t, double ts)
{
    const double W = 1500 * M_PI / 30;
    double complex U0 = 200e-6, U1 = 1000e-6 * cexp(I * M_PI / 3);
    return respond(U0 * W * W, 0, t) + respond((U1 - U0) * W * W, ts, t);
}

/* The old motion at t_b, then the new system's response from that state. */
static double complex after_stiffness(double t, double tb, double k1)
{
    const double m = 10, c = 200, W = 1500 * M_PI / 30, h = 1e-7;
    double complex F = 200e-6 * W * W;
    double complex zb = respond(F, 0, tb),
                   vb = (respond(F, 0, tb + h) - respond(F, 0, tb - h)) / (2 * h);
    if (t <= tb) return respond(F, 0, t);
    double sg = c / (2 * m), wd = sqrt(k1 / m - sg * sg);
    double complex Z = F / (k1 - m * W * W + I * c * W), lp = -sg + I * wd, lm = -sg - I * wd;
    double complex d0 = zb - Z * cexp(I * W * tb), d1 = vb - I * W * Z * cexp(I * W * tb);
    double complex A = (d1 - lm * d0) / (lp - lm), B = d0 - A;
    return Z * cexp(I * W * t) + A * cexp(lp * (t - tb)) + B * cexp(lm * (t - tb));
}

static void stiffness_step(rows *r, const char *at, double tb, long factorisations)
{
    char text[2048];
    snprintf(text, sizeof text,
             "%sanalysis transient { duration 0.3 s; step 5 us; method newmark; record JR.C, BA; "
             "every 10; }\nevents { at %s s { set BA.k to 2e5 N/m; set BB.k to 2e5 N/m; } }\n",
             JEFFCOTT, at);
    tr_summary s;
    CHECK(run(text, r, &s) == 0);
    double peak = 0, err = 0, ferr = 0;
    for (int i = 0; i < r->n; i++) {
        const double *row = r->v + (size_t)i * r->ncols;
        double complex z = row[1] + I * row[2], want = after_stiffness(row[0], tb, 4e5);
        peak = fmax(peak, cabs(want));
        err = fmax(err, cabs(z - want));
        /* the bearing's force, −k_b (x, y) (+ damping), with k_b as set at the time */
        double kb = row[0] > tb ? 2e5 : 5e5;
        ferr = fmax(ferr, fabs(row[r->ncols - 2] - (-kb * row[1] - 100 * row[3])));
    }
    printf("stiffness step at %s s: peak %.6g m, error %.3g of it; %ld factorisations, %ld "
           "split steps; bearing force off by %.3g N\n",
           at, peak, err / peak, s.factorisations, s.split_steps, ferr);
    CHECK(err <= 2e-5 * peak);
    CHECK(s.factorisations == factorisations);
    CHECK(ferr <= 1e-9);
}

/* The unbalance step at step h (µs), recorded every `every` steps: its
   largest error over the peak. */
static double unbalance_error(rows *r, int h, int every, tr_summary *s, double *shifted_rel)
{
    const double ts = 0.1000025;
    char text[2048];
    snprintf(text, sizeof text,
             "%sanalysis transient { duration 0.3 s; step %d us; method newmark; record JR.C; "
             "every %d; }\nevents { at 0.1000025 s { set JR.unbalance to 1000 g*mm at 60 deg; } "
             "}\n",
             JEFFCOTT, h, every);
    CHECK(run(text, r, s) == 0);
    CHECK(r->n == 6001);
    double peak = 0, err = 0, shifted = 0;
    for (int i = 0; i < r->n; i++) {
        const double *row = r->v + (size_t)i * r->ncols;
        double complex z = row[1] + I * row[2], want = exact(row[0], ts);
        peak = fmax(peak, cabs(want));
        err = fmax(err, cabs(z - want));
        shifted = fmax(shifted, cabs(exact(row[0], 0.1) - want));
    }
    *shifted_rel = shifted / peak;
    return err / peak;
}

static void unbalance_step(rows *r)
{
    tr_summary s, s2;
    double shifted, shifted2;
    double e2 = unbalance_error(r, 10, 5, &s2, &shifted2),
           e = unbalance_error(r, 5, 10, &s, &shifted);
    printf("unbalance step: error %.3g of the peak (%.3g at twice the step: order %.2f); the "
           "step on the grid would be %.3g off; %ld events, %ld split steps\n",
           e, e2, log2(e2 / e), shifted, s.events, s.split_steps);
    CHECK(e <= 2e-5);
    CHECK(shifted > 1e-4);
    CHECK(fabs(log2(e2 / e) - 2) < 0.2); /* Newmark's order, kept across the split step */
    CHECK(s.events == 1 && s.split_steps == 1 && s2.split_steps == 1);
    CHECK(s.steps == 60000); /* the grid's steps; the split one counted once */
}

static void trigger_fires(rows *r)
{
    const double ts = 0.1000025, c = 40e-6, W = 1500 * M_PI / 30;
    const char *text = JEFFCOTT
        "rub R1 at JR.C { clearance 40 um; stiffness 1e-3 N/m; friction 0; radius 50 mm; }\n"
        "analysis transient { duration 0.3 s; step 5 us; method newmark; record JR.C; every 10; }\n"
        "events {\n  at 0.1000025 s { set JR.unbalance to 1000 g*mm at 60 deg; }\n"
        "  when R1.penetration above 0 m { set JR.unbalance to 200 g*mm at 0 deg; }\n}\n";
    tr_summary s;
    CHECK(run(text, r, &s) == 0);
    double lo = ts, hi = ts; /* the first time after the step the orbit reaches c */
    while (cabs(exact(hi, ts)) < c && hi < 0.3) lo = hi, hi += 1e-5;
    for (int i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        if (cabs(exact(mid, ts)) < c)
            lo = mid;
        else
            hi = mid;
    }
    double tf = s.trigger_t, peak = 0, err = 0;
    double complex back = (200e-6 - 1000e-6 * cexp(I * M_PI / 3)) * W * W;
    for (int i = 0; i < r->n; i++) {
        const double *row = r->v + (size_t)i * r->ncols;
        double complex want = exact(row[0], ts) + respond(back, tf, row[0]);
        peak = fmax(peak, cabs(want));
        err = fmax(err, cabs(row[1] + I * row[2] - want));
    }
    printf("trigger: the orbit reaches the clearance at %.9g s, the trigger fired at %.9g s "
           "(%ld fired); then the error is %.3g of the peak\n",
           hi, tf, s.triggers, err / peak);
    CHECK(s.triggers == 1 && s.events == 2 && s.split_steps == 1); /* the trigger's on the grid */
    CHECK(tf >= hi && tf < hi + 5e-6 + 1e-12);
    CHECK(err <= 2e-5 * peak);
}

static void ramp_out_of_contact(rows *a, rows *b)
{
    const char *base = JEFFCOTT "rub R1 at JR.C { clearance 1 mm; stiffness 1e7 N/m; friction "
                                "0.1; radius 50 mm; }\n"
                                "analysis transient { duration 0.3 s; step 20 us; method "
                                "newmark; record JR.C, R1; }\n";
    char text[2048];
    snprintf(text, sizeof text,
             "%sevents {\n at 0.0500031 s { ramp R1.clearance to 0.2 mm over 0.1 s; }\n"
             " at 0.2000017 s { ramp R1.clearance to 1 mm over 0.05 s; }\n}\n",
             base);
    tr_summary sa, sb;
    CHECK(run(base, a, &sa) == 0);
    CHECK(run(text, b, &sb) == 0);
    CHECK(a->n == b->n && a->n == 15001 && a->ncols == b->ncols);
    double orbit = 0;
    for (int i = 0; i < a->n; i++)
        orbit = fmax(orbit, hypot(a->v[(size_t)i * a->ncols + 1], a->v[(size_t)i * a->ncols + 2]));
    printf("clearance ramp: orbit at most %.3g um, rows %s\n", orbit * 1e6,
           memcmp(a->v, b->v, (size_t)a->n * a->ncols * sizeof *a->v) ? "differ" : "identical");
    CHECK(orbit < 50e-6);
    CHECK(memcmp(a->v, b->v, (size_t)a->n * a->ncols * sizeof *a->v) == 0);
    CHECK(sb.split_steps == 0 && sb.events == 0);
    CHECK(sb.factorisations == sa.factorisations && sb.factorisations == 1);
}

/* Fires of `above hi rearm lo` over |z| at the step ends of the exact solution (exact = 1) or
   of the rows; *margin the closest any sample came to a threshold. */
static long count_fires(const rows *r, int exact_z, double hi, double lo, double *margin)
{
    long fires = 0;
    int armed = 1;
    *margin = INFINITY;
    for (int i = 1; i < r->n; i++) { /* row 0 is t = 0: no step ended there */
        const double *row = r->v + (size_t)i * r->ncols;
        double z = exact_z ? cabs(respond(200e-6 * pow(1500 * M_PI / 30, 2), 0, row[0]))
                           : hypot(row[1], row[2]);
        *margin = fmin(*margin, fmin(fabs(z - hi), fabs(z - lo)));
        if (armed && z > hi)
            armed = 0, fires++;
        else if (!armed && z < lo)
            armed = 1;
    }
    return fires;
}

static void trigger_rearms(rows *r)
{
    const char *base =
        "rigid JR {\n    speed 1500 rpm;\n    mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 "
        "mm;\n"
        "    unbalance 200 g*mm at 0 deg;\n"
        "    station A at -100 mm; station B at 100 mm; station C at 0 mm;\n}\n"
        "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\n"
        "bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }\n"
        "rub R1 at JR.C { clearance 3 um; stiffness 1e-3 N/m; friction 0; radius 50 mm; }\n"
        "analysis transient { duration 0.3 s; step 20 us; method newmark; record JR.C; }\n";
    const char *rules[] = {"rearm 1 um", "", "rearm 5 um"};
    const double lo[] = {4e-6, -1, 8e-6};
    const long hand[] = {3, 1, 5};
    for (int k = 0; k < 3; k++) {
        char text[2048];
        snprintf(text, sizeof text,
                 "%sevents {\n  when R1.penetration above 5 um %s { set R1.friction to 0.3; }\n}\n",
                 base, rules[k]);
        tr_summary s;
        CHECK(run(text, r, &s) == 0);
        double m_exact, m_rows, err = 0;
        long want = count_fires(r, 1, 8e-6, lo[k], &m_exact);
        long rows_count = count_fires(r, 0, 8e-6, lo[k], &m_rows);
        for (int i = 0; i < r->n; i++) {
            const double *row = r->v + (size_t)i * r->ncols;
            double complex z = respond(200e-6 * pow(1500 * M_PI / 30, 2), 0, row[0]);
            err = fmax(err, cabs(row[1] + I * row[2] - z));
        }
        printf("trigger '%s': %ld fired, by hand %ld, by the rule on the exact orbit %ld, on the "
               "rows %ld; largest error %.3g um\n",
               rules[k][0] ? rules[k] : "once", s.triggers, hand[k], want, rows_count, err * 1e6);
        for (int sh = 0; sh < 4; sh++) { /* decided: the same with the thresholds moved */
            double d_hi = (sh & 1 ? 2 : -2) * err, d_lo = (sh & 2 ? 2 : -2) * err, unused;
            CHECK(count_fires(r, 1, 8e-6 + d_hi, lo[k] + d_lo, &unused) == want);
        }
        CHECK(s.triggers == want && rows_count == want && want == hand[k]);
    }
}

static void stiffness_ramp(rows *r)
{
    const char *text =
        "rigid JR {\n    speed 1500 rpm;\n    mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 "
        "mm;\n"
        "    unbalance 200 g*mm at 0 deg;\n"
        "    station A at -100 mm; station B at 100 mm; station C at 0 mm;\n}\n"
        "bearing BA at JR.A { k 5e5 N/m; c 1000 N*s/m; }\n"
        "bearing BB at JR.B { k 5e5 N/m; c 1000 N*s/m; }\n"
        "analysis transient { duration 0.3 s; step 20 us; method newmark; record JR.C; }\n"
        "events { at 0.05 s { ramp BA.k to 2e5 N/m over 0.1 s; ramp BB.k to 2e5 N/m over 0.1 s; } "
        "}\n";
    tr_summary s;
    CHECK(run(text, r, &s) == 0);
    const double m = 10, k1 = 4e5, c = 2000, W = 1500 * M_PI / 30;
    double complex Z = 200e-6 * W * W / (k1 - m * W * W + I * c * W);
    double err = 0;
    for (int i = 0; i < r->n; i++) {
        const double *row = r->v + (size_t)i * r->ncols;
        if (row[0] >= 0.27) err = fmax(err, cabs(row[1] + I * row[2] - Z * cexp(I * W * row[0])));
    }
    printf("stiffness ramp: %ld factorisations over 15000 steps; after it the orbit is the new "
           "forced response to %.3g of it\n",
           s.factorisations, err / cabs(Z));
    CHECK(s.factorisations == 1);
    CHECK(err <= 2e-5 * cabs(Z));
}

static void disable_spring(rows *r)
{
    const char *text =
        "rigid JR {\n    speed 1500 rpm;\n    mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 "
        "mm;\n"
        "    unbalance 200 g*mm at 0 deg;\n"
        "    station A at -100 mm; station B at 100 mm; station C at 0 mm;\n}\n"
        "bearing BA at JR.A { k 4e5 N/m; c 100 N*s/m; }\n"
        "bearing BB at JR.B { k 4e5 N/m; c 100 N*s/m; }\n"
        "bearing BC at JR.C { k 2e5 N/m; }\n"
        "analysis transient { duration 0.3 s; step 5 us; method newmark; record JR.C; every 10; }\n"
        "events { at 0.1000025 s { disable BC; } }\n";
    tr_summary s;
    CHECK(run(text, r, &s) == 0);
    double peak = 0, err = 0;
    for (int i = 0; i < r->n; i++) {
        const double *row = r->v + (size_t)i * r->ncols;
        double complex want = after_stiffness(row[0], 0.1000025, 8e5);
        peak = fmax(peak, cabs(want));
        err = fmax(err, cabs(row[1] + I * row[2] - want));
    }
    printf("disable a spring at 0.1000025 s: error %.3g of the peak; %ld factorisations, %ld split "
           "steps\n",
           err / peak, s.factorisations, s.split_steps);
    CHECK(err <= 2e-5 * peak);
    CHECK(s.factorisations == 4 && s.split_steps == 1);
}

static void disable_ring(rows *r)
{
    const char *text = JEFFCOTT
        "rub R1 at JR.C { clearance 5 um; stiffness 1e7 N/m; friction 0.1; radius 50 mm; }\n"
        "analysis transient { duration 0.3 s; step 5 us; method newmark; record JR.C, R1; "
        "every 10; }\n"
        "events { at 0.0000025 s { disable R1; } at 0.2000025 s { enable R1; } }\n";
    tr_summary s;
    CHECK(run(text, r, &s) == 0);
    const double W = 1500 * M_PI / 30;
    double peak = 0, err = 0, f_off = 0, f_on = 0;
    for (int i = 0; i < r->n; i++) {
        const double *row = r->v + (size_t)i * r->ncols; /* t, x, y, vx, vy, rx, ry, fn, ... */
        if (row[0] < 0.2) {
            double complex want = respond(200e-6 * W * W, 0, row[0]);
            peak = fmax(peak, cabs(want));
            err = fmax(err, cabs(row[1] + I * row[2] - want));
            for (int j = 7; j < r->ncols; j++) f_off = fmax(f_off, fabs(row[j]));
        } else {
            f_on = fmax(f_on, row[7]);
        }
    }
    printf("ring disabled until 0.2000025 s: the linear response to %.3g of its peak %.3g um, the "
           "ring's outputs at most %g; enabled, a normal force up to %.3g N\n",
           err / peak, peak * 1e6, f_off, f_on);
    CHECK(err <= 2e-5 * peak && peak > 10e-6);
    CHECK(f_off == 0 && f_on > 1);
    CHECK(s.events == 2 && s.split_steps == 2);
}

int main(void)
{
    rows a = {0, 0, malloc((size_t)MAXROWS * 16 * sizeof(double))},
         b = {0, 0, malloc((size_t)MAXROWS * 16 * sizeof(double))};
    CHECK(a.v && b.v);
    if (a.v && b.v) {
        unbalance_step(&a);
        stiffness_step(&a, "0.1", 0.1, 2);
        stiffness_step(&a, "0.1000025", 0.1000025, 4);
        trigger_fires(&a);
        ramp_out_of_contact(&a, &b);
        trigger_rearms(&a);
        stiffness_ramp(&a);
        disable_spring(&a);
        disable_ring(&a);
    }
    free(a.v), free(b.v);
    return test_report("events");
}
