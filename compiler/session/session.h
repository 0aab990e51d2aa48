/*
 * session.h — a model run as its user asked: compile its text, run the
 * analyses it declares, each into its results folder, and say what was
 * done.  The whirl command (`whirl run`, `whirl modes`, `whirl campbell`)
 * and the Lua module (m:run) run models through it, so both give the same
 * folders, files, messages and exit codes.
 *
 *   session.c         compiling, choosing analyses, running them
 *   session_modal.c   the modal analyses' tables and files
 *   session_sweep.c   sweeps whose points compile the text again
 */
#ifndef WHIRL_SESSION_H
#define WHIRL_SESSION_H

#include "compiler/front.h"
#include "runtime/analysis.h"
#include "runtime/assemble.h"
#include "runtime/drive/layout.h"
#include "runtime/sweep.h"

#include <stddef.h>

/* Exit codes of the whirl command; EXIT_POINTS_FAILED: a sweep ran all
   its points and kept their results, but some failed (docs/results.md). */
enum { EXIT_MODEL_ERROR = 1, EXIT_USAGE = 2, EXIT_RUN_ERROR = 3, EXIT_POINTS_FAILED = 4 };

typedef struct session {
    const char *who;  /* what messages start with: "whirl run", "m:run" */
    const char *path; /* the model file as given (messages, metadata, results folder) */
    const char *text; /* its text; NULL: read path */
    size_t len;
    const param_override *sets; /* values set from outside (--set, m:set) */
    int nsets;
    const char *out;   /* the results base (--out); NULL: results/<model stem> */
    int quiet;         /* print nothing but errors */
    int threads;       /* sweeps: worker threads (0: all cores) */
    int resume;        /* sweeps: continue an interrupted run */
    double max_output; /* bytes of results a run may write (--max-output; 0: the default) */
    int argc;          /* the command line, for the results' metadata */
    char *const *argv;
    /* bytes an analysis may need (--max-memory, runtime/memory.h); 0: the
       default; memory_flag: how that is set, for messages (NULL: the flag) */
    double max_memory;
    const char *memory_flag;
} session;

/* Compile the model: its text, or the file.  Diagnostics (warnings too)
   go to stderr; NULL if it has errors.  Free unit and IR. */
ir_model *session_compile(const session *s, front_unit *unit);

/* The results base of the session: --out, or results/<model stem>
   (malloc'ed; NULL with a message in err: an empty --out, a model name
   that leaves no folder name, out of memory). */
char *session_base(const session *s, char *err, size_t errsize);

/* The folder an analysis of this kind writes: that of the model's first
   analysis of the kind, or the kind's own (base/modes) if it declares none
   — so `whirl modes` and `whirl run` of the model's modes analysis write
   the same folder.  malloc'ed; NULL with a message in err (session_base). */
char *session_dir_of(const session *s, const ir_model *ir, ir_analysis_kind kind, char *err,
                     size_t errsize);

/* Run the declared analyses that `which` selects — a kind ("sweep"), a
   1-based position ("2"), or NULL for all — in file order, each into its
   folder under the base.  Returns an exit code. */
int session_run(const session *s, const char *which);

/* Begin a run of the model ir with these settings (as text, "" when the
   IR holds them all) into the results folder dir (runtime/drive/layout.h:
   locked, written in run->stage, swapped in by session_end): its key is
   the model's fingerprint with the settings, kept in STEM.key; a folder
   that held another run's results is said to be replaced.  0, or −1 with
   a message in err. */
int session_begin(const session *s, const ir_model *ir, const char *stem, const char *settings,
                  const char *dir, dv_run *run, char *err, size_t errsize);
/* End it: ok, the stage becomes the folder (0, or −1 with a message);
   else the folder keeps the previous results (0). */
int session_end(dv_run *run, int ok, char *err, size_t errsize);

/* Whether an analysis of this kind on ir fits the session's memory limit
   (runtime/memory.h), estimated before anything is allocated: 0, or an
   exit code with the estimate and the fix said. */
int session_memory(const session *s, const ir_model *ir, ir_analysis_kind kind);

/* The same for a modes or Campbell analysis of nmodes modes (0: the
   model's count, as session_memory). */
int session_memory_modes(const session *s, const ir_model *ir, ir_analysis_kind kind, int nmodes);

/* Say that dir held the results of another run, now replaced (on stderr,
   even when quiet: results were lost). */
void session_replaced(const session *s, int replaced, const char *dir);

/* sys linearised about the static equilibrium with the nonlinear
   elements (runtime/linearise.h), the rotors at the reference rotor ref's
   speed w (their relations): 0, or an exit code with the message printed
   (`what`: the analysis, for it). */
int session_about_equilibrium(const session *s, const ir_model *ir, asm_system *sys, int ref,
                              double w, const char *what);

/* The modal analyses at the given settings into dir: print the table
   (unless quiet), write the files.  An exit code. */
int session_modes(const session *s, const ir_model *ir, const asm_system *sys, int ref, double w,
                  int nmodes, const char *dir);
int session_campbell(const session *s, const ir_model *ir, const asm_system *sys, int ref,
                     double from, double to, double step, int nmodes, const char *dir);
/* The same on the lines of the given excitation orders (session_campbell
   takes those of the model's first campbell analysis; none: 1X). */
int session_campbell_orders(const session *s, const ir_model *ir, const asm_system *sys, int ref,
                            double from, double to, double step, int nmodes, const double *orders,
                            int norders, const char *dir);

/* The static analysis a into dir: print its reactions and largest values
   (unless quiet), write the files (runtime/statics_io.h), its warnings into
   warn; settings: what the command line changed, as text for the folder's
   key ("" when a is the model's own, as declared).  An exit code. */
int session_static(const session *s, const ir_model *ir, const ir_analysis *a, const char *dir,
                   const char *settings, rwarn_list *warn);

/* Analysis a of ir (compiled from the session's text) as a sweep whose
   points compile the text again with the swept param or field set, so
   that anything the file can say can be swept.  0, or −1 with a message. */
int session_sweep(const session *s, const ir_model *ir, const ir_analysis *a, const an_context *cx,
                  sw_summary *sum, char *err, size_t errsize);

#endif
