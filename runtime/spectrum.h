/*
 * spectrum.h — single-sided amplitude spectra of sampled signals (FFTW3).
 *
 * A plan owns its window, its buffers and an FFTW r2c plan of length n, made
 * with FFTW_ESTIMATE: no timing measurements, so the same n always gives the
 * same algorithm and repeated runs are bit-identical.  FFTW's planner is not
 * thread-safe, so sp_plan_create / sp_plan_free hold one process-wide mutex;
 * executing plans is thread-safe as long as each thread uses its own plan.
 *
 * Windows (periodic, "DFT-even" forms, i = 0..n−1):
 *   SP_RECT     w_i = 1
 *   SP_HANN     w_i = 0.5 (1 − cos 2πi/n)
 *   SP_FLATTOP  w_i = a0 − a1 cos 2πi/n + a2 cos 4πi/n − a3 cos 6πi/n + a4 cos 8πi/n,
 *               a0 = 0.21557895, a1 = 0.41663158, a2 = 0.277263158,
 *               a3 = 0.083578947, a4 = 0.006947368
 *               (the 5-term "Matlab flattopwin" coefficients; G. Heinzel,
 *               A. Rüdiger, R. Schilling, "Spectrum and spectral density
 *               estimation by the DFT", MPI Hannover, 2002, §C).
 * Coherent gain CG = Σw_i / n: 1 (rect), 0.5 (Hann), a0 (flat-top).
 *
 * Scaling is amplitude-correct: A cos(2π f t + φ) with f on bin k gives
 * amp[k] = A for every window (|X_k| / (n·CG), doubled except at 0 and, for
 * even n, the Nyquist bin).  Between bins (scalloping) the largest bin of a
 * tone is within 0.112% of A with the flat-top window: −0.112% (−0.0097 dB)
 * at exactly half a bin, within +0.03% elsewhere.  Hann reads up to 15.1%
 * low (−1.42 dB) at half a bin, rect up to 36.3% (−3.92 dB).  Use flat-top
 * for amplitudes, Hann for frequencies (sp_peak) and resolving close tones.
 */
#ifndef WHIRL_SPECTRUM_H
#define WHIRL_SPECTRUM_H

#include <stddef.h>

typedef enum { SP_RECT, SP_HANN, SP_FLATTOP } sp_window;

typedef struct sp_plan sp_plan;

/* A plan for length n ≥ 2; NULL with a message in err on failure. */
sp_plan *sp_plan_create(int n, sp_window w, char *err, size_t errsize);
void sp_plan_free(sp_plan *p);

/* Number of single-sided bins, n/2 + 1. */
int sp_plan_bins(const sp_plan *p);
/* The window's coherent gain Σw/n. */
double sp_plan_gain(const sp_plan *p);
/* The window's n values. */
const double *sp_plan_window(const sp_plan *p);

/* Frequency of bin k of an n-point transform sampled every dt seconds. */
double sp_bin_hz(int k, int n, double dt);

/* Peak amplitudes of x[0..n−1] into amp[0..n/2]: mean removed, windowed,
   amplitude-correct scaling (above).  No allocation.  0, or −1 on bad
   arguments. */
int sp_amplitude(sp_plan *p, const double *x, double *amp);

/* The largest bin of amp[1..nbins−1] (bin 0, DC, is skipped), refined by
   parabolic interpolation through the three bins around it on a compressed
   magnitude scale |X|^0.2308, tuned for Hann spectra: frequency within
   0.0003 bin and amplitude within 0.1% of a lone tone (not accurate for
   rect or flat-top spectra; see spectrum.c).  Writes the frequency in Hz and
   the interpolated amplitude.  0, or −1 if no bin is positive or on bad
   arguments. */
int sp_peak(const double *amp, int nbins, double dt, int n, double *freq_hz, double *amplitude);

/* Spectra of x[s .. s+n−1] for s = 0, hop, 2·hop, … while s + n ≤ len and
   fewer than max_rows rows are written; row r goes to out[r·(n/2+1) ...].
   Returns the number of rows, or −1 on bad arguments. */
int sp_waterfall(sp_plan *p, const double *x, int len, int hop, double *out, int max_rows);

/* The lock sp_plan_create/sp_plan_free hold; other modules calling FFTW's
   planner (fftw_plan_*, fftw_destroy_plan, fftw_malloc/free) must hold it too. */
void sp_fftw_lock(void);
void sp_fftw_unlock(void);

#endif
