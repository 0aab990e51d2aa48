/*
 * test_spectrum.c — amplitude spectra: amplitude-correct scaling of
 * bin-centred tones for every window, flat-top accuracy between bins, Hann
 * scalloping, resolution of two tones, mean removal, odd lengths and the
 * Nyquist bin, interpolated peaks, waterfalls, and bit-identical results
 * from repeated runs and from plans made in concurrent threads.
 */
#include "tests/support/testlib.h"
#include "runtime/spectrum.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#define N  1024
#define DT 1e-3

static double tone(int i, double bin, int n, double a, double phase)
{
    return a * cos(2.0 * M_PI * bin * i / n + phase);
}

static sp_plan *plan(int n, sp_window w)
{
    char err[128];
    sp_plan *p = sp_plan_create(n, w, err, sizeof err);
    if (!p) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    return p;
}

/* A bin-centred cosine on an offset: amplitude A in its bin, ~0 elsewhere. */
static void bin_centred(sp_window w, double leak_tol)
{
    static double x[N], amp[N / 2 + 1];
    sp_plan *p = plan(N, w);
    for (int i = 0; i < N; i++) x[i] = 3.0 + tone(i, 50, N, 2.5, 0.7);
    CHECK(sp_amplitude(p, x, amp) == 0);
    CHECK_NEAR(amp[50], 2.5, 1e-12);
    CHECK_NEAR(amp[0], 0.0, 1e-12); /* mean removed */
    double other = 0.0;
    for (int k = 0; k <= N / 2; k++)
        if (abs(k - 50) > 4 && amp[k] > other) other = amp[k];
    CHECK(other < leak_tol);
    sp_plan_free(p);
}

/* Largest bin of a tone at bin 80 + d, relative to its amplitude. */
static double scallop(sp_plan *p, double d)
{
    static double x[N], amp[N / 2 + 1];
    for (int i = 0; i < N; i++) x[i] = tone(i, 80 + d, N, 1.5, 0.3);
    sp_amplitude(p, x, amp);
    double best = 0.0;
    for (int k = 70; k <= 90; k++)
        if (amp[k] > best) best = amp[k];
    return best / 1.5;
}

static void between_bins(void)
{
    sp_plan *ft = plan(N, SP_FLATTOP), *hann = plan(N, SP_HANN), *rect = plan(N, SP_RECT);
    double worst_ft = 0.0, worst_near = 0.0;
    for (double d = 0.0; d <= 1.0; d += 0.025) {
        double r = scallop(ft, d);
        if (fabs(r - 1.0) > worst_ft) worst_ft = fabs(r - 1.0);
        if (fabs(d - 0.5) > 0.1 && fabs(r - 1.0) > worst_near) worst_near = fabs(r - 1.0);
        CHECK(scallop(hann, d) > 0.848);
    }
    printf("  flat-top: worst %.3f%% between bins, %.3f%% away from half a bin\n", 100 * worst_ft,
           100 * worst_near);
    CHECK(worst_ft < 1.2e-3); /* −0.112 % (−0.0097 dB) at half a bin */
    CHECK(worst_near < 3e-4); /* ≤ 0.03 % within 0.4 bin of a bin */
    CHECK_NEAR(scallop(ft, 0.5), 0.99888, 5e-5);
    CHECK_NEAR(scallop(hann, 0.5), 0.8488, 2e-3); /* −1.42 dB */
    CHECK_NEAR(scallop(rect, 0.5), 0.6366, 5e-3); /* −3.92 dB */
    sp_plan_free(ft);
    sp_plan_free(hann);
    sp_plan_free(rect);
}

/* Tones at bins 100 and 106 (Hann): two peaks with a dip between them. */
static void two_tones(void)
{
    static double x[N], amp[N / 2 + 1];
    sp_plan *p = plan(N, SP_HANN);
    for (int i = 0; i < N; i++) x[i] = tone(i, 100, N, 1.0, 0.0) + tone(i, 106, N, 0.4, 1.0);
    sp_amplitude(p, x, amp);
    CHECK_NEAR(amp[100], 1.0, 1e-12);
    CHECK_NEAR(amp[106], 0.4, 1e-12);
    CHECK(amp[103] < 1e-12);
    CHECK_NEAR(amp[101], 0.5, 1e-12); /* Hann: half the amplitude in each neighbour */
    CHECK_NEAR(amp[105], 0.2, 1e-12);
    for (int k = 90; k <= 116; k++)
        if (abs(k - 100) > 1 && abs(k - 106) > 1) CHECK(amp[k] < 1e-12);
    sp_plan_free(p);
}

static void constant_and_odd(void)
{
    enum { M = 1001 };
    static double x[M], amp[M / 2 + 1];
    sp_plan *p = plan(M, SP_HANN);
    CHECK(sp_plan_bins(p) == 501);
    for (int i = 0; i < M; i++) x[i] = -7.25;
    sp_amplitude(p, x, amp);
    double top = 0.0;
    for (int k = 0; k < 501; k++) top = fmax(top, amp[k]);
    CHECK(top < 1e-12);
    for (int i = 0; i < M; i++) x[i] = tone(i, 499, M, 0.9, -0.4);
    sp_amplitude(p, x, amp);
    CHECK_NEAR(amp[499], 0.9, 1e-12);
    sp_plan_free(p);
    p = plan(M, SP_RECT); /* the last bin of an odd length is not Nyquist: doubled */
    for (int i = 0; i < M; i++) x[i] = tone(i, 500, M, 0.9, -0.4);
    sp_amplitude(p, x, amp);
    CHECK_NEAR(amp[500], 0.9, 1e-12);
    sp_plan_free(p);

    static double y[N], b[N / 2 + 1];
    sp_plan *q = plan(N, SP_RECT);
    for (int i = 0; i < N; i++) y[i] = (i % 2 ? -1.0 : 1.0) * 0.6; /* Nyquist: not doubled */
    sp_amplitude(q, y, b);
    CHECK_NEAR(b[N / 2], 0.6, 1e-12);
    CHECK_NEAR(sp_plan_gain(q), 1.0, 1e-15);
    sp_plan_free(q);
    CHECK_NEAR(sp_bin_hz(50, N, DT), 50.0 / (N * DT), 1e-12);
}

/* Off-bin tones: the interpolated peak within 1% of a bin (Hann). */
static void peak_interpolation(void)
{
    static double x[N], amp[N / 2 + 1];
    sp_plan *p = plan(N, SP_HANN);
    double worst_bins = 0.0, worst_amp = 0.0;
    for (double d = -0.5; d <= 0.5; d += 0.05) {
        double bin = 123.0 + d;
        for (int i = 0; i < N; i++) x[i] = 0.2 + tone(i, bin, N, 1.7, 2.0);
        sp_amplitude(p, x, amp);
        double f, a;
        CHECK(sp_peak(amp, N / 2 + 1, DT, N, &f, &a) == 0);
        worst_bins = fmax(worst_bins, fabs(f * N * DT - bin));
        worst_amp = fmax(worst_amp, fabs(a / 1.7 - 1.0));
    }
    printf("  Hann peak: worst %.2e bin, amplitude %.2e\n", worst_bins, worst_amp);
    CHECK(worst_bins < 0.01);
    CHECK(worst_bins < 1e-3);
    CHECK(worst_amp < 2e-3);
    double zero[8] = {0};
    CHECK(sp_peak(zero, 8, DT, 14, NULL, NULL) == -1);
    sp_plan_free(p);
}

/* 0.5 s at bin-centred 62.5 Hz, then 0.5 s at 125 Hz; n = 256, hop 128. */
static void waterfall(void)
{
    enum { LEN = 1000, M = 256, HOP = 128, NB = M / 2 + 1 };
    static double x[LEN], out[8 * NB];
    for (int i = 0; i < LEN; i++) x[i] = sin(2.0 * M_PI * (i < 500 ? 62.5 : 125.0) * i * DT);
    sp_plan *p = plan(M, SP_HANN);
    int rows = sp_waterfall(p, x, LEN, HOP, out, 8);
    CHECK(rows == (LEN - M) / HOP + 1);
    double f0, f5, a;
    sp_peak(out, NB, DT, M, &f0, &a);
    sp_peak(out + 5 * NB, NB, DT, M, &f5, &a);
    CHECK_NEAR(f0, 62.5, 1e-6);
    CHECK_NEAR(f5, 125.0, 1e-6);
    CHECK(sp_waterfall(p, x, LEN, HOP, out, 3) == 3);
    CHECK(sp_waterfall(p, x, M - 1, HOP, out, 8) == 0);
    CHECK(sp_waterfall(p, x, LEN, 0, out, 8) == -1);
    sp_plan_free(p);
}

/* A fixed pseudo-random test signal. */
static void noise_signal(double *x, int n)
{
    unsigned long s = 12345;
    for (int i = 0; i < n; i++) {
        s = s * 6364136223846793005ul + 1442695040888963407ul;
        x[i] = (double)(s >> 11) / 9007199254740992.0 + tone(i, 37.3, n, 1.0, 0.0);
    }
}

static double g_signal[N];
static double g_reference[N / 2 + 1];

static void *thread_run(void *arg)
{
    int *same = arg;
    double amp[N / 2 + 1];
    *same = 1;
    for (int r = 0; r < 20; r++) {
        sp_plan *p = sp_plan_create(N, SP_FLATTOP, NULL, 0);
        if (!p) {
            *same = 0;
            return NULL;
        }
        sp_amplitude(p, g_signal, amp);
        if (memcmp(amp, g_reference, sizeof amp) != 0) *same = 0;
        sp_plan_free(p);
    }
    return NULL;
}

static void determinism(void)
{
    static double a1[N / 2 + 1], a2[N / 2 + 1];
    noise_signal(g_signal, N);
    sp_plan *p = plan(N, SP_FLATTOP);
    sp_amplitude(p, g_signal, a1);
    sp_plan_free(p);
    p = plan(N, SP_FLATTOP);
    sp_amplitude(p, g_signal, a2);
    sp_amplitude(p, g_signal, g_reference);
    sp_plan_free(p);
    CHECK(memcmp(a1, a2, sizeof a1) == 0);
    CHECK(memcmp(a1, g_reference, sizeof a1) == 0);

    enum { T = 4 };
    pthread_t th[T];
    int same[T];
    for (int t = 0; t < T; t++) CHECK(pthread_create(&th[t], NULL, thread_run, &same[t]) == 0);
    for (int t = 0; t < T; t++) {
        pthread_join(th[t], NULL);
        CHECK(same[t]);
    }
}

int main(void)
{
    bin_centred(SP_RECT, 1e-12);
    bin_centred(SP_HANN, 1e-12);
    bin_centred(SP_FLATTOP, 1e-12);
    between_bins();
    two_tones();
    constant_and_odd();
    peak_interpolation();
    waterfall();
    determinism();
    char err[128];
    CHECK(sp_plan_create(1, SP_HANN, err, sizeof err) == NULL);
    CHECK(strstr(err, "bad plan") != NULL);
    return test_report("unit_spectrum");
}
