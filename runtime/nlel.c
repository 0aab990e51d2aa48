/*
 * nlel.c — the element table and the mapping of ports to global DOFs.
 */
#include "nlel.h"

#include "kernels/nl_port.h"
#include "kernels/rub.h"
#include "kernels/sfd.h"
#include "kernels/rolling.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int rub_kernel(const double *param, const double *q, const double *v, double omega,
                      double theta, double theta2, double *f, double *dfdq, double *dfdv, double *out)
{
    (void)theta, (void)theta2;
    return rub_force(param, q, v, omega, f, dfdq, dfdv, out);
}

static int rub_casing_kernel(const double *param, const double *q, const double *v, double omega,
                             double theta, double theta2, double *f, double *dfdq, double *dfdv, double *out)
{
    (void)theta, (void)theta2;
    return rub_casing_force(param, q, v, omega, f, dfdq, dfdv, out);
}

static int sfd_kernel(const double *param, const double *q, const double *v, double omega,
                      double theta, double theta2, double *f, double *dfdq, double *dfdv, double *out)
{
    (void)theta, (void)theta2;
    return sfd_force(param, q, v, omega, f, dfdq, dfdv, out);
}

static int rolling_kernel(const double *param, const double *q, const double *v, double omega,
                          double theta, double theta2, double *f, double *dfdq, double *dfdv, double *out)
{
    (void)theta2;
    return rolling_force(param, q, v, omega, theta, f, dfdq, dfdv, out);
}

static int rolling_pair_kernel(const double *param, const double *q, const double *v, double omega,
                               double theta, double theta2, double *f, double *dfdq, double *dfdv,
                               double *out)
{
    return rolling_pair_force(param, q, v, omega, theta, theta2, f, dfdq, dfdv, out);
}

static const char *const rub_outputs[] = {"fn", "ft", "penetration", "torque", "fx", "fy"};
static const char *const sfd_outputs[] = {"fx", "fy", "fr", "ft", "eccentricity"};
static const char *const rolling_outputs[] = {"fx", "fy", "loaded", "cage_angle"};

static const nl_kind kinds[] = {
    {IR_EL_RUB, "rub", 1, RUB_NOUT, rub_outputs, rub_kernel, 1},
    {IR_EL_SFD, "sfd", 1, SFD_NOUT, sfd_outputs, sfd_kernel, 4},
    {IR_EL_ROLLING, "rolling", 1, ROLLING_NOUT, rolling_outputs, rolling_kernel, -1},
    {IR_EL_RUB_CASING, "rub", 2, RUB_NOUT, rub_outputs, rub_casing_kernel, 1},
    {IR_EL_ROLLING_PAIR, "rolling", 2, ROLLING_NOUT, rolling_outputs, rolling_pair_kernel, -1},
};

const nl_kind *nl_kind_of(ir_element_kind k)
{
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (kinds[i].kind == k) return &kinds[i];
    return NULL;
}

int nl_measures_normal(const nl_kind *k)
{
    return k->kind == IR_EL_RUB || k->kind == IR_EL_RUB_CASING;
}

/* DOFs of one port and the 2×(4) map of its station coordinates. */
static void port_dofs(const ir_model *ir, ir_point p, nl_inst *e, int port)
{
    const int *d = ir->nodes[p.node].dof;
    int local[4] = {d[IR_UX], d[IR_UY], d[IR_RX], d[IR_RY]};
    /* T rows: x_s = x + a θy, y_s = y − a θx */
    double row[2][4] = {{1, 0, 0, p.offset}, {0, 1, -p.offset, 0}};
    for (int j = 0; j < 4; j++) {
        if (local[j] < 0) continue;              /* held DOF: does not move */
        if (j >= 2 && p.offset == 0.0) continue; /* rotations only matter off the node */
        int slot = e->ndof++;
        e->dof[slot] = local[j];
        for (int r = 0; r < 2; r++) e->T[(2 * port + r) * NL_MAX_ELDOF + slot] = row[r][j];
    }
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return x < y ? -1 : x > y;
}

int nl_build(const ir_model *ir, nl_set *set, char *err, size_t errsize)
{
    memset(set, 0, sizeof *set);
    if (ir->nnl == 0) return 0;
    set->el = calloc((size_t)ir->nnl, sizeof *set->el);
    set->S = malloc((size_t)ir->nnl * NL_MAX_ELDOF * sizeof *set->S);
    if (!set->el || !set->S) {
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    int nall = 0;
    for (int i = 0; i < ir->nnl; i++) {
        nl_inst *e = &set->el[i];
        e->el = &ir->nl[i];
        e->kind = nl_kind_of(e->el->kind);
        e->rotor = e->el->at.rotor;
        e->rotor2 = e->kind && e->kind->nports == 2 ? e->el->at2.rotor : e->rotor;
        if (!e->kind) {
            snprintf(err, errsize, "internal error: no kernel for element '%s'", e->el->name);
            return -1;
        }
        port_dofs(ir, e->el->at, e, 0);
        if (e->kind->nports == 2) port_dofs(ir, e->el->at2, e, 1);
        for (int j = 0; j < e->ndof; j++) set->S[nall++] = e->dof[j];
    }
    set->count = ir->nnl;
    qsort(set->S, (size_t)nall, sizeof *set->S, cmp_int);
    int w = 0;
    for (int i = 0; i < nall; i++)
        if (w == 0 || set->S[i] != set->S[w - 1]) set->S[w++] = set->S[i];
    set->ns = w;
    for (int i = 0; i < set->count; i++) {
        nl_inst *e = &set->el[i];
        for (int j = 0; j < e->ndof; j++) {
            int *hit = bsearch(&e->dof[j], set->S, (size_t)set->ns, sizeof *set->S, cmp_int);
            e->s[j] = (int)(hit - set->S);
        }
    }
    return 0;
}

void nl_free(nl_set *set)
{
    free(set->el);
    free(set->S);
    memset(set, 0, sizeof *set);
}

_Static_assert((int)NL_PORT_MAXDOF == (int)NL_MAX_ELDOF, "T's row stride");

/* One element: port motion from global q, v; force and Jacobians back onto S. */
static int eval_one(const nl_set *set, const nl_inst *e, const double *q, const double *v,
                    double omega, double theta, double theta2, double *fS, double *Jq, double *Jv,
                    double *out)
{
    int m = 2 * e->kind->nports, nd = e->ndof;
    double pq[2 * NL_MAX_PORTS] = {0}, pv[2 * NL_MAX_PORTS] = {0};
    nl_port_gather(e->T, e->dof, nd, m, q, v, pq, pv);
    double f[2 * NL_MAX_PORTS], dq[4 * NL_MAX_PORTS * NL_MAX_PORTS],
        dv[4 * NL_MAX_PORTS * NL_MAX_PORTS];
    double o[NL_MAX_OUT];
    int contact = e->kind->kernel(e->el->param, pq, pv, omega, theta, theta2, f, dq, dv, o);
    for (int r = 0; r < m; r++)
        if (!isfinite(f[r])) return -1;
    if (out) memcpy(out, o, (size_t)e->kind->nout * sizeof *o);
    nl_port_scatter_force(e->T, e->s, nd, m, f, fS);
    if (Jq && contact) nl_port_scatter_jacobian(e->T, e->s, nd, m, set->ns, dq, dv, Jq, Jv);
    return contact;
}

int nl_eval(const nl_set *set, const double *q, const double *v, const double *speeds,
            const double *angles, double *fS, double *Jq, double *Jv, double *out, int *bad)
{
    int ns = set->ns, contacts = 0;
    memset(fS, 0, (size_t)ns * sizeof *fS);
    if (Jq) memset(Jq, 0, (size_t)ns * ns * sizeof *Jq);
    if (Jv) memset(Jv, 0, (size_t)ns * ns * sizeof *Jv);
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        int c = eval_one(set, e, q, v, speeds[e->rotor], angles[e->rotor], angles[e->rotor2], fS, Jq, Jv,
                         out ? out + (size_t)i * NL_MAX_OUT : NULL);
        if (c < 0) {
            if (bad) *bad = i;
            return -1;
        }
        contacts += c;
    }
    return contacts;
}

void nl_add_stiffness_diagonal(const nl_set *set, double *kdiag)
{
    for (int e = 0; e < set->count; e++) {
        const nl_inst *el = &set->el[e];
        int ip = el->kind->stiffness_param;
        if (ip < 0) continue;
        double k = el->el->param[ip];
        for (int j = 0; j < el->ndof; j++) {
            double s = 0;
            for (int r = 0; r < 2 * el->kind->nports; r++) {
                double t = el->T[r * NL_MAX_ELDOF + j];
                s += t * t;
            }
            kdiag[el->dof[j]] += k * s;
        }
    }
}
