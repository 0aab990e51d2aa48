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
    long cap;                 /* rows a block */
    double *block[RP_BLOCKS]; /* a ring: the sink's from head on, then the one filling */
    long rows[RP_BLOCKS];     /* of each block handed to the sink */
    int head, queued;         /* the sink's next block; blocks handed and not yet done */
    int fill;                 /* the block being filled: (head + queued) % RP_BLOCKS */
    long n;                   /* its rows */
    rp_sink sink;
    void *ctx;
    int threaded;
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t work, idle;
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
        while (p->queued == 0 && !p->quit) pthread_cond_wait(&p->work, &p->lock);
        if (p->queued == 0) break; /* quit, and nothing left */
        int b = p->head, skip = p->err != 0;
        long nb = p->rows[b];
        pthread_mutex_unlock(&p->lock);
        errno = 0;
        int rc = skip ? 0 : p->sink(p->ctx, p->block[b], nb, p->ncols);
        int e = rc ? (errno ? errno : EIO) : 0;
        pthread_mutex_lock(&p->lock);
        if (e && !p->err) p->err = e;
        p->head = (p->head + 1) % RP_BLOCKS, p->queued--;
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
    p->sink = sink, p->ctx = ctx;
    int ok = 1;
    for (int b = 0; b < RP_BLOCKS; b++)
        ok &= (p->block[b] = malloc((size_t)p->cap * ncols * sizeof(double))) != NULL;
    if (!ok) {
        for (int b = 0; b < RP_BLOCKS; b++) free(p->block[b]);
        free(p);
        return errno = ENOMEM, NULL;
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->work, NULL);
    pthread_cond_init(&p->idle, NULL);
    p->threaded = threaded && pthread_create(&p->thread, NULL, rp_writer, p) == 0;
    return p;
}

/* The filled block to the sink (or, unthreaded, through it), then a free
   block to fill, waiting for one only when all are the sink's; 0 or −1. */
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
    int e = p->err;
    if (!e) {
        p->rows[p->fill] = p->n, p->queued++;
        pthread_cond_signal(&p->work);
        while (p->queued == RP_BLOCKS) pthread_cond_wait(&p->idle, &p->lock);
        e = p->err;
    }
    pthread_mutex_unlock(&p->lock);
    if (e) return errno = e, -1;
    p->fill = (p->fill + 1) % RP_BLOCKS, p->n = 0;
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
        while (p->queued > 0) pthread_cond_wait(&p->idle, &p->lock);
        p->quit = 1;
        pthread_cond_signal(&p->work);
        pthread_mutex_unlock(&p->lock);
        pthread_join(p->thread, NULL);
    }
    int e = p->err;
    pthread_cond_destroy(&p->work);
    pthread_cond_destroy(&p->idle);
    pthread_mutex_destroy(&p->lock);
    for (int b = 0; b < RP_BLOCKS; b++) free(p->block[b]);
    free(p);
    return e ? (errno = e, -1) : 0;
}
