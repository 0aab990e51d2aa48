/*
 * npy.h — NumPy .npy files (format 1.0) of float64 arrays, written
 * atomically (temporary file, fsync, rename; see outfile.h).
 *
 * Layout: the magic "\x93NUMPY", version 1.0, a little-endian uint16
 * header length, then an ASCII dict
 *     {'descr': '<f8', 'fortran_order': False, 'shape': (rows, cols), }
 * padded with spaces and ended by '\n' so that the data begins at a
 * multiple of 64 bytes; then the doubles, little-endian, in C order.
 * numpy.load reads them.
 */
#ifndef WHIRL_NPY_H
#define WHIRL_NPY_H

#include <stddef.h>

/* Write a rows × cols array (C order) to `path`; cols == 0 writes a 1-D
   array of length rows.  Returns 0, or −1 with errno set and a message
   in err. */
int npy_write_f64(const char *path, const double *data, long rows, long cols, char *err,
                  size_t errsize);

/* A 2-D (or, with cols == 0, 1-D) array written row by row when the row
   count is known only at the end.  The header reserves room for any row
   count and is rewritten with the true shape at close, before the rename. */
typedef struct npy_stream npy_stream;

/* NULL on failure, with a message in err. */
npy_stream *npy_stream_open(const char *path, long cols, char *err, size_t errsize);
/* Append nrows rows of max(cols, 1) values each.  Returns 0, or −1 with
   errno set; after a failure the stream can only be closed (and then
   reports the error). */
int npy_stream_rows(npy_stream *s, const double *rows, long nrows);
/* Rows appended so far. */
long npy_stream_count(const npy_stream *s);
/* ok != 0: finish the header and commit the file; ok == 0: discard it
   (the previous file, if any, is untouched) and return 0.  Frees s.
   Returns 0, or −1 with a message in err. */
int npy_stream_close(npy_stream *s, int ok, char *err, size_t errsize);

#endif
