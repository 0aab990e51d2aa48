/*
 * check_journal.c — a finite-length journal film needs its static load and
 * stays out of the time-domain analyses (check_journal.h).
 */
#include "compiler/check_journal.h"

#include "runtime/laws/journal.h"

#include <math.h>

/* The analyses that run the journal's nonlinear film. */
static int runs_film(int kind)
{
    return kind == IR_ANALYSIS_TRANSIENT || kind == IR_ANALYSIS_SWEEP ||
           kind == IR_ANALYSIS_BIFURCATION || kind == IR_ANALYSIS_SPECTRUM ||
           kind == IR_ANALYSIS_WATERFALL || kind == IR_ANALYSIS_STATIC || kind == IR_ANALYSIS_HBM;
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
            if (!runs_film(ir->analyses[k].kind)) continue;
            diag_error(d, at,
                       "journal '%s' has model finite, which analysis %s (line %d) cannot run: "
                       "in time the film is the short (Ocvirk) one, and a Reynolds solve on the "
                       "grid at every step is not built; use model short for it, or keep the "
                       "finite film for modes, campbell, unbalance and frf",
                       el->name, ir_analysis_name(ir->analyses[k].kind), ir->analyses[k].src.line);
            errors++;
            break;
        }
    }
    return errors;
}
