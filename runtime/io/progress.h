/*
 * progress.h — a progress bar on stderr for long work (sweeps, transients).
 *
 *     label [##########--------------]  42% 420/1000 ETA 0:12
 *
 * Shown only when asked for (enabled != 0) and stderr is a terminal: a
 * disabled bar is NULL, allocates nothing and prints nothing, and every
 * function accepts NULL.  The line is redrawn at most ten times a second
 * and only when the shown percentage changes; prog_finish clears it.
 * Updates may come from several threads at once.
 */
#ifndef WHIRL_PROGRESS_H
#define WHIRL_PROGRESS_H

#include <stddef.h>

typedef struct prog_bar prog_bar;

/* A bar for `total` items (nothing is shown when total ≤ 0). */
prog_bar *prog_start(const char *label, long total, int enabled);
/* Set the number of items done. */
void prog_update(prog_bar *p, long done);
/* Count n more items done (for workers finishing items in parallel). */
void prog_add(prog_bar *p, long n);
/* Items done so far (0 for NULL). */
long prog_done(prog_bar *p);
/* Clear the line and free the bar. */
void prog_finish(prog_bar *p);

/* The bar's text (no "\r", no newline) for done of total items after
   elapsed_s seconds, into buf; returns buf.  Used by the drawing, public
   for tests. */
const char *prog_format(char *buf, size_t size, const char *label, long done, long total,
                        double elapsed_s);

#endif
