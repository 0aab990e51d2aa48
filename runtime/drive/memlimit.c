/*
 * memlimit.c — sizes, the default memory limit and its message
 * (memlimit.h).
 */
#include "runtime/drive/memlimit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

int dv_mem_parse(const char *text, double *bytes)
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
            return isfinite(*bytes) ? 0 : -1;
        }
    return -1;
}

double dv_mem_physical(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : 0;
}

double dv_mem_default(void)
{
    double p = dv_mem_physical();
    return p > 0 ? 0.5 * p : 4.0 * 1024 * 1024 * 1024;
}

void dv_mem_format(double bytes, char *buf, size_t size)
{
    if (bytes >= 1e9)
        snprintf(buf, size, "%.3g GB", bytes / 1e9);
    else if (bytes >= 1e6)
        snprintf(buf, size, "%.3g MB", bytes / 1e6);
    else
        snprintf(buf, size, "%.3g kB", bytes / 1e3);
}

int dv_mem_over(double need, double limit, const char *flag, char *over, size_t osize, char *raise,
                size_t rsize)
{
    int given = limit > 0;
    if (!given) limit = dv_mem_default();
    if (need <= limit) return 0;
    char lim[32], want[32];
    dv_mem_format(limit, lim, sizeof lim);
    dv_mem_format(ceil(need / 1e6) * 1e6, want, sizeof want);
    for (char *p = want; *p; p++)
        if (*p == ' ') memmove(p, p + 1, strlen(p));
    snprintf(over, osize, "the %s limit of %s (%s)", given ? "memory" : "default memory", lim,
             given ? flag : "half the physical memory");
    double p = dv_mem_physical();
    if (p == 0 || need < 0.9 * p)
        snprintf(raise, rsize, ", or raise the limit (%s %s)", flag, want);
    else
        snprintf(raise, rsize, "%s", "");
    return -1;
}
