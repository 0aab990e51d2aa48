/*
 * test_rowpipe.c — rows through the writer thread (runtime/io/rowpipe.h):
 *
 * 1. 100 003 rows of 3 values (row r holds r, r + 0.25, r + 0.5), with and
 *    without the thread: the sink sees every row once, in order, and the
 *    pipe copies each row (the caller's buffer changes after each push).
 * 2. A sink that fails (ENOSPC) on its second block: a later rp_push and
 *    rp_close return −1 with errno ENOSPC, and no block after the failed
 *    one reaches the sink.
 * 3. The ring's depth: while the sink holds its first block (it waits, up
 *    to 20 s, for the pushing to end), RP_BLOCKS − 1 more blocks of rows
 *    can be pushed without waiting for it.
 */
#include "tests/support/testlib.h"

#include "runtime/io/rowpipe.h"

#include <errno.h>
#include <pthread.h>
#include <time.h>

typedef struct seen {
    long rows, blocks, bad, fail_at;
} seen;

static int sink(void *ctx, const double *rows, long nrows, int ncols)
{
    seen *s = ctx;
    if (s->fail_at && s->blocks + 1 == s->fail_at) {
        s->blocks++;
        errno = ENOSPC;
        return 1;
    }
    for (long r = 0; r < nrows; r++, s->rows++)
        for (int c = 0; c < ncols; c++)
            if (rows[r * ncols + c] != (double)s->rows + 0.25 * c) s->bad++;
    s->blocks++;
    return 0;
}

static void in_order(int threaded)
{
    seen s = {0};
    rp_pipe *p = rp_open(3, sink, &s, threaded);
    CHECK(p != NULL);
    double row[3];
    int rc = 0;
    for (long r = 0; r < 100003; r++) {
        for (int c = 0; c < 3; c++) row[c] = (double)r + 0.25 * c;
        rc |= rp_push(p, row);
    }
    CHECK(rc == 0);
    CHECK(rp_close(p) == 0);
    CHECK(s.rows == 100003 && s.bad == 0);
    CHECK(s.blocks > 1); /* more than one block: the hand-over was exercised */
}

static void failing(int threaded)
{
    seen s = {.fail_at = 2};
    rp_pipe *p = rp_open(3, sink, &s, threaded);
    double row[3] = {0, 0.25, 0.5};
    int failed = 0;
    for (long r = 0; r < 300003 && !failed; r++) { /* more blocks than the ring holds */
        for (int c = 0; c < 3; c++) row[c] = (double)r + 0.25 * c;
        failed = rp_push(p, row) != 0;
    }
    CHECK(failed && errno == ENOSPC);
    long blocks = s.blocks;
    errno = 0;
    CHECK(rp_close(p) == -1 && errno == ENOSPC);
    CHECK(blocks == 2 && s.blocks == 2); /* nothing after the failed block */
}

/* A sink that holds its first block until the pushing is done (or 20 s). */
typedef struct held {
    pthread_mutex_t lock;
    pthread_cond_t done;
    int pushed, blocks;
} held;

static int hold_first(void *ctx, const double *rows, long nrows, int ncols)
{
    held *h = ctx;
    (void)rows, (void)nrows, (void)ncols;
    pthread_mutex_lock(&h->lock);
    if (h->blocks++ == 0) {
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_sec += 20;
        while (!h->pushed && pthread_cond_timedwait(&h->done, &h->lock, &until) == 0) continue;
    }
    pthread_mutex_unlock(&h->lock);
    return 0;
}

static void depth(void)
{
    held h = {.pushed = 0};
    pthread_mutex_init(&h.lock, NULL);
    pthread_cond_init(&h.done, NULL);
    rp_pipe *p = rp_open(4, hold_first, &h, 1);
    CHECK(p != NULL);
    double row[4] = {1, 2, 3, 4};
    long cap = 32768 / 4; /* rows a block: 256 KB of doubles (rowpipe.c) */
    for (long r = 0; r < RP_BLOCKS * cap - 1; r++) rp_push(p, row);
    pthread_mutex_lock(&h.lock);
    int held_still = h.blocks <= 1; /* the sink had not gone past its first block */
    h.pushed = 1;
    pthread_cond_signal(&h.done);
    pthread_mutex_unlock(&h.lock);
    CHECK(held_still);
    CHECK(rp_close(p) == 0 && h.blocks == RP_BLOCKS);
    pthread_cond_destroy(&h.done);
    pthread_mutex_destroy(&h.lock);
}

int main(void)
{
    in_order(1), in_order(0);
    failing(1), failing(0);
    depth();
    return test_report("unit_rowpipe");
}
