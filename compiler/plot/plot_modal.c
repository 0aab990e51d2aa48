/*
 * plot_modal.c — figures of the frequency-domain analyses: the Campbell
 * diagram, mode shapes, and the unbalance response's Bode and polar plots.
 */
#include "compiler/plot/plot_fig.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_PANELS = 6 };

/* How a whirl column reads as a gnuplot condition on forward whirl: the
   word "forward", or a positive code. */
static void forward_test(FILE *f, const pcsv *t, int col)
{
    double v = pcsv_num(t, 0, col);
    if (isnan(v))
        fprintf(f, "(strcol(%d) eq \"forward\")", col + 1);
    else
        fprintf(f, "(column(%d) > 0)", col + 1);
}

/* An excitation of critical_speeds.csv: rotor, order, speed ratio. */
typedef struct excitation {
    char rotor[64];
    double order, ratio;
} excitation;

/* The name of the rotor coded k (1 the first) in the summary json of dir. */
static void rotor_name(const char *dir, const char *json, int k, char *out, size_t size)
{
    char path[4096];
    plot_path(path, sizeof path, dir, json);
    plot_json_list_item(path, "rotors", k - 1, out, size);
    if (!out[0]) snprintf(out, size, "rotor %d", k);
}

/* The word of a whirl code (runtime/modal.h). */
static const char *whirl_word(double code)
{
    return code == 1    ? "forward"
           : code == -1 ? "backward"
           : code == 0  ? "mixed"
           : code == 2  ? "planar"
                        : "no lateral motion";
}

static int excitations(const pcsv *cs, const char *dir, excitation *ex, int max)
{
    int ce = pcsv_col(cs, "excitation"), co = pcsv_col(cs, "order");
    int crs = pcsv_col(cs, "rotor_speed_rpm"), cref = pcsv_col(cs, "reference_speed_rpm");
    int n = 0;
    if (ce < 0 || co < 0 || crs < 0 || cref < 0) return 0;
    for (long r = 0; r < cs->nrows; r++) {
        excitation e;
        rotor_name(dir, "campbell.json", (int)pcsv_num(cs, r, ce), e.rotor, sizeof e.rotor);
        e.order = strtod(pcsv_cell(cs, r, co), NULL);
        double rs = pcsv_num(cs, r, crs), ref = pcsv_num(cs, r, cref);
        if (!(ref != 0) || !isfinite(rs) || !(e.order > 0)) continue;
        e.ratio = rs / ref;
        int seen = 0;
        for (int i = 0; i < n; i++) seen |= !strcmp(ex[i].rotor, e.rotor) && ex[i].order == e.order;
        if (!seen && n < max) ex[n++] = e;
    }
    return n;
}

void plot_campbell(const plot_folder *pf, plot_figs *figs)
{
    char path[4096], err[256];
    pcsv t, cs;
    plot_path(path, sizeof path, pf->dir, "campbell.csv");
    if (pcsv_read(path, 100000, &t, err, sizeof err)) return;
    int cspeed = pcsv_col(&t, "speed_rpm");
    fig_writer w;
    FILE *f = cspeed >= 0 && t.nrows > 0
                  ? fig_begin(&w, figs, pf, "campbell", "campbell", "Campbell diagram")
                  : NULL;
    if (!f) {
        pcsv_free(&t);
        return;
    }
    double lo = pcsv_num(&t, 0, cspeed), hi = pcsv_num(&t, t.nrows - 1, cspeed);
    fputs("set xlabel \"reference rotor speed [rpm]\"\nset ylabel \"frequency [Hz]\"\n", f);
    fputs("set key outside right top\nset yrange [0:*]\n", f);
    if (hi > lo) fprintf(f, "set xrange [%.17g:%.17g]\n", lo, hi);
    fputs("plot \\\n", f);
    int curves = 0;
    for (int k = 1;; k++) {
        char hz[32], wh[32];
        snprintf(hz, sizeof hz, "mode%d_hz", k);
        snprintf(wh, sizeof wh, "mode%d_whirl", k);
        int ch = pcsv_col(&t, hz), cw = pcsv_col(&t, wh);
        if (ch < 0) break;
        for (int fwd = 1; fwd >= 0; fwd--) {
            fprintf(f, "%s'../campbell.csv' skip 1 using %d:(", curves ? ", \\\n  " : "  ",
                    cspeed + 1);
            if (cw >= 0) {
                if (!fwd) fputc('!', f);
                forward_test(f, &t, cw);
                fprintf(f, " ? column(%d) : NaN)", ch + 1);
            } else {
                fprintf(f, "column(%d))", ch + 1);
            }
            fprintf(f, " with lines lw 2 dt %d lc rgb '%s' ", fwd ? 1 : 2,
                    fwd ? "#1f5fbf" : "#c0392b");
            if (k == 1 && cw >= 0)
                fputs(fwd ? "title \"forward whirl\"" : "title \"backward whirl\"", f);
            else
                fputs("notitle", f);
            curves++;
            if (cw < 0) break;
        }
    }
    plot_path(path, sizeof path, pf->dir, "critical_speeds.csv");
    int have_cs = pcsv_read(path, 100000, &cs, err, sizeof err) == 0;
    excitation ex[16];
    int nex = have_cs ? excitations(&cs, pf->dir, ex, 16) : 0;
    if (nex == 0) {
        fprintf(f, ", \\\n  x / 60 with lines lc rgb '#606060' dt 3 title \"1X\"");
        curves++;
    }
    for (int i = 0; i < nex; i++) {
        char label[160];
        snprintf(label, sizeof label, "%gX %.63s", ex[i].order, ex[i].rotor);
        fprintf(f, ", \\\n  %.17g * x / 60 with lines lc rgb '#606060' dt %d title ",
                ex[i].order * ex[i].ratio, 3 + i % 3);
        gp_str(f, label);
        curves++;
    }
    int cref = have_cs ? pcsv_col(&cs, "reference_speed_rpm") : -1;
    int cfq = have_cs ? pcsv_col(&cs, "frequency_hz") : -1, cwh = pcsv_col(&cs, "whirl");
    int chd = pcsv_col(&cs, "heavily_damped"), cue = pcsv_col(&cs, "unbalance_excites");
    if (cref >= 0 && cfq >= 0 && cs.nrows > 0 && chd >= 0 && cue >= 0) {
        /* the API 684 report's classes: critical speeds that unbalance
           excites, the others, and crossings too damped to be critical */
        static const struct {
            const char *test, *style, *title;
        } marks[] = {{"column(%d) == 0 && column(%d) == 1", "pt 7 ps 1.4 lc rgb 'black'",
                      "critical speed (unbalance excites it)"},
                     {"column(%d) == 0 && column(%d) != 1", "pt 6 ps 1.4 lc rgb 'black'",
                      "critical speed (not excited by unbalance)"},
                     {"column(%d) == 1", "pt 2 ps 1.2 lc rgb '#808080'",
                      "heavily damped crossing (zeta >= 0.2)"}};
        for (int k = 0; k < 3; k++) {
            fprintf(f, ", \\\n  '../critical_speeds.csv' skip 1 using %d:((", cref + 1);
            fprintf(f, marks[k].test, chd + 1, cue + 1);
            fprintf(f, ") ? column(%d) : NaN) with points %s title \"%s\"", cfq + 1, marks[k].style,
                    marks[k].title);
            curves++;
        }
    } else if (cref >= 0 && cfq >= 0 && cs.nrows > 0) {
        for (int fwd = 1; fwd >= 0; fwd--) {
            fprintf(f, ", \\\n  '../critical_speeds.csv' skip 1 using %d:(", cref + 1);
            if (cwh >= 0) {
                if (!fwd) fputc('!', f);
                forward_test(f, &cs, cwh);
                fprintf(f, " ? column(%d) : NaN)", cfq + 1);
            } else {
                fprintf(f, "column(%d))", cfq + 1);
            }
            fprintf(f, " with points pt %d ps 1.4 lc rgb 'black' title %s", fwd ? 7 : 6,
                    fwd ? "\"critical speed (forward)\"" : "\"critical speed (backward)\"");
            curves++;
            if (cwh < 0) break;
        }
    }
    fputc('\n', f);
    fig_end(&w, figs, curves);
    if (have_cs) pcsv_free(&cs);
    pcsv_free(&t);
}

/* The distinct values of column c, in order of appearance. */
static int distinct(const pcsv *t, int c, const char **out, int max)
{
    int n = 0;
    for (long r = 0; r < t->nrows; r++) {
        const char *s = pcsv_cell(t, r, c);
        int seen = 0;
        for (int i = 0; i < n && !seen; i++) seen = !strcmp(out[i], s);
        if (!seen && n < max) out[n++] = s;
    }
    return n;
}

/* The nodes of rotor in mode 1: its rows of the first mode. */
static int nodes_of(const pcsv *t, int crot, int cm, const char *rotor)
{
    int n = 0;
    for (long r = 0; r < t->nrows; r++)
        n += (int)pcsv_num(t, r, cm) == 1 && !strcmp(pcsv_cell(t, r, crot), rotor);
    return n;
}

/* The phase of mode k's largest component (x or y of any node): the
   shape is drawn at the instant that component is real and largest, so
   both planes show their deflection (a circular mode's x and y are a
   quarter period apart). */
static double largest_phase(const pcsv *t, int k, int cm, int cxr, int cyr)
{
    double best = -1, phi = 0;
    for (long r = 0; r < t->nrows; r++) {
        if ((int)pcsv_num(t, r, cm) != k) continue;
        for (int c = 0; c < 2; c++) {
            int re = c ? cyr : cxr;
            double a = pcsv_num(t, r, re), b = pcsv_num(t, r, re + 1);
            if (a * a + b * b > best) best = a * a + b * b, phi = atan2(b, a);
        }
    }
    return phi;
}

/* The largest radius of rotor_outline.csv (shaft sections and disks), or 0
   when the folder has none. */
static double outline_radius(const plot_folder *pf)
{
    char path[4096], err[256];
    pcsv t;
    plot_path(path, sizeof path, pf->dir, "rotor_outline.csv");
    if (pcsv_read(path, 1000000, &t, err, sizeof err)) return 0;
    int c0 = pcsv_col(&t, "r0_m"), c1 = pcsv_col(&t, "r1_m");
    double r = 0;
    for (long i = 0; c0 >= 0 && c1 >= 0 && i < t.nrows; i++)
        r = fmax(r, fmax(pcsv_num(&t, i, c0), pcsv_num(&t, i, c1)));
    pcsv_free(&t);
    return r;
}

/* The rotor drawn along the axis in the lower part of a mode's panel, on
   the y2 axis in metres (radii to scale): the shaft's outer contour (its
   two edges), the disks as bars of their radius, the bearings as
   triangles under the shaft.  Four curves. */
static int outline_curves(FILE *f)
{
    static const char *const parts[4] = {
        "(column(2) == 1 ? column(3) : NaN):5:($4 - $3):($6 - $5) with vectors nohead lw 1.5 "
        "lc rgb '#707070' title \"shaft\"",
        "(column(2) == 1 ? column(3) : NaN):(-$5):($4 - $3):($5 - $6) with vectors nohead lw 1.5 "
        "lc rgb '#707070' notitle",
        "(column(2) == 2 ? column(3) : NaN):(-$5):(0):(2 * $5) with vectors nohead lw 4 "
        "lc rgb '#303030' title \"disks\"",
        "(column(2) == 3 ? column(3) : NaN):(y2_bearing) with points pt 9 ps 1.5 "
        "lc rgb '#b03030' title \"bearings\""};
    for (int i = 0; i < 4; i++)
        fprintf(f, ", \\\n  '../rotor_outline.csv' skip 1 using %s axes x1y2", parts[i]);
    return 4;
}

void plot_modes(const plot_folder *pf, plot_figs *figs)
{
    char path[4096], err[256];
    pcsv sh, md;
    plot_path(path, sizeof path, pf->dir, "mode_shapes.csv");
    if (pcsv_read(path, 1000000, &sh, err, sizeof err)) return;
    plot_path(path, sizeof path, pf->dir, "modes.csv");
    int have_md = pcsv_read(path, 1000, &md, err, sizeof err) == 0;
    int cm = pcsv_col(&sh, "mode"), crot = pcsv_col(&sh, "rotor"), cz = pcsv_col(&sh, "z_m");
    int cxr = pcsv_col(&sh, "x_re"), cyr = pcsv_col(&sh, "y_re"), cmaj = pcsv_col(&sh, "major");
    int nmodes = sh.nrows > 0 ? (int)pcsv_num(&sh, sh.nrows - 1, cm) : 0;
    if (nmodes > MAX_PANELS) nmodes = MAX_PANELS;
    int layout = cxr >= 0 && pcsv_col(&sh, "x_im") == cxr + 1 && cyr >= 0 &&
                 pcsv_col(&sh, "y_im") == cyr + 1; /* Re(u e^{-i phi}) reads re, im */
    const char *all[8], *rotors[8];
    int nrot = 0, ok = cm >= 0 && crot >= 0 && cz >= 0 && layout && cmaj >= 0 && nmodes > 0;
    for (int r = 0, nall = ok ? distinct(&sh, crot, all, 8) : 0; r < nall; r++)
        if (nodes_of(&sh, crot, cm, all[r]) > 1) rotors[nrot++] = all[r]; /* not a rigid one */
    fig_writer w;
    FILE *f = nrot ? fig_begin(&w, figs, pf, "modes", "modes", "mode shapes") : NULL;
    if (f) {
        int curves = 0;
        int cols = nmodes > 1 ? 2 : 1, rows = (nmodes + cols - 1) / cols;
        fprintf(f, "set multiplot layout %d,%d title ", rows, cols);
        gp_str(f, w.fig.title);
        fputs("\nunset title\nset xlabel \"axial position z [m]\"\n", f);
        fputs("set ylabel \"displacement (normalised)\"\nset key top right font \",8\"\n", f);
        fputs("# x and y at the instant the largest component is real (plot_modal.c)\n", f);
        double R = outline_radius(pf);
        if (R > 0) /* the rotor's drawing in the lowest fifth: y2 from −1.4 R to 8 R */
            fprintf(f,
                    "# the rotor outline (rotor_outline.csv) to scale on y2, under the shapes\n"
                    "set y2range [%.17g:%.17g]\nunset y2tics\nset ytics nomirror\n"
                    "y2_bearing = %.17g\n",
                    -1.4 * R, 8.0 * R, -1.2 * R);
        for (int k = 1; k <= nmodes; k++) {
            char head[160] = "";
            if (have_md) {
                int fq = pcsv_col(&md, "frequency_hz"), zt = pcsv_col(&md, "damping_ratio");
                int wh = pcsv_col(&md, "whirl");
                snprintf(head, sizeof head, "mode %d: %.4g Hz, zeta %.3g, %s", k,
                         pcsv_num(&md, k - 1, fq), pcsv_num(&md, k - 1, zt) + 0.0,
                         whirl_word(pcsv_num(&md, k - 1, wh)));
            } else {
                snprintf(head, sizeof head, "mode %d", k);
            }
            fputs("set title ", f);
            gp_str(f, head);
            double phi = largest_phase(&sh, k, cm, cxr, cyr);
            fputs("\nplot \\\n", f);
            for (int r = 0; r < nrot; r++) {
                const char *what[3] = {"x", "y", "semi-major axis"};
                for (int q = 0; q < 3; q++) {
                    fprintf(f,
                            "%s'../mode_shapes.csv' skip 1 using "
                            "((column(%d) == %d && strcol(%d) eq ",
                            r || q ? ", \\\n  " : "  ", cm + 1, k, crot + 1);
                    gp_str(f, rotors[r]);
                    fprintf(f, ") ? column(%d) : NaN):", cz + 1);
                    if (q == 2)
                        fprintf(f, "%d", cmaj + 1);
                    else /* Re(u e^{-i phi}) */
                        fprintf(f, "(column(%d) * %.17g + column(%d) * %.17g)", (q ? cyr : cxr) + 1,
                                cos(phi), (q ? cyr : cxr) + 2, sin(phi));
                    fprintf(f, " with linespoints pt 7 ps 0.5 lw %d ", q == 2 ? 2 : 1);
                    char label[96], name[64] = "";
                    if (nrot > 1)
                        rotor_name(pf->dir, "modes.json", atoi(rotors[r]), name, sizeof name);
                    snprintf(label, sizeof label, "%s%s%s", what[q], nrot > 1 ? " " : "", name);
                    fputs("title ", f);
                    gp_str(f, label);
                    curves++;
                }
            }
            if (R > 0) curves += outline_curves(f);
            fputc('\n', f);
        }
        fputs("unset multiplot\n", f);
        fig_end(&w, figs, curves);
    }
    if (have_md) pcsv_free(&md);
    pcsv_free(&sh);
}

/* Columns named PREFIX...KEY...: the index of each whose name contains key. */
static int columns_with(const pcsv *t, const char *key, int *out, int max)
{
    int n = 0;
    for (int c = 0; c < t->ncols && n < max; c++)
        if (strstr(pcsv_name(t, c), key)) out[n++] = c;
    return n;
}

/* The column whose name is name with `from` replaced by `to`, or −1. */
static int partner(const pcsv *t, int c, const char *from, const char *to)
{
    const char *name = pcsv_name(t, c), *at = strstr(name, from);
    char want[512];
    if (!at) return -1;
    snprintf(want, sizeof want, "%.*s%s%s", (int)(at - name), name, to, at + strlen(from));
    return pcsv_col(t, want);
}

/* The refined resonance peaks of unbalance.json (its `resonances`, each
   with `reference_rpm` before `major_m`), as gnuplot data lines
   "rpm,major,AF" into out; how many.  The numbers are the summary's,
   printed back in full. */
static int refined_peaks(const char *dir, FILE *out)
{
    char path[4096];
    plot_path(path, sizeof path, dir, "unbalance.json");
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    char *text = NULL;
    size_t cap = 0;
    ssize_t len = getdelim(&text, &cap, '\0', f);
    fclose(f);
    int n = 0;
    for (const char *at = len > 0 ? text : NULL; at && (at = strstr(at, "\"reference_rpm\": "));) {
        double rpm = strtod(at + 17, NULL);
        const char *m = strstr(at, "\"major_m\": "), *af = strstr(at, "\"amplification_factor\": ");
        at += 17;
        if (!m) break;
        double major = strtod(m + 11, NULL), a = af ? strtod(af + 24, NULL) : NAN;
        if (!isfinite(rpm) || !(major > 0)) continue;       /* an undamped one: null */
        fprintf(out, "%.17g,%.17g,%.17g\n", rpm, major, a); /* the separator is a comma */
        n++;
    }
    free(text);
    return n;
}

void plot_unbalance(const plot_folder *pf, plot_figs *figs)
{
    char path[4096], err[256];
    pcsv t;
    plot_path(path, sizeof path, pf->dir, "unbalance.csv");
    if (pcsv_read(path, 1, &t, err, sizeof err)) return;
    int cs = pcsv_col(&t, "speed_rpm"), major[32], xamp[32];
    int nmaj = columns_with(&t, ".major[", major, 32), nx = columns_with(&t, ".x_amp[", xamp, 32);
    fig_writer w;
    FILE *f = cs >= 0 && nmaj > 0
                  ? fig_begin(&w, figs, pf, "bode", "bode", "unbalance response (Bode)")
                  : NULL;
    if (f) {
        int curves = 0;
        fprintf(f, "set multiplot layout 2,1 title ");
        gp_str(f, w.fig.title);
        fputs("\nunset title\nset xlabel \"reference rotor speed [rpm]\"\n", f);
        fputs("set ylabel \"amplitude [m]\"\nset logscale y\nset key outside right\n", f);
        /* the refined peaks (unbalance.json), which the grid may miss */
        fputs("$peaks << EOD\n", f);
        int npk = refined_peaks(pf->dir, f);
        fputs("EOD\nplot \\\n", f);
        for (int i = 0; i < nmaj; i++) {
            fprintf(f, "%s'../unbalance.csv' skip 1 using %d:%d with lines lw 2 title ",
                    i ? ", \\\n  " : "  ", cs + 1, major[i] + 1);
            gp_str(f, pcsv_name(&t, major[i]));
            curves++;
        }
        if (npk) {
            fputs(", \\\n  $peaks using 1:2 with points pt 7 ps 1.2 lc rgb 'black' "
                  "title \"refined peaks\", \\\n  $peaks using 1:2:(sprintf(\"%.0f rpm, AF %.3g\", "
                  "$1, $3)) with labels offset 0,1 font \",8\" notitle",
                  f);
            curves += 2;
        }
        fputs("\nunset logscale y\nset ylabel \"phase of x [deg]\"\n", f);
        fputs("set yrange [-180:180]\nset ytics 90\nplot \\\n", f);
        int nph = 0;
        for (int i = 0; i < nx; i++) {
            int ph = partner(&t, xamp[i], ".x_amp[", ".x_phase_deg[");
            if (ph < 0) continue;
            fprintf(f, "%s'../unbalance.csv' skip 1 using %d:%d with lines lw 2 title ",
                    nph++ ? ", \\\n  " : "  ", cs + 1, ph + 1);
            gp_str(f, pcsv_name(&t, ph));
            curves++;
        }
        if (!nph) fputs("  NaN notitle", f);
        fputs("\nunset multiplot\n", f);
        fig_end(&w, figs, curves);
    }
    f = cs >= 0 && nx > 0
            ? fig_begin(&w, figs, pf, "polar", "polar", "unbalance response of x (polar)")
            : NULL;
    if (f) {
        int curves = 0;
        fputs("set size ratio -1\nset xlabel \"x amplitude · cos(phase) [m]\"\n", f);
        fputs("set ylabel \"x amplitude · sin(phase) [m]\"\nset key outside right\nplot \\\n", f);
        for (int i = 0; i < nx; i++) {
            int ph = partner(&t, xamp[i], ".x_amp[", ".x_phase_deg[");
            if (ph < 0) continue;
            fprintf(f,
                    "%s'../unbalance.csv' skip 1 using (column(%d) * cos(column(%d) * pi / 180))"
                    ":(column(%d) * sin(column(%d) * pi / 180)) with lines lw 2 title ",
                    curves ? ", \\\n  " : "  ", xamp[i] + 1, ph + 1, xamp[i] + 1, ph + 1);
            gp_str(f, pcsv_name(&t, xamp[i]));
            curves++;
        }
        if (!curves) fputs("  NaN notitle", f);
        fputc('\n', f);
        fig_end(&w, figs, curves);
    }
    pcsv_free(&t);
}
