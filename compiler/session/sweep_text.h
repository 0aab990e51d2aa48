/*
 * sweep_text.h — sweeps of a model given as source text: the model of each
 * point is the text compiled again with the swept param or field set (on
 * top of the caller's own overrides), so any value that can be written in
 * the file can be swept.  Used by `whirl run` and by Lua scripts.
 */
#ifndef WHIRL_SWEEP_TEXT_H
#define WHIRL_SWEEP_TEXT_H

#include "compiler/check.h"
#include "runtime/sweep.h"

/* Run analysis a of ir (compiled from path/text with overrides ov) as a
   sweep.  0, or −1 with a message. */
int sw_run_text(const char *path, const char *text, size_t len, const param_override *ov, int nov,
                const ir_model *ir, const ir_analysis *a, const an_context *cx, sw_summary *s,
                char *err, size_t errsize);

#endif
