/*
 * rowpipe.h — rows handed to a writer thread in blocks, so that a time
 * integration does not wait for its tables to be formatted and written.
 *
 * The integration pushes each row (a copy is taken); full blocks of rows go
 * to a sink that runs on a thread of its own, one block at a time and in
 * order, while the next block fills.  Up to RP_BLOCKS blocks (of 256 KB)
 * wait for the sink, so the integration waits only when the sink is
 * behind by all of them: slower than it on average, or without a core for
 * that long (on a loaded machine).  Where a thread cannot be started the
 * sink runs in the caller, block by block, with the same results.
 *
 * A sink's failure (it returns non-zero with errno set) is kept: the next
 * rp_push and rp_close return −1 with that errno, and later blocks are not
 * written.
 */
#ifndef WHIRL_ROWPIPE_H
#define WHIRL_ROWPIPE_H

enum { RP_BLOCKS = 8 }; /* blocks of the ring: the filling one and the sink's */

/* Consume nrows rows of ncols values (row-major).  0, or non-zero with errno. */
typedef int (*rp_sink)(void *ctx, const double *rows, long nrows, int ncols);

typedef struct rp_pipe rp_pipe;

/* A pipe of rows of ncols values into sink(ctx, ...), through a thread if
   threaded.  NULL without memory. */
rp_pipe *rp_open(int ncols, rp_sink sink, void *ctx, int threaded);
/* Take a copy of row.  0, or −1 with errno after a failure of the sink. */
int rp_push(rp_pipe *p, const double *row);
/* Sink what is left, stop the thread and free the pipe.  0, or −1 with
   the errno of the sink's first failure. */
int rp_close(rp_pipe *p);

#endif
