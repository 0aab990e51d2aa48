/*
 * outfile.c — atomic writes (temporary file + fsync + rename) and mkdir -p.
 */
#include "runtime/io/outfile.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

char *path_join(const char *dir, const char *name)
{
    size_t a = strlen(dir), b = strlen(name);
    char *p = malloc(a + b + 2);
    if (!p) {
        errno = ENOMEM;
        return NULL;
    }
    memcpy(p, dir, a);
    size_t at = a;
    if (a && dir[a - 1] != '/') p[at++] = '/';
    memcpy(p + at, name, b + 1);
    return p;
}

int outfile_open(outfile *o, const char *path)
{
    memset(o, 0, sizeof *o);
    size_t n = strlen(path);
    o->path = malloc(n + 1);
    o->tmp = malloc(n + 32);
    if (!o->path || !o->tmp) {
        free(o->path);
        free(o->tmp);
        errno = ENOMEM;
        return -1;
    }
    memcpy(o->path, path, n + 1);
    snprintf(o->tmp, n + 32, "%s.tmp.%ld", path, (long)getpid());
    o->f = fopen(o->tmp, "w");
    if (!o->f) {
        int e = errno;
        free(o->path);
        free(o->tmp);
        o->path = o->tmp = NULL;
        errno = e;
        return -1;
    }
    return 0;
}

int outfile_close(outfile *o, int ok)
{
    int rc = 0, err = 0;
    if (!o->f) return -1;
    if (fflush(o->f) != 0 || ferror(o->f)) ok = 0, err = errno ? errno : EIO;
    if (ok && fsync(fileno(o->f)) != 0) ok = 0, err = errno;
    if (fclose(o->f) != 0 && ok) ok = 0, err = errno;
    o->f = NULL;
    if (ok && rename(o->tmp, o->path) != 0) ok = 0, err = errno;
    if (!ok) {
        unlink(o->tmp);
        rc = -1;
    }
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    if (rc) errno = err;
    return rc;
}

int make_dirs(const char *path)
{
    size_t n = strlen(path);
    char *p = malloc(n + 1);
    if (!p) {
        errno = ENOMEM;
        return -1;
    }
    memcpy(p, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (p[i] != '/' && p[i] != '\0') continue;
        char c = p[i];
        p[i] = '\0';
        if (mkdir(p, 0777) != 0 && errno != EEXIST) {
            int e = errno;
            free(p);
            errno = e;
            return -1;
        }
        p[i] = c;
    }
    free(p);
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

int io_fail(char *err, size_t n, int e, const char *fmt, ...)
{
    if (err && n) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, n, fmt, ap);
        va_end(ap);
    }
    errno = e;
    return -1;
}

int io_errno(void)
{
    return errno ? errno : EIO;
}

const char *io_strerror(int e)
{
    return e == ENOMEM ? "out of memory" : strerror(e);
}
