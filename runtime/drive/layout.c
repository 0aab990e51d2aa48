/*
 * layout.c — results folders (layout.h).
 */
#include "runtime/drive/layout.h"

#include "runtime/io/outfile.h"
#include "runtime/io/runinfo.h"

#include <stdio.h>
#include <string.h>

char *dv_layout_base(const char *out, const char *model_path)
{
    if (out) return strdup(out);
    char stem[256];
    if (run_model_stem(model_path, stem, sizeof stem) != 0) snprintf(stem, sizeof stem, "model");
    return path_join("results", stem);
}

void dv_layout_analysis(const char *const *kinds, int n, int k, char *buf, size_t size)
{
    int same = 0, total = 0;
    for (int i = 0; i < n; i++)
        if (!strcmp(kinds[i], kinds[k])) {
            total++;
            if (i <= k) same++;
        }
    if (total > 1 && same > 1)
        snprintf(buf, size, "%s-%d", kinds[k], same);
    else
        snprintf(buf, size, "%s", kinds[k]);
}
