/*
 * outfile.h — atomic output files and results folders.
 *
 * A result is written to a temporary file next to its final name and
 * renamed into place only when complete, so a reader (or a crash) never
 * sees half a file and an old result is never destroyed by a failed run.
 */
#ifndef WHIRL_OUTFILE_H
#define WHIRL_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct outfile {
    FILE *f;
    char *path; /* final name */
    char *tmp;  /* temporary name while writing */
} outfile;

/* Open `path` for writing through a temporary file.  Returns 0, or −1 with
   errno set (the message is the caller's to give). */
int outfile_open(outfile *o, const char *path);
/* Commit (ok != 0: flush, sync, rename) or discard the file.  Returns 0,
   or −1 with errno set when the commit failed (the temporary is removed). */
int outfile_close(outfile *o, int ok);

/* Create a directory and its parents (like mkdir -p).  0 or −1/errno
   (ENOMEM when out of memory). */
int make_dirs(const char *path);

/* Join dir and name into a new string (caller frees); NULL and errno
   ENOMEM when out of memory. */
char *path_join(const char *dir, const char *name);

/* The io modules' failure: the message into err (n bytes, may be NULL),
   errno = e, and −1 to return. */
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
int io_fail(char *err, size_t n, int e, const char *fmt, ...);

/* errno after a failed write, or EIO if the library left it zero. */
int io_errno(void);

/* strerror(e), but "out of memory" for ENOMEM: the words every message of
   whirl uses for it. */
const char *io_strerror(int e);

#endif
