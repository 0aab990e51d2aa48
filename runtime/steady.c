/*
 * steady.c — the interpreter's steady-state records (steady.h).
 */
#include "runtime/steady.h"

#include "runtime/laws/orbit.h"
#include "runtime/simulation.h"

#include <stdio.h>
#include <string.h>

int st_run(const ir_model *ir, const ir_analysis *a, const unsigned char *want, st_record *r,
           char *err, size_t errsize)
{
    memset(r, 0, sizeof *r);
    sim_analysis sa;
    if (sim_analysis_init(&sa, ir, a)) {
        sim_analysis_free(&sa);
        return snprintf(err, errsize, "out of memory"), -1;
    }
    sim_run run;
    dv_sim sim;
    sim_run_init(&run, ir, a, &sim);
    int rc = dv_steady_run(&sa.a, &sim, want, r, err, errsize);
    sim_run_free(&run);
    sim_analysis_free(&sa);
    return rc;
}

void st_record_free(st_record *r)
{
    dv_record_free(r);
}

void st_rms_pp(const double *x, const double *y, int n, double *rms, double *pp)
{
    orbit_rms_pp(x, y, n, rms, pp);
}
