/*
 * summary.c — opening and closing JSON summaries (summary.h).
 */
#include "runtime/drive/summary.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

int dv_summary_open(dv_summary *s, const char *dir, const char *name, const run_meta *m)
{
    memset(s, 0, sizeof *s);
    char *path = path_join(dir, name);
    int rc = path ? outfile_open(&s->f, path) : -1, e = errno;
    free(path);
    if (rc) return errno = e, -1;
    jw_init(&s->w, s->f.f);
    jw_object(&s->w, NULL);
    run_meta_write(&s->w, m);
    s->open = 1;
    return 0;
}

int dv_summary_close(dv_summary *s)
{
    if (!s->open) return -1;
    jw_end(&s->w);
    jw_finish(&s->w);
    s->open = 0;
    return outfile_close(&s->f, 1);
}
