/*
 * plot_report.h — report.html: one self-contained page per results folder
 * (the figures as SVG inside the page, the summary tables, the model's
 * name, hash and the whirl version), the page an engineer mails to a
 * colleague.
 */
#ifndef WHIRL_PLOT_REPORT_H
#define WHIRL_PLOT_REPORT_H

#include "compiler/plot/plot_fig.h"

#include <stddef.h>

typedef struct plot_report plot_report;

/* Start dir/report.html for model; NULL when out of memory. */
plot_report *plot_report_open(const char *dir, const char *model);
/* Add a figure drawn into plots/ (its SVG is read from there). */
void plot_report_figure(plot_report *r, const char *analysis, const char *plots,
                        const plot_fig *fig);
/* Add the summary tables of an analysis folder. */
void plot_report_tables(plot_report *r, const char *dir, const char *analysis);
/* Write the page (ok) or drop it, and free r; path gets the page's path.
   0, or −1 with errno. */
int plot_report_close(plot_report *r, int ok, char *path, size_t size);

#endif
