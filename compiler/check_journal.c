/*
 * check_journal.c — a finite-length journal film needs its static load and
 * stays out of the time-domain analyses (check_journal.h).
 */
#include "compiler/check_journal.h"

#include "runtime/laws/journal.h"

#include <math.h>

/* The analyses that run the journal's nonlinear film (a static analysis
   unless it leaves the nonlinear elements out; modes about the equilibrium
   take the film's tangent there). */
static int runs_film(const ir_analysis *a)
{
    int k = a->kind;
    if (k == IR_ANALYSIS_STATIC) return !a->rigid_supports && !a->exclude_nonlinear;
    if (k == IR_ANALYSIS_MODES || k == IR_ANALYSIS_CAMPBELL) return a->about_equilibrium;
    return k == IR_ANALYSIS_TRANSIENT || k == IR_ANALYSIS_SWEEP || k == IR_ANALYSIS_BIFURCATION ||
           k == IR_ANALYSIS_SPECTRUM || k == IR_ANALYSIS_WATERFALL || k == IR_ANALYSIS_HBM;
}

int check_journal_models(const ir_model *ir, diag_ctx *d)
{
    int errors = 0;
    for (int e = 0; e < ir->nnl; e++) {
        const ir_element *el = &ir->nl[e];
        if (el->kind != LAW_JOURNAL || el->param[JOURNAL_MODEL] != JOURNAL_FINITE) continue;
        src_loc at = {el->src.line, el->src.col, el->src.line, el->src.col};
        if (!(hypot(el->param[JOURNAL_LOAD_X], el->param[JOURNAL_LOAD_Y]) > 0)) {
            diag_error(d, at,
                       "journal '%s' has model finite but no static load: the finite film gives "
                       "the linearised coefficients about the equilibrium under its load (give "
                       "'load LX, LY;', the force the rotor puts on the film, with film pi)",
                       el->name);
            errors++;
            continue;
        }
        for (int k = 0; k < ir->nanalyses; k++) {
            if (!runs_film(&ir->analyses[k])) continue;
            diag_error(d, at,
                       "journal '%s' has model finite, which analysis %s (line %d) cannot run: "
                       "it uses the journal's nonlinear film, which is the short (Ocvirk) one (a "
                       "Reynolds solve on the grid at each evaluation of the film is not built); "
                       "use model short for it, or keep the finite film for modes, campbell, "
                       "unbalance and frf about the loaded equilibrium",
                       el->name, ir_analysis_name(ir->analyses[k].kind), ir->analyses[k].src.line);
            errors++;
            break;
        }
    }
    return errors;
}
