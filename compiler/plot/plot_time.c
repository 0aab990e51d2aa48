/*
 * plot_time.c — figures of the time-domain analyses: transient time
 * histories and orbits, steady-state spectra and orbits, run-up
 * waterfalls and order tracks, and sweeps (amplitude against the swept
 * value, bifurcation diagrams).
 */
#include "compiler/plot/plot_fig.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_PANELS = 6, MAX_GROUPS = 64 };

/* A probe's columns: the name before the last '.', and its columns. */
typedef struct group {
    char name[256];
    int first, n; /* columns first .. first + n − 1 */
    int x, y;     /* a station's displacement columns, or −1 */
    int fx, fy;   /* an element's or a bearing's lateral force columns, or −1 */
} group;

/* Group the columns after column `skip` by probe name. */
static int groups_of(const pcsv *t, int from, group *g, int max)
{
    int n = 0;
    for (int c = from; c < t->ncols; c++) {
        const char *name = pcsv_name(t, c), *dot = strrchr(name, '.');
        int len = dot ? (int)(dot - name) : (int)strlen(name);
        if (n == 0 || strncmp(g[n - 1].name, name, (size_t)len) || g[n - 1].name[len]) {
            if (n == max) break;
            snprintf(g[n].name, sizeof g[n].name, "%.*s", len, name);
            g[n].first = c, g[n].n = 0, g[n].x = g[n].y = g[n].fx = g[n].fy = -1;
            n++;
        }
        g[n - 1].n++;
        if (dot && !strcmp(dot, ".x")) g[n - 1].x = c;
        if (dot && !strcmp(dot, ".y")) g[n - 1].y = c;
        if (dot && !strcmp(dot, ".fx")) g[n - 1].fx = c;
        if (dot && !strcmp(dot, ".fy")) g[n - 1].fy = c;
    }
    return n;
}

/* Is the column a force (N): an element's fn, ft, fx, fy, fr? */
static int is_force(const char *name)
{
    const char *dot = strrchr(name, '.');
    return dot && (!strcmp(dot, ".fn") || !strcmp(dot, ".ft") || !strcmp(dot, ".fx") ||
                   !strcmp(dot, ".fy") || !strcmp(dot, ".fr"));
}

/* One orbit figure per station of file (columns x, y) and per recorded
   force (f_x, f_y: the force's orbit, what a support transmits), rows from
   `from`; a station's with the clearance circle of each rub that acts there
   (centre the stator's offset, radius the clearance) when the summary
   (NULL: none) lists rubs. */
static void orbits(const plot_folder *pf, plot_figs *figs, const char *file, const pcsv *t,
                   const group *g, int ng, long from, const char *span, const char *summary)
{
    for (int i = 0, drawn = 0; i < ng && drawn < MAX_PANELS; i++) {
        int station = g[i].x >= 0 && g[i].y >= 0, force = !station && g[i].fx >= 0 && g[i].fy >= 0;
        if (!station && !force) continue;
        char name[96], what[320];
        snprintf(name, sizeof name, "orbit-%s", g[i].name);
        snprintf(what, sizeof what, "%s %s%s", station ? "orbit of" : "orbit of the force of",
                 g[i].name, span);
        fig_writer w;
        FILE *f = fig_begin(&w, figs, pf, "orbit", name, what);
        if (!f) continue;
        drawn++;
        fprintf(f, "set size ratio -1\nset xlabel \"%s\"\nset ylabel \"%s\"\nunset key\n",
                station ? "x [m]" : "f_x [N]", station ? "y [m]" : "f_y [N]");
        fprintf(f, "plot '../%s' skip %ld using %d:%d with lines lw 1 lc rgb '#1f5fbf' ", file,
                1 + from, (station ? g[i].x : g[i].fx) + 1, (station ? g[i].y : g[i].fy) + 1);
        fputs("title ", f);
        gp_str(f, g[i].name);
        int curves = 1;
        char st[256];
        double c, dx, dy;
        for (int k = 0;
             station && summary && !plot_json_rub(summary, k, st, sizeof st, &c, &dx, &dy); k++) {
            if (strcmp(st, g[i].name)) continue;
            /* the clearance circle, parametric in gnuplot's sample variable */
            fprintf(f,
                    ", [t=0:2*pi] '+' using (%.17g + %.17g*cos($1)):(%.17g + %.17g*sin($1)) "
                    "with lines dt 2 lc rgb '#bf1f1f' title 'clearance'",
                    dx, c, dy, c);
            curves++;
        }
        fputc('\n', f);
        (void)t;
        fig_end(&w, figs, curves);
    }
}

/* The data rows of a table whose first column is time, and the times of
   row rows / 2 and of the last row.  0, or −1 when it cannot be read. */
static int time_span(const char *path, long *rows, double *t_mid, double *t_end)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    char *line = NULL;
    size_t cap = 0;
    long n = -1;
    ssize_t got;
    while ((got = getline(&line, &cap, f)) > 0)
        if (line[got - 1] == '\n') n++;
    *rows = n;
    *t_mid = *t_end = NAN;
    rewind(f);
    for (long r = -1; (got = getline(&line, &cap, f)) > 0 && line[got - 1] == '\n'; r++) {
        if (r == n / 2) *t_mid = strtod(line, NULL);
        if (r == n - 1) *t_end = strtod(line, NULL);
    }
    free(line);
    fclose(f);
    return n >= 0 ? 0 : -1;
}

void plot_transient(const plot_folder *pf, plot_figs *figs)
{
    char path[4096], err[256];
    pcsv t;
    plot_path(path, sizeof path, pf->dir, "transient.csv");
    if (pcsv_read(path, 0, &t, err, sizeof err) || pcsv_col(&t, "t") != 0) {
        pcsv_free(&t);
        return;
    }
    group g[MAX_GROUPS];
    int ng = groups_of(&t, 1, g, MAX_GROUPS), panels = 0;
    for (int i = 0; i < ng; i++) {
        int forces = 0;
        for (int c = g[i].first; c < g[i].first + g[i].n; c++) forces += is_force(pcsv_name(&t, c));
        if ((g[i].x >= 0 || forces) && panels < MAX_PANELS) panels++;
    }
    fig_writer w;
    FILE *f = panels ? fig_begin(&w, figs, pf, "time", "time", "time histories") : NULL;
    if (f) {
        int curves = 0, drawn = 0;
        fprintf(f, "set multiplot layout %d,1 title ", panels);
        gp_str(f, w.fig.title);
        fputs("\nunset title\nset key outside right font \",8\"\n", f);
        for (int i = 0; i < ng && drawn < panels; i++) {
            int station = g[i].x >= 0, any = 0;
            for (int c = g[i].first; c < g[i].first + g[i].n; c++)
                any |= is_force(pcsv_name(&t, c));
            if (!station && !any) continue;
            drawn++;
            fprintf(f, "set xlabel %s\nset ylabel %s\nplot \\\n",
                    drawn == panels ? "\"t [s]\"" : "\"\"",
                    station ? "\"displacement [m]\"" : "\"force [N]\"");
            int k = 0;
            for (int c = g[i].first; c < g[i].first + g[i].n; c++) {
                int take = station ? (c == g[i].x || c == g[i].y) : is_force(pcsv_name(&t, c));
                if (!take) continue;
                fprintf(f, "%s'../transient.csv' skip 1 using 1:%d with lines lw 1 title ",
                        k++ ? ", \\\n  " : "  ", c + 1);
                gp_str(f, pcsv_name(&t, c));
                curves++;
            }
            fputc('\n', f);
        }
        fputs("unset multiplot\n", f);
        fig_end(&w, figs, curves);
    }
    /* the orbits over the second half of the run, past most of the start */
    long rows;
    double t_mid, t_end;
    plot_path(path, sizeof path, pf->dir, "transient.csv");
    if (time_span(path, &rows, &t_mid, &t_end) == 0 && rows > 1) {
        char span[96], summary[4096];
        plot_path(summary, sizeof summary, pf->dir, "transient.json");
        snprintf(span, sizeof span, ", t = %.4g s to %.4g s", t_mid, t_end);
        orbits(pf, figs, "transient.csv", &t, g, ng, rows / 2, span, summary);
    }
    pcsv_free(&t);
}

/* The first column of a table's last row (the highest frequency of a
   spectrum), NaN when it has none. */
static double last_frequency(const char *path)
{
    long rows;
    double mid, end;
    return time_span(path, &rows, &mid, &end) == 0 ? end : NAN;
}

/* Whether a column of unit (NULL: any) among columns first .. last holds a
   positive value anywhere in path (a log axis needs one: a centred,
   balanced rotor's spectrum is exactly zero).  Unreadable: assumed so. */
static int any_positive(const char *path, int first, int last, const char *unit)
{
    pcsv t;
    char err[256];
    if (pcsv_read(path, LONG_MAX, &t, err, sizeof err)) return pcsv_free(&t), 1;
    int any = 0;
    for (int c = first; c < t.ncols && c <= last && !any; c++)
        if (!unit || !strcmp(pcsv_unit(&t, c), unit))
            for (long r = 0; r < t.nrows && !any; r++) any = pcsv_num(&t, r, c) > 0;
    pcsv_free(&t);
    return any;
}

/* The spectrum figure of the signals of spectrum.csv in unit (m: the
   stations' motion, N: the forces, rad/s: the speed probes), named name. */
static void spectrum_figure(const plot_folder *pf, plot_figs *figs, const pcsv *t, const char *path,
                            int first_signal, const char *unit, const char *name, const char *what)
{
    int any = 0;
    for (int c = first_signal; c < t->ncols; c++) any |= !strcmp(pcsv_unit(t, c), unit);
    fig_writer w;
    FILE *f = any ? fig_begin(&w, figs, pf, name, name, what) : NULL;
    if (!f) return;
    fprintf(f, "set xlabel \"frequency [Hz]\"\nset ylabel \"amplitude [%s]\"\n", unit);
    if (any_positive(path, first_signal, INT_MAX, unit)) /* else a linear axis, and a note */
        fputs("set logscale y\nset key outside right\n", f);
    else
        fputs("set yrange [0:1]\nset key outside right\nset label \"all zero: every "
              "amplitude of these signals is 0\" at graph 0.5, 0.5 center\n",
              f);
    /* the first turning rotor's orders on the top axis: f = order · F */
    double fr = pcsv_num(t, 1, 0), order = first_signal > 1 ? pcsv_num(t, 1, 1) : NAN;
    if (fr > 0 && order > 0) {
        static const double nice[] = {0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500};
        double F = fr / order, top = last_frequency(path) / F, step = 1000;
        for (int i = 9; i >= 0; i--) /* the finest whole step with at most 12 tics */
            if (!(top / nice[i] > 12)) step = nice[i];
        fprintf(f, "set x2label ");
        gp_str(f, pcsv_name(t, 1));
        fprintf(f, "\nset link x2 via x / %.17g inverse x * %.17g\nset x2tics %g\n", F, F, step);
    }
    fputs("plot \\\n", f);
    int curves = 0;
    for (int c = first_signal; c < t->ncols; c++) {
        if (strcmp(pcsv_unit(t, c), unit)) continue;
        fprintf(f, "%s'../spectrum.csv' skip 1 using 1:%d with lines lw 1 title ",
                curves ? ", \\\n  " : "  ", c + 1);
        gp_str(f, pcsv_name(t, c));
        curves++;
    }
    fputc('\n', f);
    fig_end(&w, figs, curves);
}

void plot_spectrum(const plot_folder *pf, plot_figs *figs)
{
    char path[4096], err[256];
    pcsv t;
    plot_path(path, sizeof path, pf->dir, "spectrum.csv");
    if (pcsv_read(path, 2, &t, err, sizeof err) || pcsv_col(&t, "f_Hz") != 0) {
        pcsv_free(&t);
        return;
    }
    int first_signal = 1;
    while (first_signal < t.ncols && !strncmp(pcsv_name(&t, first_signal), "order_", 6))
        first_signal++;
    spectrum_figure(pf, figs, &t, path, first_signal, "m", "spectrum", "amplitude spectrum");
    spectrum_figure(pf, figs, &t, path, first_signal, "N", "spectrum-forces",
                    "amplitude spectrum of the forces");
    spectrum_figure(pf, figs, &t, path, first_signal, "rad/s", "spectrum-speeds",
                    "amplitude spectrum of the spin speeds (mean removed)");
    pcsv_free(&t);
    pcsv o;
    plot_path(path, sizeof path, pf->dir, "orbit.csv");
    if (pcsv_read(path, 0, &o, err, sizeof err) == 0) {
        group g[MAX_GROUPS];
        int ng = groups_of(&o, 1, g, MAX_GROUPS);
        orbits(pf, figs, "orbit.csv", &o, g, ng, 0, " (the kept revolutions)", NULL);
        pcsv_free(&o);
    }
}

/* The order tracks of tracks.csv in unit (m: motion, N: forces). */
static void tracks_figure(const plot_folder *pf, plot_figs *figs, const pcsv *t, const char *unit,
                          const char *name, const char *what)
{
    int any = 0;
    for (int c = 2; c < t->ncols; c++)
        any |= strchr(pcsv_name(t, c), '@') && !strcmp(pcsv_unit(t, c), unit);
    fig_writer w;
    FILE *f = any || (!strcmp(unit, "m") && t->ncols > 2)
                  ? fig_begin(&w, figs, pf, name, name, what)
                  : NULL;
    if (!f) return;
    fputs("set xlabel ", f);
    char xlab[160];
    snprintf(xlab, sizeof xlab, "%s [rpm]", pcsv_name(t, 1));
    gp_str(f, xlab);
    fprintf(f, "\nset ylabel \"amplitude [%s]\"\nset key outside right\nplot \\\n", unit);
    int curves = 0;
    for (int c = 2; c < t->ncols; c++) {
        if (!strchr(pcsv_name(t, c), '@') || strcmp(pcsv_unit(t, c), unit)) continue;
        fprintf(f, "%s'../tracks.csv' skip 1 using (abs(column(2))):%d with lines lw 2 title ",
                curves ? ", \\\n  " : "  ", c + 1);
        gp_str(f, pcsv_name(t, c));
        curves++;
    }
    if (!curves) fputs("  NaN notitle", f);
    fputc('\n', f);
    fig_end(&w, figs, curves);
}

void plot_waterfall(const plot_folder *pf, plot_figs *figs)
{
    char path[4096], err[256];
    pcsv t;
    plot_path(path, sizeof path, pf->dir, "waterfall.csv");
    if (pcsv_read(path, 0, &t, err, sizeof err)) return;
    int cf = pcsv_col(&t, "f_Hz"), cref = -1, first_signal = -1;
    for (int c = 0; c < t.ncols; c++) {
        const char *n = pcsv_name(&t, c);
        if (!strncmp(n, "order_", 6)) {
            /* the reference rotor's speed column: REF_rpm */
            char want[128];
            snprintf(want, sizeof want, "%s_rpm", n + 6);
            cref = pcsv_col(&t, want);
            first_signal = c + 1;
        }
    }
    for (int c = first_signal;
         cf >= 0 && cref >= 0 && c >= 0 && c < t.ncols && c < first_signal + 4; c++) {
        char name[96], what[320];
        snprintf(name, sizeof name, "waterfall-%s", pcsv_name(&t, c));
        snprintf(what, sizeof what, "waterfall of %s", pcsv_name(&t, c));
        fig_writer w;
        FILE *f = fig_begin(&w, figs, pf, "waterfall", name, what);
        if (!f) continue;
        fputs("set xlabel \"frequency [Hz]\"\nset ylabel ", f);
        char ylab[160];
        snprintf(ylab, sizeof ylab, "%s [rpm]", pcsv_name(&t, cref));
        gp_str(f, ylab);
        fprintf(f, "\nset cblabel \"amplitude [%s]\"\nset palette rgb 33,13,10\n",
                pcsv_unit(&t, c)[0] ? pcsv_unit(&t, c) : "m");
        if (any_positive(path, c, c, NULL)) /* else every point is left out: say so */
            fputs("set logscale cb\n", f);
        else
            fputs("set cbrange [0:1]\nset label \"all zero: every amplitude of this signal "
                  "is 0\" at graph 0.5, 0.5 center\n",
                  f);
        fputs("set key outside bottom horizontal\nset xrange [0:*]\nplot \\\n", f);
        fprintf(f,
                "  '../waterfall.csv' skip 1 using %d:(abs(column(%d))):(column(%d) > 0 ? "
                "column(%d) : NaN) with points pt 5 ps 0.5 lc palette notitle",
                cf + 1, cref + 1, c + 1, c + 1);
        for (int k = 1; k <= 3; k++)
            fprintf(f,
                    ", \\\n  '../waterfall.csv' skip 1 using (%d * abs(column(%d)) / 60):"
                    "(abs(column(%d))) with lines lc rgb '#404040' dt %d title \"%dX\"",
                    k, cref + 1, cref + 1, k + 1, k);
        fputc('\n', f);
        fig_end(&w, figs, 4);
    }
    pcsv_free(&t);
    plot_path(path, sizeof path, pf->dir, "tracks.csv");
    if (pcsv_read(path, 0, &t, err, sizeof err)) return;
    tracks_figure(pf, figs, &t, "m", "tracks", "order tracks");
    tracks_figure(pf, figs, &t, "N", "tracks-forces", "order tracks of the forces");
    pcsv_free(&t);
}

void plot_sweep(const plot_folder *pf, plot_figs *figs, const char *points_file)
{
    char path[4096], err[256];
    pcsv t;
    plot_path(path, sizeof path, pf->dir, "sweep.csv");
    if (pcsv_read(path, 0, &t, err, sizeof err) || t.ncols < 3) {
        pcsv_free(&t);
        return;
    }
    /* the swept value in the unit its range was written in */
    int cx = 2;
    char xlab[300];
    snprintf(xlab, sizeof xlab, "%s [%s]", pcsv_name(&t, 1), pcsv_unit(&t, 2));
    int amp[32], forces[32], na = 0, nf = 0;
    for (int c = 3; c < t.ncols; c++) {
        const char *n = pcsv_name(&t, c);
        if ((!strncmp(n, "rms(", 4) || !strncmp(n, "pp(", 3)) && na < 32) amp[na++] = c;
        if (!strncmp(n, "maxforce(", 9) && nf < 32) forces[nf++] = c;
    }
    fig_writer w;
    FILE *f = na + nf ? fig_begin(&w, figs, pf, "amplitude", "amplitude",
                                  "response against the swept value")
                      : NULL;
    if (f) {
        fputs("set xlabel ", f);
        gp_str(f, xlab);
        fprintf(f, "\nset ylabel \"%s\"\nset key outside right\n",
                na ? "amplitude [m]" : "force [N]");
        if (na && nf) fputs("set y2label \"force [N]\"\nset y2tics\nset ytics nomirror\n", f);
        fputs("plot \\\n", f);
        int curves = 0;
        for (int i = 0; i < na + nf; i++) {
            int c = i < na ? amp[i] : forces[i - na];
            fprintf(f, "%s'../sweep.csv' skip 1 using %d:%d %swith linespoints pt 7 ps 0.5 title ",
                    curves ? ", \\\n  " : "  ", cx + 1, c + 1, i >= na && na ? "axes x1y2 " : "");
            gp_str(f, pcsv_name(&t, c));
            curves++;
        }
        fputc('\n', f);
        fig_end(&w, figs, curves);
    }
    if (points_file && plot_has(pf->dir, points_file)) {
        f = fig_begin(&w, figs, pf, "bifurcation", "bifurcation",
                      "Poincaré points against the swept value");
        if (f) {
            fputs("set xlabel ", f);
            char lab[300];
            snprintf(lab, sizeof lab, "%s [%s]", pcsv_name(&t, 1), pcsv_unit(&t, 1));
            gp_str(f, lab);
            fputs("\nset ylabel \"x at each revolution [m]\"\nunset key\n", f);
            fprintf(f,
                    "plot '../%s' skip 1 using 2:4 with points pt 7 ps 0.3 lc rgb '#1f5fbf' "
                    "title \"x\"\n",
                    points_file);
            fig_end(&w, figs, 1);
        }
    }
    pcsv_free(&t);
}
