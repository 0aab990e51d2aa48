/*
 * test_unbalance_peaks.c — the unbalance response's peaks are found, not
 * sampled: a lightly damped Jeffcott rotor (ζ = 1e-4) on a 50 rpm grid,
 * whose peak is 0.8 rpm wide, gives the analytic peak, half-power band and
 * amplification factor.
 *
 * Model: a 1 kg point-mass disk at midspan of a massless shaft (the
 * stiffness k of tests/validation/test_jeffcott.c: bending, shear, the two
 * supports in series), a viscous damper c = 2ζ√(km) at the disk.  With
 * z = x + iy the disk obeys m z'' + c z' + k z = m_u e Ω² e^{iΩt}, so the
 * orbit is a circle of radius (Friswell et al., Dynamics of Rotating
 * Machines, §6.3.1)
 *     |z|(Ω) = ε r² / sqrt((1 − r²)² + (2ζr)²),  r = Ω/ω_n, ε = m_u e/m,
 * whose maximum is at r_p = 1/sqrt(1 − 2ζ²), |z|_p = ε / (2ζ sqrt(1 − ζ²)).
 * The half-power points |z| = |z|_p/√2 solve, with s = r² and
 * A = |z|_p²/(2ε²),  (1 − A) s² + A(2 − 4ζ²) s − A = 0  … rearranged from
 * s² = A((1 − s)² + 4ζ² s): the two positive roots s₁ < s₂, and API 684's
 * amplification factor is AF = r_p/(√s₂ − √s₁) (≈ 1/(2ζ) = 5000).
 *
 * On today's grid-sampled summary the reported peak is the largest grid
 * value, 1900 rpm at 1/19 of the true amplitude, with no band and no AF.
 */
#include "tests/support/testlib.h"

#include "runtime/api684.h"
#include "runtime/unbalance.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const double L = 0.5, d = 0.010, E = 211e9, nu = 0.3, m = 1.0, kb = 1e12, zeta = 1e-4;
static const double me = 10e-6; /* 10 g·mm */

static double shaft_k(void)
{
    double Iz = M_PI * pow(d, 4) / 64, A = M_PI * d * d / 4, G = E / (2 * (1 + nu));
    double kappa = 6 * (1 + nu) / (7 + 6 * nu);
    return 1.0 / (L * L * L / (48 * E * Iz) + L / (4 * kappa * G * A) + 1.0 / (2 * kb));
}

static char *file_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *buf = calloc(1 << 16, 1);
    if (buf) fread(buf, 1, (1 << 16) - 1, f);
    fclose(f);
    return buf;
}

int main(void)
{
    double k = shaft_k(), wn = sqrt(k / m), c = 2 * zeta * sqrt(k * m), eps = me / m;
    char text[2048];
    snprintf(text, sizeof text,
             "material steel { density 0 kg/m^3; E 211 GPa; poisson 0.3; }\n"
             "rotor R { speed 1000 rpm;\n"
             "  shaft steel { section 250 mm od 10 mm elements 2; section 250 mm od 10 mm "
             "elements 2; }\n"
             "  disk D at 250 mm { mass 1 kg; unbalance 10 g*mm at 0 deg; } }\n"
             "bearing A at R:0 mm { k 1e12 N/m; }\n"
             "bearing B at R:500 mm { k 1e12 N/m; }\n"
             "bearing C at R:250 mm { k 0 N/m; c %.17g N*s/m; }\n"
             "analysis unbalance { speeds 1000 rpm .. 3000 rpm step 50 rpm; record R.D; }\n",
             c);
    ir_model *ir = test_compile(text);
    CHECK(ir != NULL);
    if (!ir) return test_report("unbalance_peaks");

    /* the analytic peak and band */
    double rp = 1 / sqrt(1 - 2 * zeta * zeta), zp = eps / (2 * zeta * sqrt(1 - zeta * zeta));
    double A = zp * zp / (2 * eps * eps), qa = 1 - A, qb = A * (2 - 4 * zeta * zeta), qc = -A;
    double disc = sqrt(qb * qb - 4 * qa * qc);
    double s1 = (-qb + disc) / (2 * qa), s2 = (-qb - disc) / (2 * qa); /* qa < 0 */
    if (s1 > s2) {
        double t = s1;
        s1 = s2, s2 = t;
    }
    double af = rp / (sqrt(s2) - sqrt(s1));

    char dir[] = "/tmp/whirl_ub_peaksXXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    an_context cx = {.dir = dir, .model_path = "jeffcott_light.rotor", .threads = 1};
    ub_report rep;
    char err[512] = "";
    int rc = ub_run_report(ir, &ir->analyses[0], &cx, &rep, err, sizeof err);
    if (rc) fprintf(stderr, "%s\n", err);
    CHECK(rc == 0);
    CHECK(rep.npeaks == 1);
    if (rep.npeaks >= 1) {
        const pk_peak *p = &rep.peaks[0].pk;
        CHECK_CLOSE(p->W, rp * wn, 1e-9);
        CHECK_CLOSE(p->a, zp, 1e-8);
        CHECK(p->band == PK_BAND_OK);
        CHECK_CLOSE(p->n1, sqrt(s1) * wn, 1e-9);
        CHECK_CLOSE(p->n2, sqrt(s2) * wn, 1e-9);
        CHECK_CLOSE(p->af, af, 1e-5);
        CHECK_CLOSE(p->af, api684_af_of_zeta(zeta), 1e-3);
        /* the phase lag at the peak: x = |z| cos(Ωt − β), tan β = 2ζr/(1 − r²), so
           β = 90° + atan(ζ) at r_p (1 − r_p² = −2ζ² r_p²) */
        double lag = atan2(2 * zeta * rp, 1 - rp * rp) * 180 / M_PI;
        CHECK_NEAR(rep.peaks[0].x_phase, -lag, 1e-6);
        CHECK_NEAR(lag, 90 + atan(zeta) * 180 / M_PI, 1e-9);
        CHECK_CLOSE(rep.peaks[0].x_amp, zp, 1e-8);
        CHECK(p->evals < 200);
    }
    /* the summary carries the refined peak, not the grid's 1900 rpm */
    char path[256];
    snprintf(path, sizeof path, "%s/unbalance.json", dir);
    char *json = file_text(path);
    CHECK(json && strstr(json, "\"amplification_factor\""));
    const char *at = json ? strstr(json, "\"at_reference_rpm\": ") : NULL;
    CHECK(at != NULL);
    if (at)
        CHECK_CLOSE(strtod(at + strlen("\"at_reference_rpm\": "), NULL), rp * wn * 30 / M_PI, 1e-9);
    const char *mj = json ? strstr(json, "\"major_m\": ") : NULL;
    if (mj) CHECK_CLOSE(strtod(mj + strlen("\"major_m\": "), NULL), zp, 1e-8);
    free(json);
    ub_report_free(&rep);
    const char *files[] = {"unbalance.csv", "unbalance.json", "unbalance.key"};
    for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        unlink(path);
    }
    rmdir(dir);
    ir_free(ir);
    return test_report("unbalance_peaks");
}
