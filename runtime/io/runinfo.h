/*
 * runinfo.h — the run metadata that the JSON summaries of `whirl run`'s
 * analyses start with, and the results folder of a run.
 *
 *     "whirl_version": "0.1.0",
 *     "analysis": "transient",
 *     "model": "models/jeffcott_rub.rotor",
 *     "model_hash": "9c2d…",
 *     "solver": "newmark",
 *     "solver_settings": {"step": {"value": 2e-05, "unit": "s"}, "window": "hann"},
 *     "command_line": ["run", "models/jeffcott_rub.rotor", "--analysis", "transient"],
 *     "started_utc": "2026-12-14T09:30:00Z",
 *     "duration_s": 1.27,
 *     "warnings": []
 *
 * (command_line is the command's own arguments, from its name on;
 * warnings are the run's, runtime/io/runwarn.h, always written, [] when
 * the run kept none.)
 *
 * The struct borrows every string: they must live until run_meta_write.
 */
#ifndef WHIRL_RUNINFO_H
#define WHIRL_RUNINFO_H

#include "runtime/base/json.h"
#include "runtime/io/runwarn.h"

#include <stddef.h>
#include <time.h>

enum { RUN_MAX_SETTINGS = 24, RUN_TIME_LEN = 32 };

/* A solver setting: a number with its unit ("1" if dimensionless), or a
   string (text != NULL). */
typedef struct run_setting {
    const char *key;
    double value;
    const char *unit;
    const char *text;
} run_setting;

typedef struct run_meta {
    const char *analysis;   /* "modes", "campbell", … */
    const char *model_path; /* the .rotor file as given */
    const char *model_hash; /* FNV-1a 64 of the model text, hex */
    const char *solver;     /* solver name */
    run_setting settings[RUN_MAX_SETTINGS];
    int nsettings;
    int argc;
    char *const *argv;
    time_t started;             /* wall clock at run_meta_init */
    struct timespec t0;         /* CLOCK_MONOTONIC at run_meta_init */
    double duration_s;          /* < 0: measured from t0 by run_meta_write */
    const rwarn_list *warnings; /* the run's warnings (NULL: none kept) */
} run_meta;

/* Zero m and record the start (now) and the command line. */
void run_meta_init(run_meta *m, const char *analysis, int argc, char *const *argv);

/* The moment a run began, taken before its work, for metadata written
   after it: run_meta_started puts it into m (and the duration is then
   measured from it when m is written). */
typedef struct run_clock {
    time_t wall;
    struct timespec mono;
} run_clock;
run_clock run_clock_now(void);
void run_meta_started(run_meta *m, run_clock c);
/* Add a solver setting.  Return 0, or −1 (errno ENOSPC) when full. */
int run_meta_number(run_meta *m, const char *key, double value, const char *unit);
int run_meta_text(run_meta *m, const char *key, const char *text);

/* Write the metadata as members of the JSON object being written. */
void run_meta_write(jw *w, const run_meta *m);

/* t as UTC ISO 8601, "YYYY-MM-DDThh:mm:ssZ", into buf (RUN_TIME_LEN bytes). */
const char *run_format_utc(time_t t, char *buf);

/* The stem of a model path: "models/dual_rotor.rotor" → "dual_rotor".
   Returns 0, or −1 when it is empty or does not fit. */
int run_model_stem(const char *model_path, char *out, size_t outsize);

/* Create base/model_stem/analysis/ (and its parents) and put its path in
   out.  The stem and the analysis must be single path components.
   Returns 0, or −1 with errno and a message in err. */
int run_results_dir(const char *base, const char *model_stem, const char *analysis, char *out,
                    size_t outsize, char *err, size_t errsize);

#endif
