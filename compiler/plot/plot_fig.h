/*
 * plot_fig.h — figures as gnuplot scripts: what the figure writers of
 * plot_modal.c and plot_time.c produce, and the helpers they share.
 *
 * A figure is the body of a gnuplot script (everything after the terminal
 * and output lines), written as if run in the analysis folder's plots/
 * folder, so the data it reads is "../FILE.csv" — the result file itself.
 */
#ifndef WHIRL_PLOT_FIG_H
#define WHIRL_PLOT_FIG_H

#include "compiler/plot/plot_csv.h"

#include <stdio.h>

typedef struct plot_fig {
    char name[96]; /* file stem in plots/: "campbell", "orbit-JR.C" */
    char kind[16]; /* its entry of plot_kinds */
    char title[256];
    char *body; /* the script's body (malloc'ed) */
    int curves; /* plot elements drawn (one per title/notitle) */
} plot_fig;

typedef struct plot_figs {
    plot_fig *v;
    int n, cap;
    const char *what; /* the kinds asked for (plot_options), NULL: all */
    int failed;       /* out of memory while writing one */
} plot_figs;

/* What a figure writer knows of its folder. */
typedef struct plot_folder {
    const char *dir;      /* the analysis folder */
    const char *analysis; /* its name ("campbell", "sweep-2") */
    const char *model;    /* the model's name, for titles */
} plot_folder;

/* A figure being written: fig_begin gives the stream of its body (NULL
   when its kind is not asked for, or out of memory); fig_end closes it
   and records the figure with the number of curves it drew. */
typedef struct fig_writer {
    FILE *f;
    char *buf;
    size_t len;
    plot_fig fig;
} fig_writer;

FILE *fig_begin(fig_writer *w, plot_figs *figs, const plot_folder *pf, const char *kind,
                const char *name, const char *what);
void fig_end(fig_writer *w, plot_figs *figs, int curves);

/* Write s as a gnuplot string literal ("...", escaped). */
void gp_str(FILE *f, const char *s);
/* Does path exist (a file)? */
int plot_has(const char *dir, const char *file);
/* dir/file into buf. */
void plot_path(char *buf, size_t size, const char *dir, const char *file);

/* The names of the analyses' JSON summaries, NULL-terminated. */
extern const char *const plot_summaries[];

/* The string member key of a JSON summary (the first one), into out; ""
   when absent. */
void plot_json_string(const char *path, const char *key, char *out, size_t size);
/* Item k (0-based) of the string list key of a JSON summary's metadata, as
   plot_json_string; "" when absent. */
void plot_json_list_item(const char *path, const char *key, int k, char *out, size_t size);

/* Rub k (0-based) of a transient summary's "rubs" list: its station
   ("JR.C", into station), clearance and stator offset (m).  0, or −1 when
   there is no rub k. */
int plot_json_rub(const char *path, int k, char *station, size_t size, double *clearance,
                  double *dx, double *dy);

/* The figures of each kind of analysis folder. */
void plot_campbell(const plot_folder *pf, plot_figs *figs);
void plot_modes(const plot_folder *pf, plot_figs *figs);
void plot_unbalance(const plot_folder *pf, plot_figs *figs);
void plot_transient(const plot_folder *pf, plot_figs *figs);
void plot_spectrum(const plot_folder *pf, plot_figs *figs);
void plot_waterfall(const plot_folder *pf, plot_figs *figs);
void plot_sweep(const plot_folder *pf, plot_figs *figs, const char *points_file);
void plot_static(const plot_folder *pf, plot_figs *figs);
/* plot_api617.c: frf.csv, critical_map.csv (+ bearings.csv), stability.csv */
void plot_frf(const plot_folder *pf, plot_figs *figs);
void plot_critical_map(const plot_folder *pf, plot_figs *figs);
void plot_stability(const plot_folder *pf, plot_figs *figs);
void plot_hbm(const plot_folder *pf, plot_figs *figs); /* plot_hbm.c */

#endif
