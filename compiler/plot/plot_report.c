/*
 * plot_report.c — report.html (plot_report.h).
 */
#include "compiler/plot/plot_report.h"

#include "runtime/io/outfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_TABLE_ROWS = 60 };

struct plot_report {
    char *dir, *model;
    FILE *body; /* the page's sections, in memory */
    char *buf;
    size_t len;
    char section[256]; /* the analysis whose section is open */
    char hash[64], version[64], model_path[1024];
    int figures, tables;
};

static void html(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

plot_report *plot_report_open(const char *dir, const char *model)
{
    plot_report *r = calloc(1, sizeof *r);
    if (!r) return NULL;
    r->dir = strdup(dir);
    r->model = strdup(model);
    r->body = open_memstream(&r->buf, &r->len);
    if (!r->dir || !r->model || !r->body) {
        if (r->body) fclose(r->body);
        free(r->buf);
        free(r->dir);
        free(r->model);
        free(r);
        return NULL;
    }
    return r;
}

static void open_section(plot_report *r, const char *analysis)
{
    if (!strcmp(r->section, analysis)) return;
    if (r->section[0]) fputs("</section>\n", r->body);
    snprintf(r->section, sizeof r->section, "%s", analysis);
    fputs("<section>\n<h2>", r->body);
    html(r->body, analysis);
    fputs("</h2>\n", r->body);
}

static void base64(FILE *out, const unsigned char *p, size_t n)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)p[i] << 16;
        if (i + 1 < n) v |= (unsigned)p[i + 1] << 8;
        if (i + 2 < n) v |= p[i + 2];
        fputc(digits[v >> 18 & 63], out);
        fputc(digits[v >> 12 & 63], out);
        fputc(i + 1 < n ? digits[v >> 6 & 63] : '=', out);
        fputc(i + 2 < n ? digits[v & 63] : '=', out);
    }
}

void plot_report_figure(plot_report *r, const char *analysis, const char *plots,
                        const plot_fig *fig)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.svg", plots, fig->name);
    FILE *f = fopen(path, "rb");
    if (!f) return;
    unsigned char *data = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n == cap) {
            cap = cap ? 2 * cap : 1 << 16;
            unsigned char *g = realloc(data, cap);
            if (!g) break;
            data = g;
        }
        size_t got = fread(data + n, 1, cap - n, f);
        if (!got) break;
        n += got;
    }
    fclose(f);
    open_section(r, analysis);
    fputs("<figure>\n<img alt=\"", r->body);
    html(r->body, fig->title);
    fputs("\" src=\"data:image/svg+xml;base64,", r->body);
    base64(r->body, data, n);
    fputs("\">\n<figcaption>", r->body);
    html(r->body, fig->title);
    fputs("</figcaption>\n</figure>\n", r->body);
    free(data);
    r->figures++;
}

/* One CSV file as an HTML table (at most MAX_TABLE_ROWS rows). */
static void table(plot_report *r, const char *dir, const char *file, const char *caption)
{
    char path[4096], err[256];
    pcsv t;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    if (pcsv_read(path, MAX_TABLE_ROWS, &t, err, sizeof err)) return;
    fputs("<table>\n<caption>", r->body);
    html(r->body, caption);
    fputs(" (", r->body);
    html(r->body, file);
    fputs(")</caption>\n<tr>", r->body);
    for (int c = 0; c < t.ncols; c++) {
        fputs("<th>", r->body);
        html(r->body, pcsv_name(&t, c));
        fputs("</th>", r->body);
    }
    fputs("</tr>\n", r->body);
    for (long row = 0; row < t.nrows; row++) {
        fputs("<tr>", r->body);
        for (int c = 0; c < t.ncols; c++) {
            fputs("<td>", r->body);
            html(r->body, pcsv_cell(&t, row, c));
            fputs("</td>", r->body);
        }
        fputs("</tr>\n", r->body);
    }
    fputs("</table>\n", r->body);
    if (t.nrows == MAX_TABLE_ROWS)
        fprintf(r->body, "<p>The first %d rows; the whole table is %s.</p>\n", MAX_TABLE_ROWS,
                file);
    pcsv_free(&t);
    r->tables++;
}

void plot_report_tables(plot_report *r, const char *dir, const char *analysis)
{
    static const struct {
        const char *file, *caption;
    } tables[] = {{"modes.csv", "Modes"},
                  {"critical_speeds.csv", "Critical speeds"},
                  {"sweep.csv", "Sweep points"}};
    open_section(r, analysis);
    for (int i = 0; plot_summaries[i]; i++) {
        char path[4096], status[64], error[512];
        snprintf(path, sizeof path, "%s/%s", dir, plot_summaries[i]);
        plot_json_string(path, "status", status, sizeof status);
        plot_json_string(path, "error", error, sizeof error);
        if (!r->hash[0]) {
            plot_json_string(path, "model_hash", r->hash, sizeof r->hash);
            plot_json_string(path, "whirl_version", r->version, sizeof r->version);
            plot_json_string(path, "model", r->model_path, sizeof r->model_path);
        }
        if (status[0]) {
            fputs("<p class=\"status\">status: ", r->body);
            html(r->body, status);
            if (error[0]) {
                fputs(" — ", r->body);
                html(r->body, error);
            }
            fputs("</p>\n", r->body);
        }
    }
    for (size_t i = 0; i < sizeof tables / sizeof tables[0]; i++)
        table(r, dir, tables[i].file, tables[i].caption);
}

static const char style[] =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
    "figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}"
    "figcaption{font-size:90%;color:#555}"
    "table{border-collapse:collapse;margin:1em 0;font-size:85%}"
    "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
    "caption{text-align:left;font-weight:bold}";

int plot_report_close(plot_report *r, int ok, char *path, size_t size)
{
    if (r->section[0]) fputs("</section>\n", r->body);
    int rc = fclose(r->body) != 0 ? -1 : 0, e = ENOMEM;
    snprintf(path, size, "%s/report.html", r->dir);
    outfile o;
    if (ok && rc == 0 && outfile_open(&o, path) == 0) {
        FILE *f = o.f;
        fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>", f);
        html(f, r->model);
        fputs(" — whirl report</title>\n<style>", f);
        fputs(style, f);
        fputs("</style>\n</head>\n<body>\n<h1>", f);
        html(f, r->model);
        fputs("</h1>\n<p class=\"meta\">model ", f);
        html(f, r->model_path[0] ? r->model_path : r->model);
        fputs(", hash <code class=\"hash\">", f);
        html(f, r->hash);
        fputs("</code>, whirl ", f);
        html(f, r->version[0] ? r->version : WHIRL_VERSION);
        fprintf(f, "; %d figures, %d tables</p>\n", r->figures, r->tables);
        fwrite(r->buf, 1, r->len, f);
        fputs("</body>\n</html>\n", f);
        rc = outfile_close(&o, 1);
        e = errno;
    } else if (ok) {
        rc = -1;
        e = errno ? errno : ENOMEM;
    }
    free(r->buf);
    free(r->dir);
    free(r->model);
    free(r);
    if (rc) errno = e;
    return rc;
}
