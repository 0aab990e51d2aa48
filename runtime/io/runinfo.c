/*
 * runinfo.c — run metadata for result summaries; results folders.
 */
#include "runtime/io/runinfo.h"

#include "runtime/io/outfile.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#ifndef WHIRL_VERSION
#error "WHIRL_VERSION must be defined (the build does)"
#endif

run_clock run_clock_now(void)
{
    run_clock c;
    c.wall = time(NULL);
    clock_gettime(CLOCK_MONOTONIC, &c.mono);
    return c;
}

void run_meta_started(run_meta *m, run_clock c)
{
    m->started = c.wall;
    m->t0 = c.mono;
    m->duration_s = -1.0;
}

void run_meta_init(run_meta *m, const char *analysis, int argc, char *const *argv)
{
    memset(m, 0, sizeof *m);
    m->analysis = analysis;
    m->argc = argc;
    m->argv = argv;
    m->started = time(NULL);
    clock_gettime(CLOCK_MONOTONIC, &m->t0);
    m->duration_s = -1.0;
}

static run_setting *new_setting(run_meta *m, const char *key)
{
    if (m->nsettings >= RUN_MAX_SETTINGS) {
        errno = ENOSPC;
        return NULL;
    }
    run_setting *s = &m->settings[m->nsettings++];
    memset(s, 0, sizeof *s);
    s->key = key;
    return s;
}

int run_meta_number(run_meta *m, const char *key, double value, const char *unit)
{
    run_setting *s = new_setting(m, key);
    if (!s) return -1;
    s->value = value;
    s->unit = unit && *unit ? unit : "1";
    return 0;
}

int run_meta_text(run_meta *m, const char *key, const char *text)
{
    run_setting *s = new_setting(m, key);
    if (!s) return -1;
    s->text = text ? text : "";
    return 0;
}

const char *run_format_utc(time_t t, char *buf)
{
    struct tm tm;
    if (!gmtime_r(&t, &tm) || !strftime(buf, RUN_TIME_LEN, "%Y-%m-%dT%H:%M:%SZ", &tm))
        snprintf(buf, RUN_TIME_LEN, "unknown");
    return buf;
}

static double duration(const run_meta *m)
{
    if (m->duration_s >= 0) return m->duration_s;
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - m->t0.tv_sec) + 1e-9 * (double)(now.tv_nsec - m->t0.tv_nsec);
}

static void write_settings(jw *w, const run_meta *m)
{
    jw_object(w, "solver_settings");
    for (int i = 0; i < m->nsettings; i++) {
        const run_setting *s = &m->settings[i];
        if (s->text) {
            jw_string(w, s->key, s->text);
            continue;
        }
        jw_object(w, s->key);
        jw_number(w, "value", s->value);
        jw_string(w, "unit", s->unit);
        jw_end(w);
    }
    jw_end(w);
}

void run_meta_write(jw *w, const run_meta *m)
{
    char when[RUN_TIME_LEN];
    jw_string(w, "whirl_version", WHIRL_VERSION);
    jw_string(w, "analysis", m->analysis);
    jw_string(w, "model", m->model_path);
    jw_string(w, "model_hash", m->model_hash);
    jw_string(w, "solver", m->solver);
    write_settings(w, m);
    jw_array(w, "command_line");
    for (int i = 0; i < m->argc && m->argv && m->argv[i]; i++) jw_string(w, NULL, m->argv[i]);
    jw_end(w);
    jw_string(w, "started_utc", run_format_utc(m->started, when));
    jw_number(w, "duration_s", duration(m));
    rwarn_write(w, m->warnings);
}

int run_model_stem(const char *model_path, char *out, size_t outsize)
{
    const char *base = strrchr(model_path, '/');
    base = base ? base + 1 : model_path;
    const char *dot = strrchr(base, '.');
    size_t n = dot && dot > base ? (size_t)(dot - base) : strlen(base);
    if (n == 0 || n >= outsize) return -1;
    memcpy(out, base, n);
    out[n] = '\0';
    return 0;
}

/* One path component: not empty, ".", ".." and without '/'. */
static int is_component(const char *s)
{
    return s && *s && strcmp(s, ".") != 0 && strcmp(s, "..") != 0 && !strchr(s, '/');
}

int run_results_dir(const char *base, const char *model_stem, const char *analysis, char *out,
                    size_t outsize, char *err, size_t errsize)
{
    if (!base || !*base) return io_fail(err, errsize, EINVAL, "no results folder given");
    if (!is_component(model_stem) || !is_component(analysis))
        return io_fail(err, errsize, EINVAL, "bad results folder name \"%s/%s\"",
                       model_stem ? model_stem : "", analysis ? analysis : "");
    size_t b = strlen(base);
    const char *sep = base[b - 1] == '/' ? "" : "/";
    int len = snprintf(out, outsize, "%s%s%s/%s", base, sep, model_stem, analysis);
    if (len < 0 || (size_t)len >= outsize)
        return io_fail(err, errsize, ENAMETOOLONG, "results folder name too long: %s%s%s/%s", base,
                       sep, model_stem, analysis);
    if (make_dirs(out) != 0)
        return io_fail(err, errsize, errno, "cannot create results folder %s: %s", out,
                       io_strerror(errno));
    return 0;
}
