/*
 * diag.c — collecting and printing diagnostics with a source excerpt and caret.
 */
#include "runtime/base/diag.h"

#include <stdlib.h>
#include <string.h>

enum { DEFAULT_MAX_ERRORS = 100 };

void diag_init(diag_ctx *d, const char *path, const char *text, size_t len)
{
    memset(d, 0, sizeof *d);
    d->path = path;
    d->text = text;
    d->len = len;
    d->max_errors = DEFAULT_MAX_ERRORS;
    d->last_primary = -1;
}

void diag_free(diag_ctx *d)
{
    for (int i = 0; i < d->n; i++) free(d->entries[i].msg);
    free(d->entries);
    d->entries = NULL;
    d->n = d->cap = 0;
}

src_loc diag_noloc(void)
{
    src_loc l = {0, 0, 0, 0};
    return l;
}

void diag_oom(diag_ctx *d)
{
    if (d->oom) return;
    d->oom = 1;
    d->nerrors++;
}

/* The formatted message, or NULL when out of memory. */
static char *format(const char *fmt, va_list ap)
{
    va_list copy;
    va_copy(copy, ap);
    int need = vsnprintf(NULL, 0, fmt, copy);
    va_end(copy);
    if (need < 0) need = 0;
    char *msg = malloc((size_t)need + 1);
    if (msg) vsnprintf(msg, (size_t)need + 1, fmt, ap);
    return msg;
}

void diag_vadd(diag_ctx *d, diag_level level, src_loc loc, const char *fmt, va_list ap)
{
    if (d->oom) return; /* what follows is most likely a consequence */
    if (level == DIAG_ERROR && d->nerrors >= d->max_errors) {
        d->nerrors++; /* counted for "too many errors", not kept */
        d->last_primary = -1;
        return;
    }
    if (level == DIAG_WARNING && d->nwarnings >= d->max_errors) {
        d->nwarnings++; /* as many as errors are kept: printing them is not free */
        d->last_primary = -1;
        return;
    }
    if (level == DIAG_NOTE && d->last_primary < 0) return; /* its owner was dropped */
    if (d->n == d->cap) {
        int cap = d->cap ? d->cap * 2 : 16;
        diag_entry *e = realloc(d->entries, (size_t)cap * sizeof *e);
        if (!e) {
            diag_oom(d);
            return;
        }
        d->entries = e;
        d->cap = cap;
    }
    char *msg = format(fmt, ap);
    if (!msg) {
        diag_oom(d);
        return;
    }
    if (level == DIAG_ERROR) d->nerrors++;
    if (level == DIAG_WARNING) d->nwarnings++;
    diag_entry *e = &d->entries[d->n];
    e->level = level;
    e->loc = loc;
    e->msg = msg;
    e->order = d->n;
    e->parent = level == DIAG_NOTE ? d->last_primary : -1;
    if (level != DIAG_NOTE) d->last_primary = d->n;
    d->n++;
}

#define DEFINE_DIAG(fn, level)                                                                     \
    void fn(diag_ctx *d, src_loc loc, const char *fmt, ...)                                        \
    {                                                                                              \
        va_list ap;                                                                                \
        va_start(ap, fmt);                                                                         \
        diag_vadd(d, level, loc, fmt, ap);                                                         \
        va_end(ap);                                                                                \
    }
DEFINE_DIAG(diag_error, DIAG_ERROR)
DEFINE_DIAG(diag_warning, DIAG_WARNING)
DEFINE_DIAG(diag_note, DIAG_NOTE)

/* Start of line `line` (1-based) in the text, or NULL. */
static const char *line_start(const diag_ctx *d, int line, size_t *len)
{
    if (!d->text || line <= 0) return NULL;
    const char *p = d->text, *end = d->text + d->len;
    for (int l = 1; l < line; l++) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        if (!nl) return NULL;
        p = nl + 1;
    }
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    *len = (size_t)((nl ? nl : end) - p);
    if (*len && p[*len - 1] == '\r') (*len)--;
    return p;
}

enum { EXCERPT_WIDTH = 120 };

/* Print the source line and a caret under columns [col, end_col].  A long
   line is cut to a window around the caret, marked with "...". */
static void print_excerpt(const diag_ctx *d, const diag_entry *e, FILE *out)
{
    size_t len;
    const char *src = line_start(d, e->loc.line, &len);
    if (!src) return;
    size_t col = e->loc.col > 0 ? (size_t)e->loc.col - 1 : 0; /* 0-based */
    size_t last =
        e->loc.end_line == e->loc.line && e->loc.end_col > 0 ? (size_t)e->loc.end_col - 1 : col;
    if (last < col) last = col;
    size_t from = 0, to = len;
    if (len > EXCERPT_WIDTH) {
        from = col > EXCERPT_WIDTH / 3 ? col - EXCERPT_WIDTH / 3 : 0;
        to = from + EXCERPT_WIDTH < len ? from + EXCERPT_WIDTH : len;
        while (from > 0 && ((unsigned char)src[from] & 0xC0) == 0x80) from--; /* UTF-8 start */
    }
    /* the caret may sit one past the shown text (an error at the end of a line) */
    if (col > to) col = to;
    if (last > to) last = to;
    if (last < col) last = col;
    const char *pre = from > 0 ? "..." : "", *post = to < len ? "..." : "";
    fprintf(out, "%5d | %s", e->loc.line, pre);
    for (size_t i = from; i < to; i++) {
        unsigned char c = (unsigned char)src[i];
        fputc(c < 0x20 && c != '\t' ? ' ' : c, out);
    }
    fprintf(out, "%s\n      | %s", post, from > 0 ? "   " : "");
    for (size_t i = from; i <= last && i < to + 1; i++) {
        unsigned char ch = i < len ? (unsigned char)src[i] : ' ';
        if ((ch & 0xC0) == 0x80) continue; /* UTF-8 continuation: no column of its own */
        if (i < col)
            fputc(ch == '\t' ? '\t' : ' ', out);
        else
            fputc(i == col ? '^' : '~', out);
    }
    fputc('\n', out);
}

static const char *level_name(diag_level l)
{
    return l == DIAG_ERROR ? "error" : l == DIAG_WARNING ? "warning" : "note";
}

static int compare_loc(const diag_entry *a, const diag_entry *b)
{
    if (a->loc.line != b->loc.line) return a->loc.line < b->loc.line ? -1 : 1;
    if (a->loc.col != b->loc.col) return a->loc.col < b->loc.col ? -1 : 1;
    return a->order < b->order ? -1 : a->order > b->order;
}

static int compare_primary(const void *pa, const void *pb)
{
    return compare_loc(*(const diag_entry *const *)pa, *(const diag_entry *const *)pb);
}

static void print_one(const diag_ctx *d, const diag_entry *e, FILE *out)
{
    if (e->loc.line > 0)
        fprintf(out, "%s:%d:%d: %s: %s\n", d->path, e->loc.line, e->loc.col, level_name(e->level),
                e->msg);
    else
        fprintf(out, "%s: %s: %s\n", d->path, level_name(e->level), e->msg);
    print_excerpt(d, e, out);
}

/* An error or warning, then its notes. */
static void print_with_notes(const diag_ctx *d, const diag_entry *e, FILE *out)
{
    print_one(d, e, out);
    for (int j = 0; j < d->n; j++)
        if (d->entries[j].level == DIAG_NOTE && d->entries[j].parent == e->order)
            print_one(d, &d->entries[j], out);
}

void diag_print(const diag_ctx *d, FILE *out)
{
    const diag_entry **prim = malloc((size_t)(d->n ? d->n : 1) * sizeof *prim);
    if (prim) {
        int np = 0;
        for (int i = 0; i < d->n; i++)
            if (d->entries[i].level != DIAG_NOTE) prim[np++] = &d->entries[i];
        qsort(prim, (size_t)np, sizeof *prim, compare_primary);
        for (int i = 0; i < np; i++) print_with_notes(d, prim[i], out);
        free(prim);
    } else { /* no memory to sort: in the order issued */
        for (int i = 0; i < d->n; i++)
            if (d->entries[i].level != DIAG_NOTE) print_with_notes(d, &d->entries[i], out);
    }
    if (d->nwarnings > d->max_errors)
        fprintf(out, "%s: warning: %d more warnings not shown\n", d->path,
                d->nwarnings - d->max_errors);
    if (d->nerrors > d->max_errors)
        fprintf(out, "%s: error: too many errors (%d); stopped after %d\n", d->path, d->nerrors,
                d->max_errors);
    if (d->oom) fprintf(out, "%s: error: out of memory\n", d->path);
}
