/*
 * layout.c — results folders (layout.h).
 */
#include "runtime/drive/layout.h"

#include "runtime/io/outfile.h"
#include "runtime/io/runinfo.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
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

/* dir/STEM.key (malloc'ed). */
static char *key_path(const char *dir, const char *stem)
{
    char name[64];
    snprintf(name, sizeof name, "%s.key", stem);
    return path_join(dir, name);
}

int dv_layout_key(const char *dir, const char *stem, char *old, size_t size)
{
    old[0] = '\0';
    char *path = key_path(dir, stem);
    if (!path) return -1;
    FILE *f = fopen(path, "r");
    if (f) {
        if (!fgets(old, (int)size, f)) old[0] = '\0';
        fclose(f);
        old[strcspn(old, "\n")] = '\0';
    }
    free(path);
    return 0;
}

int dv_layout_claim(const char *dir, const char *stem, const char *key, int *replaced, char *err,
                    size_t errsize)
{
    *replaced = 0;
    if (make_dirs(dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s: %s", dir, io_strerror(errno));
        return -1;
    }
    char old[64], *path = key_path(dir, stem);
    if (!path || dv_layout_key(dir, stem, old, sizeof old)) {
        free(path);
        snprintf(err, errsize, "cannot claim the results folder %s: out of memory", dir);
        return -1;
    }
    *replaced = old[0] && strcmp(old, key) != 0;
    outfile o;
    int rc = -1;
    if (outfile_open(&o, path) == 0) {
        int written = fprintf(o.f, "%s\n", key) > 0;
        rc = outfile_close(&o, written) == 0 && written ? 0 : -1;
    }
    if (rc) snprintf(err, errsize, "cannot write %s.key in %s: %s", stem, dir, io_strerror(errno));
    free(path);
    return rc;
}
