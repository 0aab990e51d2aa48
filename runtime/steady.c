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
    sim_job j;
    int rc = sim_job_open(&j, ir, a, err, errsize);
    if (rc == 0) rc = dv_steady_run(&j.sa.a, &j.sim, want, r, err, errsize);
    sim_job_close(&j);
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
