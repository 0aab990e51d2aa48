/*
 * plot_fig.c — collecting figures and the helpers of their writers
 * (plot_fig.h).
 */
#include "compiler/plot/plot_fig.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Is kind among the comma-separated list what (NULL: everything)? */
static int wanted(const char *what, const char *kind)
{
    if (!what) return 1;
    size_t n = strlen(kind);
    for (const char *s = what; *s;) {
        size_t len = strcspn(s, ",");
        if (len == n && !strncmp(s, kind, n)) return 1;
        s += len;
        if (*s == ',') s++;
    }
    return 0;
}

const char *const plot_summaries[] = {
    "modes.json",  "campbell.json", "unbalance.json",    "transient.json",
    "sweep.json",  "spectrum.json", "waterfall.json",    "bifurcation.json",
    "static.json", "frf.json",      "critical_map.json", "stability.json",
    NULL};

FILE *fig_begin(fig_writer *w, plot_figs *figs, const plot_folder *pf, const char *kind,
                const char *name, const char *what)
{
    memset(w, 0, sizeof *w);
    if (!wanted(figs->what, kind)) return NULL;
    snprintf(w->fig.name, sizeof w->fig.name, "%s", name);
    snprintf(w->fig.kind, sizeof w->fig.kind, "%s", kind);
    snprintf(w->fig.title, sizeof w->fig.title, "%s — %s: %s", pf->model, pf->analysis, what);
    w->f = open_memstream(&w->buf, &w->len);
    if (!w->f) {
        figs->failed = 1;
        return NULL;
    }
    fputs("set datafile separator ','\nset termoption noenhanced\nset grid\n", w->f);
    fputs("set title ", w->f);
    gp_str(w->f, w->fig.title);
    fputc('\n', w->f);
    return w->f;
}

void fig_end(fig_writer *w, plot_figs *figs, int curves)
{
    if (!w->f) return;
    int bad = fclose(w->f) != 0 || !w->buf;
    w->f = NULL;
    if (!bad && figs->n == figs->cap) {
        int cap = figs->cap ? 2 * figs->cap : 16;
        plot_fig *v = realloc(figs->v, (size_t)cap * sizeof *v);
        if (v) figs->v = v, figs->cap = cap;
        bad = !v;
    }
    if (bad) {
        free(w->buf);
        figs->failed = 1;
        return;
    }
    w->fig.body = w->buf;
    w->fig.curves = curves;
    figs->v[figs->n++] = w->fig;
}

void gp_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fputc('\\', f);
        if (*s == '\n') {
            fputs("\\n", f);
            continue;
        }
        fputc(*s, f);
    }
    fputc('"', f);
}

void plot_path(char *buf, size_t size, const char *dir, const char *file)
{
    snprintf(buf, size, "%s/%s", dir, file);
}

int plot_has(const char *dir, const char *file)
{
    char path[4096];
    struct stat st;
    plot_path(path, sizeof path, dir, file);
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* The string member key of a JSON summary's text (the first one), into
   out; "" when absent.  The summaries whirl writes put their metadata
   first, one member a line (runtime/io/runinfo.h). */
/* The JSON string at at (just past its opening quote), unescaped into out. */
static void json_copy(const char *at, char *out, size_t size)
{
    size_t k = 0;
    for (; *at && *at != '"' && k + 1 < size; at++) {
        if (*at == '\\' && at[1]) at++;
        out[k++] = *at;
    }
    out[k] = '\0';
}

/* The start of a summary's metadata (its first 8 KiB) into text. */
static int json_head(const char *path, char *text, size_t size)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    size_t n = fread(text, 1, size - 1, f);
    fclose(f);
    text[n] = '\0';
    return 0;
}

void plot_json_string(const char *path, const char *key, char *out, size_t size)
{
    out[0] = '\0';
    char text[8192], want[80];
    if (json_head(path, text, sizeof text)) return;
    snprintf(want, sizeof want, "\"%s\": \"", key);
    char *at = strstr(text, want);
    if (at) json_copy(at + strlen(want), out, size);
}

/* The whole of a file, NUL-terminated (free it), or NULL. */
static char *json_all(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    size_t n = 0, cap = 0;
    char *text = NULL;
    for (;;) {
        if (n + 4097 > cap) {
            char *t = realloc(text, cap = 2 * cap + 8192);
            if (!t) break;
            text = t;
        }
        size_t got = fread(text + n, 1, cap - n - 1, f);
        if (got == 0) break;
        n += got;
    }
    fclose(f);
    if (text) text[n] = '\0';
    return text;
}

/* The number after `"key": ` from at (NAN when absent), and where it ends. */
static double json_number_after(const char *at, const char *key, const char **end)
{
    char want[80];
    snprintf(want, sizeof want, "\"%s\": ", key);
    const char *p = strstr(at, want);
    if (!p) return *end = at, NAN;
    p += strlen(want);
    if (*p == '[') p++;
    char *e;
    double v = strtod(p, &e);
    *end = e;
    return e == p ? NAN : v;
}

int plot_json_rub(const char *path, int k, char *station, size_t size, double *clearance,
                  double *dx, double *dy)
{
    char *text = json_all(path);
    if (!text) return -1;
    const char *at = strstr(text, "\"rubs\": [");
    for (int i = 0; at && i <= k; i++) at = strstr(at + 1, "\"station\": \"");
    int rc = -1;
    if (at) {
        json_copy(at + strlen("\"station\": \""), station, size);
        const char *e;
        *clearance = json_number_after(at, "clearance_m", &e);
        *dx = json_number_after(e, "offset_m", &e);
        while (*e == ',' || *e == ' ' || *e == '\n') e++;
        char *e2;
        *dy = strtod(e, &e2);
        rc = isfinite(*clearance) && isfinite(*dx) && e2 != e ? 0 : -1;
    }
    free(text);
    return rc;
}

void plot_json_list_item(const char *path, const char *key, int k, char *out, size_t size)
{
    out[0] = '\0';
    char text[8192], want[80];
    if (json_head(path, text, sizeof text)) return;
    snprintf(want, sizeof want, "\"%s\": [", key);
    char *at = strstr(text, want);
    if (!at) return;
    at += strlen(want);
    for (int i = 0; at && *at && *at != ']'; i++) {
        at = strchr(at, '"'); /* names hold no quote: the checker's identifiers */
        if (!at) return;
        if (i == k) {
            json_copy(at + 1, out, size);
            return;
        }
        at = strchr(at + 1, '"');
        if (at) at++;
        while (at && (*at == ',' || *at == ' ')) at++;
    }
}
