/*
 * table.h — CSV tables of numbers (time series, sweep results).
 *
 * One header line of column names, each with its unit as "name [unit]"
 * (a cell holding a comma or a quote is quoted, CSV style), then one line
 * per row; values are printed with
 * "%.17g", which reads back with strtod to the same double, and NaN as
 * "nan".  Lines end with '\n'.
 *
 * Two ways of writing:
 *   tab_open         atomic: a temporary file renamed into place at a
 *                    successful tab_close (see outfile.h);
 *   tab_open_append  in place, for sweeps that record each point as it
 *                    completes and may be resumed after a crash: every
 *                    row is flushed, and fsync'ed at most once a second.  This mode cannot be
 *                    atomic — the point is that the rows written so far
 *                    survive — so a reader may see a partial table (but
 *                    only complete lines once the writer has reopened it).
 */
#ifndef WHIRL_TABLE_H
#define WHIRL_TABLE_H

#include <stddef.h>

typedef struct tab_writer tab_writer;

/* Start a table of ncols ≥ 1 columns named names[], in units[] (NULL, or
   a NULL or "" entry: a column without a unit, written as its bare name).
   NULL on failure, with a message in err.  Names may not contain line
   breaks, units neither, nor brackets. */
tab_writer *tab_open(const char *path, int ncols, const char *const *names,
                     const char *const *units, char *err, size_t errsize);
/* (Both opens refuse a header with two columns of the same name.) */

/* A column name made with printf's format, whole however long its parts
   (malloc'ed; NULL when out of memory): names are never cut short, so two
   columns never share a truncated name. */
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
char *
tab_name(const char *fmt, ...);

/* Open `path` for appending.  A missing file is created (atomically) with
   the header.  An existing file must have exactly this header; its complete
   lines are kept and checked (ncols numbers each), a torn last line — no
   final '\n', from a crash — is cut off by truncating the file after the
   last '\n', and *rows_present (if not NULL) is set to the number of data
   rows kept.  NULL on failure (other header, malformed line, I/O), with a
   message in err; the file is then left as it was. */
tab_writer *tab_open_append(const char *path, int ncols, const char *const *names,
                            const char *const *units, long *rows_present, char *err,
                            size_t errsize);

/* Write one row of ncols values.  Returns 0, or −1 with errno set; the
   error is reported again by tab_close. */
int tab_row(tab_writer *t, const double *values);

/* Write nrows rows of ncols values (row-major), as tab_row would one by
   one, the text of many rows gathered in one fwrite.  Returns nrows, or
   the rows before the first one that could not be written, with errno set
   (the error is reported again by tab_close); −1 for bad arguments. */
long tab_write_rows(tab_writer *t, const double *rows, long nrows);

/* Rows written through this writer (not counting rows already present). */
long tab_rows(const tab_writer *t);

/* Finish and free the writer.  Atomic mode: ok != 0 commits the file,
   ok == 0 discards it, leaving any previous file untouched.  Append mode:
   the rows written stay either way (each was synced).  Returns 0, or −1
   with a message in err when a write or the commit failed (only reported
   when ok != 0). */
int tab_close(tab_writer *t, int ok, char *err, size_t errsize);

/* Read the column `name` (without its unit) of a table: *values (malloc'ed, the caller frees;
   NULL when there are no rows) and *n.  Only complete lines are read: a
   last line without '\n' is ignored, as tab_open_append would drop it.
   Fields may be quoted; a field that is not a number is an error.
   Returns 0, or −1 with a message in err. */
int tab_read_column(const char *path, const char *name, double **values, long *n, char *err,
                    size_t errsize);

/* The column names of a table, without their units: *names and (units not
   NULL) *units, NULL for a column without one (each and the arrays
   malloc'ed: free with tab_header_free), and *ncols.  Returns 0, or −1
   with a message in err. */
int tab_read_header(const char *path, char ***names, char ***units, int *ncols, char *err,
                    size_t errsize);
void tab_header_free(char **names, char **units, int ncols);

#endif
