/*
 * progress.c — rate-limited, thread-safe progress bar on stderr.
 */
#include "runtime/io/progress.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

enum { PROG_LABEL = 32, PROG_WIDTH = 24, PROG_LINE = 128 };
#define PROG_INTERVAL_S 0.1 /* at most ten redraws a second */

struct prog_bar {
    pthread_mutex_t mu;
    char label[PROG_LABEL];
    long total, done;
    int shown;            /* percentage on screen, −1 before the first draw */
    struct timespec t0;   /* start */
    struct timespec last; /* last draw */
};

static double seconds_between(const struct timespec *a, const struct timespec *b)
{
    return (double)(b->tv_sec - a->tv_sec) + 1e-9 * (double)(b->tv_nsec - a->tv_nsec);
}

/* Copy a label, cut at a UTF-8 character boundary. */
static void copy_label(char *dst, const char *src)
{
    size_t n = src ? strlen(src) : 0;
    if (n >= PROG_LABEL) {
        n = PROG_LABEL - 1;
        while (n > 0 && ((unsigned char)src[n] & 0xC0) == 0x80) n--;
    }
    if (n) memcpy(dst, src, n);
    dst[n] = '\0';
}

static void format_eta(char *buf, size_t size, long done, long total, double elapsed_s)
{
    if (done <= 0 || elapsed_s <= 0) {
        snprintf(buf, size, "--:--");
        return;
    }
    long s = (long)(elapsed_s * (double)(total - done) / (double)done + 0.5);
    if (s >= 3600)
        snprintf(buf, size, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        snprintf(buf, size, "%ld:%02ld", s / 60, s % 60);
}

static int percent(long done, long total)
{
    if (done <= 0 || total <= 0) return 0;
    return done >= total ? 100 : (int)(100.0 * (double)done / (double)total);
}

const char *prog_format(char *buf, size_t size, const char *label, long done, long total,
                        double elapsed_s)
{
    if (done < 0) done = 0;
    if (done > total) done = total;
    int pct = percent(done, total);
    int fill = total > 0 ? (int)((double)PROG_WIDTH * (double)done / (double)total) : 0;
    char bar[PROG_WIDTH + 1], eta[32];
    for (int i = 0; i < PROG_WIDTH; i++) bar[i] = i < fill ? '#' : '-';
    bar[PROG_WIDTH] = '\0';
    format_eta(eta, sizeof eta, done, total, elapsed_s);
    snprintf(buf, size, "%s [%s] %3d%% %ld/%ld ETA %s", label ? label : "", bar, pct, done, total,
             eta);
    return buf;
}

/* Redraw if the percentage changed and the last draw is old enough.
   Called with the mutex held. */
static void maybe_draw(prog_bar *p)
{
    int pct = percent(p->done, p->total);
    if (pct == p->shown) return;
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (p->shown >= 0 && seconds_between(&p->last, &now) < PROG_INTERVAL_S) return;
    char line[PROG_LINE];
    prog_format(line, sizeof line, p->label, p->done, p->total, seconds_between(&p->t0, &now));
    fprintf(stderr, "\r%s\033[K", line);
    fflush(stderr);
    p->shown = pct;
    p->last = now;
}

prog_bar *prog_start(const char *label, long total, int enabled)
{
    if (!enabled || total <= 0 || !isatty(STDERR_FILENO)) return NULL;
    prog_bar *p = calloc(1, sizeof *p);
    if (!p) return NULL; /* no bar: the work goes on */
    if (pthread_mutex_init(&p->mu, NULL) != 0) {
        free(p);
        return NULL;
    }
    copy_label(p->label, label);
    p->total = total;
    p->shown = -1;
    clock_gettime(CLOCK_MONOTONIC, &p->t0);
    pthread_mutex_lock(&p->mu);
    maybe_draw(p);
    pthread_mutex_unlock(&p->mu);
    return p;
}

void prog_update(prog_bar *p, long done)
{
    if (!p) return;
    pthread_mutex_lock(&p->mu);
    p->done = done;
    maybe_draw(p);
    pthread_mutex_unlock(&p->mu);
}

void prog_add(prog_bar *p, long n)
{
    if (!p) return;
    pthread_mutex_lock(&p->mu);
    p->done += n;
    maybe_draw(p);
    pthread_mutex_unlock(&p->mu);
}

long prog_done(prog_bar *p)
{
    if (!p) return 0;
    pthread_mutex_lock(&p->mu);
    long d = p->done;
    pthread_mutex_unlock(&p->mu);
    return d;
}

void prog_finish(prog_bar *p)
{
    if (!p) return;
    pthread_mutex_lock(&p->mu);
    if (p->shown >= 0) {
        fputs("\r\033[K", stderr);
        fflush(stderr);
    }
    pthread_mutex_unlock(&p->mu);
    pthread_mutex_destroy(&p->mu);
    free(p);
}
