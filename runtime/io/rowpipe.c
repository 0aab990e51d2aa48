/*
 * rowpipe.c — rows to a writer thread in blocks (rowpipe.h).
 */
#include "runtime/io/rowpipe.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

enum { RP_BLOCK_VALUES = 1 << 15 }; /* 256 KB of doubles a block */

struct rp_pipe {
    int ncols;
    long cap;         /* rows a block */
    double *block[2]; /* the one filling and the one the sink may hold */
    int fill;         /* the block being filled */
    long n;           /* its rows */
    rp_sink sink;
    void *ctx;
    int threaded;
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t work, idle;
    int pending; /* the block handed to the sink and not yet done, or −1 */
    long pending_n;
    int quit;
    int err; /* errno of the sink's first failure, or 0 */
};

static void *rp_writer(void *arg)
{
    rp_pipe *p = arg;
#ifdef __linux__
    prctl(PR_SET_NAME, "whirl writer", 0, 0, 0); /* its own line in top -H and perf */
#endif
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (p->pending < 0 && !p->quit) pthread_cond_wait(&p->work, &p->lock);
        if (p->pending < 0) break; /* quit, and nothing left */
        int b = p->pending, skip = p->err != 0;
        long nb = p->pending_n;
        pthread_mutex_unlock(&p->lock);
        errno = 0;
        int rc = skip ? 0 : p->sink(p->ctx, p->block[b], nb, p->ncols);
        int e = rc ? (errno ? errno : EIO) : 0;
        pthread_mutex_lock(&p->lock);
        if (e && !p->err) p->err = e;
        p->pending = -1;
        pthread_cond_broadcast(&p->idle);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

rp_pipe *rp_open(int ncols, rp_sink sink, void *ctx, int threaded)
{
    if (ncols < 1) return errno = EINVAL, NULL;
    rp_pipe *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->ncols = ncols;
    p->cap = RP_BLOCK_VALUES / ncols > 0 ? RP_BLOCK_VALUES / ncols : 1;
    p->sink = sink, p->ctx = ctx, p->pending = -1;
    for (int b = 0; b < 2; b++) p->block[b] = malloc((size_t)p->cap * ncols * sizeof(double));
    if (!p->block[0] || !p->block[1]) {
        free(p->block[0]), free(p->block[1]), free(p);
        return errno = ENOMEM, NULL;
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->work, NULL);
    pthread_cond_init(&p->idle, NULL);
    p->threaded = threaded && pthread_create(&p->thread, NULL, rp_writer, p) == 0;
    return p;
}

/* The filled block to the sink (or, unthreaded, through it); 0 or −1. */
static int rp_hand_off(rp_pipe *p)
{
    if (!p->threaded) {
        errno = 0;
        if (!p->err && p->sink(p->ctx, p->block[p->fill], p->n, p->ncols))
            p->err = errno ? errno : EIO;
        p->n = 0;
        return p->err ? (errno = p->err, -1) : 0;
    }
    pthread_mutex_lock(&p->lock);
    while (p->pending >= 0) pthread_cond_wait(&p->idle, &p->lock);
    int e = p->err;
    if (!e) {
        p->pending = p->fill, p->pending_n = p->n;
        pthread_cond_signal(&p->work);
    }
    pthread_mutex_unlock(&p->lock);
    if (e) return errno = e, -1;
    p->fill ^= 1, p->n = 0;
    return 0;
}

int rp_push(rp_pipe *p, const double *row)
{
    memcpy(p->block[p->fill] + (size_t)p->n * p->ncols, row, (size_t)p->ncols * sizeof *row);
    if (++p->n < p->cap) return 0;
    return rp_hand_off(p);
}

int rp_close(rp_pipe *p)
{
    if (!p) return errno = EINVAL, -1;
    if (p->n > 0) rp_hand_off(p);
    if (p->threaded) {
        pthread_mutex_lock(&p->lock);
        while (p->pending >= 0) pthread_cond_wait(&p->idle, &p->lock);
        p->quit = 1;
        pthread_cond_signal(&p->work);
        pthread_mutex_unlock(&p->lock);
        pthread_join(p->thread, NULL);
    }
    int e = p->err;
    pthread_cond_destroy(&p->work);
    pthread_cond_destroy(&p->idle);
    pthread_mutex_destroy(&p->lock);
    free(p->block[0]), free(p->block[1]), free(p);
    return e ? (errno = e, -1) : 0;
}
