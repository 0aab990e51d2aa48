/*
 * table.c — CSV tables: atomic or append-and-sync writing, column reading.
 */
#include "runtime/io/table.h"

#include "runtime/base/numfmt.h"
#include "runtime/io/outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

struct tab_writer {
    FILE *f;
    outfile o;  /* atomic mode: the temporary file (f == o.f) */
    int append; /* in-place mode: every row flushed, synced at most once a second */
    int ncols;
    long rows;   /* written through this writer */
    int err;     /* errno of the first failed write, or 0 */
    char *path;  /* owned, for messages */
    char *line;  /* a row's text, ncols·NF_G17_MAX bytes (owned) */
    char *chunk; /* tab_write_rows' text of many rows, chunk_size bytes, or NULL */
    size_t chunk_size;
    double last_sync; /* CLOCK_MONOTONIC of the last fsync (append mode) */
};

/* fsync if a second has passed since the last one; 0 or −1. */
static int sync_now(tab_writer *t)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    double now = ts.tv_sec + 1e-9 * ts.tv_nsec;
    if (now - t->last_sync < 1.0) return 0;
    t->last_sync = now;
    return fsync(fileno(t->f));
}

/* --- CSV text -------------------------------------------------------------- */

/* A header cell: the name, then " [unit]" when it has one; quoted, CSV
   style, when it holds a comma or a quote. */
static void put_quoted(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
}

static void put_name(FILE *f, const char *name, const char *unit)
{
    int has_unit = unit && *unit;
    int quote = strpbrk(name, ",\"") || (has_unit && strpbrk(unit, ",\""));
    if (quote) fputc('"', f);
    put_quoted(f, name);
    if (has_unit) fputs(" [", f), put_quoted(f, unit), fputc(']', f);
    if (quote) fputc('"', f);
}

/* The header line with its '\n' (malloc'ed), or NULL with a message. */
static char *header_line(const char *path, int ncols, const char *const *names,
                         const char *const *units, char *err, size_t n)
{
    if (ncols < 1 || !names) {
        io_fail(err, n, EINVAL, "cannot write %s: a table needs at least one column", path);
        return NULL;
    }
    for (int i = 0; i < ncols; i++) {
        if (names[i] && !strpbrk(names[i], "\r\n") &&
            !(units && units[i] && strpbrk(units[i], "\r\n[]")))
            continue;
        io_fail(err, n, EINVAL,
                "cannot write %s: column %d has no name, or a line break or bracket in its name "
                "or unit",
                path, i + 1);
        return NULL;
    }
    for (int i = 0; i < ncols; i++) /* a reader finds a column by its name */
        for (int j = 0; j < i; j++)
            if (!strcmp(names[i], names[j])) {
                io_fail(err, n, EINVAL, "cannot write %s: columns %d and %d are both named '%s'",
                        path, j + 1, i + 1, names[i]);
                return NULL;
            }
    char *buf = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&buf, &len);
    if (!m) {
        io_fail(err, n, ENOMEM, "cannot write %s: out of memory", path);
        return NULL;
    }
    for (int i = 0; i < ncols; i++) {
        if (i) fputc(',', m);
        put_name(m, names[i], units ? units[i] : NULL);
    }
    fputc('\n', m);
    int lost = ferror(m);                 /* a write that found no memory */
    if (fclose(m) != 0 || lost || !buf) { /* no memory for the final buffer: fclose gives 0 */
        free(buf);
        io_fail(err, n, ENOMEM, "cannot write %s: out of memory", path);
        return NULL;
    }
    return buf;
}

/* The next field of a CSV line at *p, unquoted in place and NUL-terminated;
 *p moves past its comma, or becomes NULL after the last field. */
static char *csv_next(char **p)
{
    char *r = *p, *w = *p, *start = *p;
    if (*r == '"') {
        for (r++; *r;) {
            if (*r == '"' && r[1] != '"') {
                r++;
                break;
            }
            if (*r == '"') r++;
            *w++ = *r++;
        }
    }
    while (*r && *r != ',') *w++ = *r++;
    *p = *r == ',' ? r + 1 : NULL;
    *w = '\0';
    return start;
}

/* A whole field as a number (strtod syntax, so also "nan", "inf"). */
static int parse_number(const char *s, double *v)
{
    char *end;
    if (!*s) return -1;
    *v = strtod(s, &end);
    return *end == '\0' ? 0 : -1;
}

/* Terminate the line [line, nl) at nl, dropping a '\r' before it; −1 if
   the line holds a NUL byte (a line of zeros left by a crash, say). */
static int cut_line(char *line, char *nl)
{
    size_t len = (size_t)(nl - line);
    *nl = '\0';
    if (len && line[len - 1] == '\r') line[--len] = '\0';
    return strlen(line) == len ? 0 : -1;
}

/* Read a whole file descriptor into a NUL-terminated buffer (malloc'ed). */
static int read_all(int fd, char **buf, size_t *len)
{
    size_t cap = 4096, n = 0;
    char *b = malloc(cap);
    for (;;) {
        if (!b) return errno = ENOMEM, -1;
        ssize_t got = read(fd, b + n, cap - n - 1);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            int e = errno;
            free(b);
            return errno = e, -1;
        }
        if (got == 0) break;
        n += (size_t)got;
        if (cap - n - 1 == 0) {
            char *nb = cap < ((size_t)-1) / 2 ? realloc(b, cap *= 2) : NULL;
            if (!nb) free(b);
            b = nb;
        }
    }
    b[n] = '\0';
    *buf = b;
    *len = n;
    return 0;
}

/* --- writing --------------------------------------------------------------- */

static tab_writer *writer_new(const char *path, int ncols, int append, char *err, size_t n)
{
    tab_writer *t = calloc(1, sizeof *t);
    size_t len = strlen(path) + 1;
    if (!t || !(t->path = malloc(len)) || !(t->line = malloc((size_t)ncols * NF_G17_MAX))) {
        if (t) free(t->path);
        free(t);
        io_fail(err, n, ENOMEM, "cannot write %s: out of memory", path);
        return NULL;
    }
    memcpy(t->path, path, len);
    t->ncols = ncols;
    t->append = append;
    return t;
}

static void writer_free(tab_writer *t)
{
    free(t->chunk);
    free(t->line);
    free(t->path);
    free(t);
}

tab_writer *tab_open(const char *path, int ncols, const char *const *names,
                     const char *const *units, char *err, size_t errsize)
{
    char *header = header_line(path, ncols, names, units, err, errsize);
    tab_writer *t = header ? writer_new(path, ncols, 0, err, errsize) : NULL;
    if (t && outfile_open(&t->o, path) != 0) {
        io_fail(err, errsize, errno, "cannot write %s: %s", path, io_strerror(errno));
        writer_free(t);
        t = NULL;
    }
    if (t) {
        outfile_buffer(&t->o, OUTFILE_TABLE_BUFFER);
        t->f = t->o.f;
        errno = 0;
        if (fputs(header, t->f) == EOF) t->err = io_errno();
    }
    free(header);
    return t;
}

/* The text of a row of ncols values, each field with its ',' or '\n',
   into o (room for ncols·NF_G17_MAX bytes); the end of the text. */
static char *row_text(int ncols, const double *values, char *o)
{
    for (int i = 0; i < ncols; i++) {
        if (isnan(values[i]))
            memcpy(o, "nan", 3), o += 3;
        else
            o += nf_g17(values[i], o); /* printf's "%.17g", byte for byte */
        *o++ = i + 1 < ncols ? ',' : '\n';
    }
    return o;
}

int tab_row(tab_writer *t, const double *values)
{
    if (!t || !values) return errno = EINVAL, -1;
    if (t->err) return errno = t->err, -1;
    errno = 0;
    char *o = row_text(t->ncols, values, t->line);
    fwrite(t->line, 1, (size_t)(o - t->line), t->f);
    /* append mode: every row reaches the OS at once (it survives the process
       being killed); it reaches the disk (fsync) at most once a second, so
       short points are not slowed down by the disk */
    if (ferror(t->f) || (t->append && (fflush(t->f) != 0 || sync_now(t)))) {
        t->err = io_errno();
        return errno = t->err, -1;
    }
    t->rows++;
    return 0;
}

enum { TAB_CHUNK = 1 << 16 }; /* bytes of text tab_write_rows gathers for one fwrite */

/* The chunk's n bytes (rows rows) to the file; 0, or −1 with t->err. */
static int put_chunk(tab_writer *t, size_t n, long rows)
{
    errno = 0;
    if (n && (fwrite(t->chunk, 1, n, t->f) != n || ferror(t->f))) {
        t->err = io_errno();
        return errno = t->err, -1;
    }
    t->rows += rows;
    return 0;
}

long tab_write_rows(tab_writer *t, const double *rows, long nrows)
{
    if (!t || nrows < 0 || (nrows > 0 && !rows)) return errno = EINVAL, -1;
    size_t room = (size_t)t->ncols * NF_G17_MAX; /* the longest row */
    if (!t->chunk && !t->append && !t->err) {
        t->chunk_size = room > TAB_CHUNK ? 2 * room : TAB_CHUNK;
        if (!(t->chunk = malloc(t->chunk_size))) t->chunk_size = 0;
    }
    if (!t->chunk) { /* append mode (each row flushed), or no memory for the chunk */
        for (long r = 0; r < nrows; r++)
            if (tab_row(t, rows + r * t->ncols)) return r;
        return nrows;
    }
    if (t->err) return errno = t->err, 0;
    long first = 0; /* the first row in the chunk */
    char *o = t->chunk;
    for (long r = 0; r < nrows; r++) {
        if ((size_t)(o - t->chunk) + room > t->chunk_size) {
            if (put_chunk(t, (size_t)(o - t->chunk), r - first)) return first;
            o = t->chunk, first = r;
        }
        o = row_text(t->ncols, rows + r * t->ncols, o);
    }
    return put_chunk(t, (size_t)(o - t->chunk), nrows - first) ? first : nrows;
}

long tab_rows(const tab_writer *t)
{
    return t ? t->rows : 0;
}

static int close_atomic(tab_writer *t, int ok, char *err, size_t n)
{
    if (ok && t->err) {
        outfile_close(&t->o, 0);
        return io_fail(err, n, t->err, "cannot write %s: %s", t->path, io_strerror(t->err));
    }
    if (outfile_close(&t->o, ok) != 0 && ok)
        return io_fail(err, n, errno, "cannot write %s: %s", t->path, io_strerror(errno));
    return 0;
}

static int close_append(tab_writer *t, int ok, char *err, size_t n)
{
    int e = t->err;
    errno = 0;
    if ((fflush(t->f) != 0 || fsync(fileno(t->f)) != 0) && !e) e = io_errno();
    if (fclose(t->f) != 0 && !e) e = io_errno();
    if (ok && e) return io_fail(err, n, e, "cannot write %s: %s", t->path, io_strerror(e));
    return 0;
}

int tab_close(tab_writer *t, int ok, char *err, size_t errsize)
{
    if (!t) return io_fail(err, errsize, EINVAL, "table: not open");
    int rc = t->append ? close_append(t, ok, err, errsize) : close_atomic(t, ok, err, errsize);
    writer_free(t);
    return rc;
}

/* --- append mode ----------------------------------------------------------- */

/* A line of exactly ncols numbers? */
static int check_row(char *line, int ncols)
{
    int k = 0;
    for (char *p = line; p;) {
        double v;
        if (++k > ncols || parse_number(csv_next(&p), &v) != 0) return -1;
    }
    return k == ncols ? 0 : -1;
}

/* Check an existing table against `header`: *keep is the length of its
   complete lines, *rows their data rows.  Returns 0; 1 when the file is an
   unfinished header (empty, say) to be written anew; −1 with a message. */
static int scan_table(const char *path, char *buf, size_t len, const char *header, int ncols,
                      size_t *keep, long *rows, char *err, size_t n)
{
    size_t hl = strlen(header);
    if (len < hl && !memchr(buf, '\n', len) && memcmp(buf, header, len) == 0) return 1;
    if (len < hl || memcmp(buf, header, hl) != 0)
        return io_fail(err, n, EINVAL, "cannot append to %s: its columns differ from this table's",
                       path);
    size_t end = len;
    while (buf[end - 1] != '\n') end--; /* stops at the header's '\n' at the latest */
    *keep = end;
    *rows = 0;
    for (char *line = buf + hl, *nl; line < buf + end; line = nl + 1) {
        nl = memchr(line, '\n', (size_t)(buf + end - line));
        if (cut_line(line, nl) != 0 || check_row(line, ncols) != 0)
            return io_fail(err, n, EINVAL,
                           "cannot append to %s: line %ld is not a row of %d numbers", path,
                           *rows + 2, ncols);
        (*rows)++;
    }
    return 0;
}

/* A new table holding only the header, written atomically. */
static int create_table(const char *path, const char *header, char *err, size_t n)
{
    outfile o;
    if (outfile_open(&o, path) != 0)
        return io_fail(err, n, errno, "cannot write %s: %s", path, io_strerror(errno));
    errno = 0;
    int ok = fputs(header, o.f) != EOF;
    int e = io_errno();
    if (outfile_close(&o, ok) != 0 || !ok) {
        e = ok ? errno : e;
        return io_fail(err, n, e, "cannot write %s: %s", path, io_strerror(e));
    }
    return 0;
}

/* Make `path` a table with this header and complete lines only (cutting a
   torn last line), and count its data rows. */
static int prepare_append(const char *path, const char *header, int ncols, long *rows, char *err,
                          size_t n)
{
    *rows = 0;
    int fd = open(path, O_RDWR);
    if (fd < 0 && errno == ENOENT) return create_table(path, header, err, n);
    if (fd < 0) return io_fail(err, n, errno, "cannot open %s: %s", path, io_strerror(errno));
    char *buf;
    size_t len, keep = 0;
    if (read_all(fd, &buf, &len) != 0) {
        int e = errno;
        close(fd);
        return io_fail(err, n, e, "cannot read %s: %s", path, io_strerror(e));
    }
    int rc = scan_table(path, buf, len, header, ncols, &keep, rows, err, n);
    free(buf);
    if (rc == 0 && keep < len && (ftruncate(fd, (off_t)keep) != 0 || fsync(fd) != 0))
        rc = io_fail(err, n, errno, "cannot truncate %s: %s", path, io_strerror(errno));
    close(fd);
    if (rc == 1) rc = create_table(path, header, err, n);
    return rc;
}

tab_writer *tab_open_append(const char *path, int ncols, const char *const *names,
                            const char *const *units, long *rows_present, char *err, size_t errsize)
{
    char *header = header_line(path, ncols, names, units, err, errsize);
    long rows = 0;
    tab_writer *t = NULL;
    if (header && prepare_append(path, header, ncols, &rows, err, errsize) == 0)
        t = writer_new(path, ncols, 1, err, errsize);
    free(header);
    if (t && !(t->f = fopen(path, "a"))) {
        io_fail(err, errsize, errno, "cannot append to %s: %s", path, io_strerror(errno));
        writer_free(t);
        t = NULL;
    }
    if (t && rows_present) *rows_present = rows;
    return t;
}

char *tab_name(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (!s) return NULL;
    va_start(ap, fmt);
    vsnprintf(s, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return s;
}

/* --- reading --------------------------------------------------------------- */

/* The unit of a header cell "name [unit]", cut off in place (NULL: none). */
static char *cut_unit(char *cell)
{
    size_t n = strlen(cell);
    char *open = n > 3 && cell[n - 1] == ']' ? strrchr(cell, '[') : NULL;
    if (!open || open == cell || open[-1] != ' ') return NULL;
    open[-1] = '\0';
    cell[n - 1] = '\0';
    return open + 1;
}

/* Index of column `name` in a header line (first match) or −1; *ncols. */
static int find_column(char *header, const char *name, int *ncols)
{
    int col = -1, k = 0;
    for (char *p = header; p; k++) {
        char *cell = csv_next(&p);
        cut_unit(cell);
        if (strcmp(cell, name) == 0 && col < 0) col = k;
    }
    *ncols = k;
    return col;
}

/* Field `col` of a line of ncols fields: 0, 1 (field count), 2 (not a number). */
static int row_field(char *line, int col, int ncols, double *v)
{
    int k = 0, bad = 0;
    for (char *p = line; p; k++) {
        char *f = csv_next(&p);
        if (k == col && parse_number(f, v) != 0) bad = 2;
    }
    return k != ncols ? 1 : bad;
}

static int push(double **v, long *n, long *cap, double x)
{
    if (*n == *cap) {
        long nc = *cap ? 2 * *cap : 64;
        double *nv =
            (size_t)nc < ((size_t)-1) / sizeof *nv ? realloc(*v, (size_t)nc * sizeof *nv) : NULL;
        if (!nv) return -1;
        *v = nv;
        *cap = nc;
    }
    (*v)[(*n)++] = x;
    return 0;
}

static int read_column(const char *path, char *buf, size_t len, const char *name, double **values,
                       long *n, char *err, size_t errsize)
{
    char *end = buf + len, *nl = memchr(buf, '\n', len);
    int ncols, col;
    if (!nl || cut_line(buf, nl) != 0)
        return io_fail(err, errsize, EINVAL, "%s: no header line", path);
    if ((col = find_column(buf, name, &ncols)) < 0)
        return io_fail(err, errsize, EINVAL, "%s: no column \"%s\"", path, name);
    long cap = 0, lineno = 2;
    for (char *line = nl + 1; (nl = memchr(line, '\n', (size_t)(end - line))); line = nl + 1) {
        double v = 0;
        int bad = cut_line(line, nl) != 0 ? 1 : row_field(line, col, ncols, &v);
        if (bad)
            return io_fail(err, errsize, EINVAL,
                           bad == 1 ? "%s:%ld: not a row of the table's %d columns"
                                    : "%s:%ld: no number in column %d",
                           path, lineno, bad == 1 ? ncols : col + 1);
        if (push(values, n, &cap, v) != 0)
            return io_fail(err, errsize, ENOMEM, "cannot read %s: out of memory", path);
        lineno++;
    }
    return 0;
}

/* A whole file into *buf (NUL-terminated, the caller frees); 0 or −1. */
static int read_file(const char *path, char **buf, size_t *len, char *err, size_t errsize)
{
    int fd = open(path, O_RDONLY);
    if (fd < 0 || read_all(fd, buf, len) != 0) {
        int e = errno;
        if (fd >= 0) close(fd);
        return io_fail(err, errsize, e, "cannot read %s: %s", path, io_strerror(e));
    }
    close(fd);
    return 0;
}

int tab_read_column(const char *path, const char *name, double **values, long *n, char *err,
                    size_t errsize)
{
    *values = NULL;
    *n = 0;
    char *buf;
    size_t len;
    if (read_file(path, &buf, &len, err, errsize)) return -1;
    int rc = read_column(path, buf, len, name, values, n, err, errsize);
    free(buf);
    if (rc != 0) {
        free(*values);
        *values = NULL;
        *n = 0;
    }
    return rc;
}

void tab_header_free(char **names, char **units, int ncols)
{
    for (int i = 0; i < ncols; i++) {
        if (names) free(names[i]);
        if (units) free(units[i]);
    }
    free(names), free(units);
}

/* The cells of a header line (cut in place) into names and units. */
static int split_header(char *line, char **names, char **units, int ncols)
{
    char *p = line;
    for (int k = 0; k < ncols; k++) {
        char *cell = csv_next(&p), *unit = cut_unit(cell);
        if (!(names[k] = strdup(cell))) return -1;
        if (units && unit && !(units[k] = strdup(unit))) return -1;
    }
    return 0;
}

int tab_read_header(const char *path, char ***names, char ***units, int *ncols, char *err,
                    size_t errsize)
{
    *names = NULL;
    if (units) *units = NULL;
    *ncols = 0;
    char *buf;
    size_t len;
    if (read_file(path, &buf, &len, err, errsize)) return -1;
    char *nl = memchr(buf, '\n', len);
    if (!nl || cut_line(buf, nl) != 0) {
        free(buf);
        return io_fail(err, errsize, EINVAL, "%s: no header line", path);
    }
    int n = 1;
    for (const char *c = buf; *c; c++) n += *c == ','; /* an upper bound: quoted commas */
    char **nm = calloc((size_t)n, sizeof *nm), **un = units ? calloc((size_t)n, sizeof *un) : NULL;
    int k = 0;
    char *copy = nm && (un || !units) ? strdup(buf) : NULL;
    for (char *p = copy; p; k++) csv_next(&p); /* the real count */
    int rc = copy && split_header(buf, nm, un, k) == 0
                 ? 0
                 : io_fail(err, errsize, ENOMEM, "cannot read %s: out of memory", path);
    free(copy), free(buf);
    if (rc != 0) {
        tab_header_free(nm, un, n);
        return rc;
    }
    *names = nm;
    if (units) *units = un;
    *ncols = k;
    return 0;
}
