/*
 * memory.c — memory estimates of the analyses and the limit (memory.h).
 */
#include "runtime/memory.h"

#include "runtime/band.h"
#include "runtime/nlel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* The bytes of one time-domain integrator's workspace (memory.h). */
static double integrator_bytes(int n, int k, int ns)
{
    if (k >= n) k = n > 0 ? n - 1 : 0;
    double w = (double)((2 * k + 1 + 3) & ~3);
    return 2 * band_bytes(n, k) + 2 * 8.0 * w * n + 8.0 * (3.0 * k + 1) * n + 8.0 * (24.0 + ns) * n;
}

static int copies_of(int threads)
{
    long c = threads > 0 ? threads : sysconf(_SC_NPROCESSORS_ONLN);
    return c < 1 ? 1 : (int)c;
}

void mem_analysis(const ir_model *ir, ir_analysis_kind kind, int threads, mem_estimate *e)
{
    int n = ir->ndof, k = ir->half_bandwidth;
    double B = band_bytes(n, k), system = (3.0 + ir->nrotors) * B;
    int ns = ir->nnl * NL_MAX_ELDOF;
    if (ns > n) ns = n;
    memset(e, 0, sizeof *e);
    e->copies = 1;
    switch (kind) {
    case IR_ANALYSIS_MODES:
    case IR_ANALYSIS_CAMPBELL:
        e->matrices = system;
        e->dense = 20.0 * 8.0 * (double)n * (double)n;
        break;
    case IR_ANALYSIS_UNBALANCE:
        e->matrices = system;
        e->workspace = B + 2 * B + 8.0 * 4 * n;
        break;
    case IR_ANALYSIS_SWEEP:
    case IR_ANALYSIS_BIFURCATION: e->copies = copies_of(threads); /* fall through */
    case IR_ANALYSIS_TRANSIENT:
    case IR_ANALYSIS_SPECTRUM:
    case IR_ANALYSIS_WATERFALL:
        e->matrices = e->copies * system;
        e->workspace = e->copies * (B + integrator_bytes(n, k, ns));
        break;
    }
    e->total = e->matrices + e->workspace + e->dense;
}

void mem_emit(const ir_model *ir, mem_estimate *e)
{
    mem_analysis(ir, IR_ANALYSIS_TRANSIENT, 1, e);
    e->workspace += 20.0 * e->matrices;
    e->total = e->matrices + e->workspace + e->dense;
}

/* The physical memory in bytes, 0 if unknown. */
static double physical(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : 0;
}

double mem_default_limit(void)
{
    double p = physical();
    return p > 0 ? 0.5 * p : 4.0 * 1024 * 1024 * 1024;
}

int mem_parse(const char *text, double *bytes)
{
    static const struct {
        const char *unit;
        double scale;
    } units[] = {{"", 1},         {"b", 1},        {"kb", 1e3},     {"mb", 1e6},    {"gb", 1e9},
                 {"tb", 1e12},    {"k", 0x1p10},   {"m", 0x1p20},   {"g", 0x1p30},  {"t", 0x1p40},
                 {"kib", 0x1p10}, {"mib", 0x1p20}, {"gib", 0x1p30}, {"tib", 0x1p40}};
    char *end;
    double v = strtod(text, &end);
    if (end == text || !isfinite(v) || !(v > 0)) return -1;
    while (*end == ' ') end++;
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcasecmp(end, units[i].unit) == 0) {
            *bytes = v * units[i].scale;
            return 0;
        }
    return -1;
}

void mem_format(double bytes, char *buf, size_t size)
{
    if (bytes >= 1e9)
        snprintf(buf, size, "%.3g GB", bytes / 1e9);
    else if (bytes >= 1e6)
        snprintf(buf, size, "%.3g MB", bytes / 1e6);
    else
        snprintf(buf, size, "%.3g kB", bytes / 1e3);
}

int mem_check(const ir_model *ir, const char *what, const mem_estimate *e, double limit,
              const char *flag, char *err, size_t errsize)
{
    int given = limit > 0;
    if (!given) limit = mem_default_limit();
    if (e->total <= limit) return 0;
    char tot[32], mat[32], ws[32], dn[32], lim[32], want[32];
    mem_format(e->total, tot, sizeof tot);
    mem_format(e->matrices, mat, sizeof mat);
    mem_format(e->workspace, ws, sizeof ws);
    mem_format(e->dense, dn, sizeof dn);
    mem_format(limit, lim, sizeof lim);
    mem_format(ceil(e->total / 1e6) * 1e6, want, sizeof want);
    for (char *p = want; *p; p++)
        if (*p == ' ') memmove(p, p + 1, strlen(p));
    int dense = e->dense > 0;
    char copies[64] = "";
    if (e->copies > 1) snprintf(copies, sizeof copies, ", for %d systems at once", e->copies);
    int n = snprintf(
        err, errsize,
        "the model has %d DOFs (half-bandwidth %d): %s needs about %s (band matrices %s, %s "
        "%s%s), more than the %s limit of %s (%s): %s",
        ir->ndof, ir->half_bandwidth, what, tot, mat, dense ? "dense eigen-solve" : "workspace",
        dense ? dn : ws, copies, given ? "memory" : "default memory", lim,
        given ? flag : "half the physical memory",
        dense ? "use fewer elements (the eigen-solver is dense: its memory grows with the "
                "square of the DOFs)"
        : e->copies > 1 ? "use fewer threads or fewer elements"
                        : "use fewer elements or a DOF set with fewer DOFs");
    double p = physical();
    if (n > 0 && (size_t)n < errsize && (p == 0 || e->total < 0.9 * p))
        snprintf(err + n, errsize - (size_t)n, ", or raise the limit (%s %s)", flag, want);
    return -1;
}
