/*
 * spectrum.c — windowed, amplitude-correct FFT spectra, peak interpolation
 * and waterfalls.  Conventions and accuracy are in spectrum.h.
 */
#include "runtime/spectrum.h"

#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

struct sp_plan {
    int n, nbins;
    sp_window window;
    double gain;       /* coherent gain Σw/n */
    double *w;         /* window, n */
    double *in;        /* windowed input, n (FFTW-aligned) */
    fftw_complex *out; /* n/2 + 1 */
    fftw_plan plan;
};

/* FFTW's planner keeps global state: one lock for the whole process. */
static pthread_mutex_t sp_planner_mutex = PTHREAD_MUTEX_INITIALIZER;

void sp_fftw_lock(void)
{
    pthread_mutex_lock(&sp_planner_mutex);
}

void sp_fftw_unlock(void)
{
    pthread_mutex_unlock(&sp_planner_mutex);
}

static double sp_window_value(sp_window w, int i, int n)
{
    static const double ft[5] = {0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368};
    double t = 2.0 * M_PI * (double)i / (double)n;
    switch (w) {
    case SP_RECT: return 1.0;
    case SP_HANN: return 0.5 * (1.0 - cos(t));
    case SP_FLATTOP:
        return ft[0] - ft[1] * cos(t) + ft[2] * cos(2 * t) - ft[3] * cos(3 * t) +
               ft[4] * cos(4 * t);
    }
    return 1.0;
}

/* Window and coherent gain; called with the plan's buffers allocated. */
static void sp_fill_window(sp_plan *p)
{
    double sum = 0.0;
    for (int i = 0; i < p->n; i++) {
        p->w[i] = sp_window_value(p->window, i, p->n);
        sum += p->w[i];
    }
    p->gain = sum / p->n;
}

/* Releases FFTW objects; the caller holds the planner lock. */
static void sp_release_locked(sp_plan *p)
{
    if (p->plan) fftw_destroy_plan(p->plan);
    fftw_free(p->in);
    fftw_free(p->out);
    free(p->w);
    free(p);
}

sp_plan *sp_plan_create(int n, sp_window w, char *err, size_t errsize)
{
    if (n < 2 || (w != SP_RECT && w != SP_HANN && w != SP_FLATTOP)) {
        if (err) snprintf(err, errsize, "spectrum: bad plan (n = %d, window %d)", n, (int)w);
        return NULL;
    }
    sp_plan *p = calloc(1, sizeof *p);
    if (!p) {
        if (err) snprintf(err, errsize, "spectrum: out of memory for an FFT of length %d", n);
        return NULL;
    }
    p->n = n;
    p->nbins = n / 2 + 1;
    p->window = w;
    p->w = malloc((size_t)n * sizeof *p->w);
    sp_fftw_lock();
    p->in = fftw_malloc((size_t)n * sizeof *p->in);
    p->out = fftw_malloc((size_t)p->nbins * sizeof *p->out);
    int room = p->w && p->in && p->out;
    if (room) p->plan = fftw_plan_dft_r2c_1d(n, p->in, p->out, FFTW_ESTIMATE | FFTW_DESTROY_INPUT);
    if (!p->plan) {
        sp_release_locked(p);
        sp_fftw_unlock();
        if (err)
            snprintf(err, errsize,
                     room ? "spectrum: cannot create an FFT plan of length %d"
                          : "spectrum: out of memory for an FFT of length %d",
                     n);
        return NULL;
    }
    sp_fftw_unlock();
    sp_fill_window(p);
    return p;
}

void sp_plan_free(sp_plan *p)
{
    if (!p) return;
    sp_fftw_lock();
    sp_release_locked(p);
    sp_fftw_unlock();
}

int sp_plan_bins(const sp_plan *p)
{
    return p->nbins;
}

const double *sp_plan_window(const sp_plan *p)
{
    return p->w;
}

double sp_plan_gain(const sp_plan *p)
{
    return p->gain;
}

double sp_bin_hz(int k, int n, double dt)
{
    return (double)k / ((double)n * dt);
}

int sp_amplitude(sp_plan *p, const double *x, double *amp)
{
    if (!p || !x || !amp) return -1;
    const int n = p->n;
    double mean = 0.0;
    for (int i = 0; i < n; i++) mean += x[i];
    mean /= n;
    for (int i = 0; i < n; i++) p->in[i] = p->w[i] * (x[i] - mean);
    /* new-array execute on the plan's own buffers: thread-safe per plan */
    fftw_execute_dft_r2c(p->plan, p->in, p->out);
    const double scale = 1.0 / (n * p->gain);
    for (int k = 0; k < p->nbins; k++) {
        double a = hypot(p->out[k][0], p->out[k][1]) * scale;
        int single = k == 0 || (n % 2 == 0 && k == n / 2); /* no mirror image */
        amp[k] = single ? a : 2.0 * a;
    }
    return 0;
}

/*
 * Peak refinement: quadratic (parabolic) interpolation through the bins
 * k−1, k, k+1 around the largest bin, J. O. Smith III, "Spectral Audio
 * Signal Processing", CCRMA 2011, §"Quadratic Interpolation of Spectral
 * Peaks": with a = m(k−1), b = m(k), c = m(k+1),
 *     δ = ½ (a − c) / (a − 2b + c),   peak = b − ¼ (a − c) δ,
 * the peak is at bin k + δ (|δ| ≤ ½).  Applied to linear magnitudes the
 * bias with Hann reaches 0.053 bin, to log magnitudes 0.016 bin; applied to
 * m = |X|^p with p = 0.2308 (K. J. Werner, "The XQIFFT: increasing the
 * accuracy of quadratic interpolation of spectral peaks via exponential
 * magnitude spectrum weighting", AES 139th Convention, 2015) it is below
 * 0.0003 bin and the amplitude (peak^(1/p)) within 0.1% for Hann.
 * No exponent makes the three-point parabola accurate on rect (sinc lobe:
 * 0.19 bin) or flat-top spectra (flat five-bin lobe: 0.14 bin, amplitude
 * 1.8%): take frequencies from a Hann spectrum.
 */
#define SP_PEAK_EXPONENT 0.2308

static double sp_compress(double a)
{
    return pow(a, SP_PEAK_EXPONENT);
}

int sp_peak(const double *amp, int nbins, double dt, int n, double *freq_hz, double *amplitude)
{
    if (!amp || nbins < 2 || n < 2 || !(dt > 0.0)) return -1;
    int k = 1;
    for (int j = 2; j < nbins; j++)
        if (amp[j] > amp[k]) k = j;
    if (!(amp[k] > 0.0)) return -1;
    double delta = 0.0, peak = amp[k];
    if (k + 1 < nbins) {
        double a = sp_compress(amp[k - 1]), b = sp_compress(amp[k]), c = sp_compress(amp[k + 1]);
        double den = a - 2.0 * b + c;
        if (den < 0.0) {
            delta = 0.5 * (a - c) / den;
            peak = pow(b - 0.25 * (a - c) * delta, 1.0 / SP_PEAK_EXPONENT);
        }
    }
    if (freq_hz) *freq_hz = sp_bin_hz(k, n, dt) + delta / (n * dt);
    if (amplitude) *amplitude = peak;
    return 0;
}

int sp_waterfall(sp_plan *p, const double *x, int len, int hop, double *out, int max_rows)
{
    if (!p || !x || !out || hop < 1 || max_rows < 0) return -1;
    int rows = 0;
    for (long s = 0; s + p->n <= len && rows < max_rows; s += hop, rows++)
        sp_amplitude(p, x + s, out + (size_t)rows * (size_t)p->nbins);
    return rows;
}
