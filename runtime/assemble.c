/*
 * assemble.c — assembling element matrices into the global M, C, G, K.
 */
#include "runtime/assemble.h"

#include "runtime/laws/bearing.h"
#include "runtime/laws/disk.h"
#include "runtime/laws/shaft.h"

#include <stdlib.h>
#include <string.h>

#define AT(A, n, i, j) (A)[(size_t)(j) * (size_t)(n) + (size_t)(i)]

/* Add a row-major k×k block E on global DOFs dofs[k] (−1 entries skipped). */
static void scatter(double *A, int n, const double *E, const int *dofs, int k)
{
    for (int i = 0; i < k; i++) {
        if (dofs[i] < 0) continue;
        for (int j = 0; j < k; j++)
            if (dofs[j] >= 0) AT(A, n, dofs[i], dofs[j]) += E[i * k + j];
    }
}

static void add_shaft_element(const ir_model *m, const ir_shaft_element *e, asm_system *s)
{
    shaft_props p = shaft_properties(e->length, e->od, e->id, e->density, e->E, e->G);
    double M[64], G[64], K[64];
    shaft_lateral_matrices(&p, M, G, K);
    const ir_node *a = &m->nodes[e->node1], *b = &m->nodes[e->node2];
    int dofs[8];
    for (int i = 0; i < 4; i++) {
        dofs[i] = a->dof[i];
        dofs[4 + i] = b->dof[i];
    }
    scatter(s->M, s->n, M, dofs, 8);
    scatter(s->K, s->n, K, dofs, 8);
    scatter(s->G[e->rotor], s->n, G, dofs, 8);
    double m2[4], k2[4];
    int tz[2] = {a->dof[IR_RZ], b->dof[IR_RZ]}, az[2] = {a->dof[IR_UZ], b->dof[IR_UZ]};
    if (tz[0] >= 0) {
        shaft_torsion_matrices(&p, m2, k2);
        scatter(s->M, s->n, m2, tz, 2);
        scatter(s->K, s->n, k2, tz, 2);
    }
    if (az[0] >= 0) {
        shaft_axial_matrices(&p, m2, k2);
        scatter(s->M, s->n, m2, az, 2);
        scatter(s->K, s->n, k2, az, 2);
    }
}

static void add_disk(const ir_model *m, const ir_disk *d, asm_system *s)
{
    double M[16], G[16];
    disk_lateral_matrices(d->mass, d->Id, d->Ip, M, G);
    const ir_node *nd = &m->nodes[d->node];
    scatter(s->M, s->n, M, nd->dof, 4);
    scatter(s->G[d->rotor], s->n, G, nd->dof, 4);
    if (nd->dof[IR_RZ] >= 0) AT(s->M, s->n, nd->dof[IR_RZ], nd->dof[IR_RZ]) += d->Ip;
    if (nd->dof[IR_UZ] >= 0) AT(s->M, s->n, nd->dof[IR_UZ], nd->dof[IR_UZ]) += d->mass;
}

/* One side of a bearing: its DOFs and station map (pedestal: x, y only). */
typedef struct side {
    int dofs[4];
    double T[8];
} side;

static side side_of(const ir_model *m, int node, double offset)
{
    side sd;
    const ir_node *nd = &m->nodes[node];
    for (int i = 0; i < 4; i++) sd.dofs[i] = nd->dof[i];
    bearing_station_map(nd->kind == IR_NODE_PEDESTAL ? 0.0 : offset, sd.T);
    return sd;
}

/* A += sa * T_pᵀ k T_q on the DOFs of sides p (rows) and q (columns). */
static void add_coupling(double *A, int n, const side *p, const side *q, const double k[4],
                         double sa)
{
    for (int i = 0; i < 4; i++) {
        if (p->dofs[i] < 0) continue;
        for (int j = 0; j < 4; j++) {
            if (q->dofs[j] < 0) continue;
            double v = 0;
            for (int r = 0; r < 2; r++)
                for (int c = 0; c < 2; c++) v += p->T[r * 4 + i] * k[r * 2 + c] * q->T[c * 4 + j];
            AT(A, n, p->dofs[i], q->dofs[j]) += sa * v;
        }
    }
}

static void add_spring(double *A, int n, const side *a, const side *b, const double k[4])
{
    add_coupling(A, n, a, a, k, 1.0);
    if (!b) return;
    add_coupling(A, n, a, b, k, -1.0);
    add_coupling(A, n, b, a, k, -1.0);
    add_coupling(A, n, b, b, k, 1.0);
}

static void add_axial(double *A, int n, int da, int db, double k)
{
    if (da < 0 || k == 0) return;
    AT(A, n, da, da) += k;
    if (db < 0) return;
    AT(A, n, da, db) -= k;
    AT(A, n, db, da) -= k;
    AT(A, n, db, db) += k;
}

static void add_bearing(const ir_model *m, const ir_bearing *b, asm_system *s)
{
    side a = side_of(m, b->node_a, b->offset_a), other;
    const side *pb = NULL;
    int zb = -1;
    if (b->node_b >= 0) {
        other = side_of(m, b->node_b, b->offset_b);
        pb = &other;
        zb = m->nodes[b->node_b].dof[IR_UZ];
    } else if (b->pedestal_node >= 0) {
        other = side_of(m, b->pedestal_node, 0.0);
        pb = &other;
    }
    add_spring(s->K, s->n, &a, pb, b->k);
    add_spring(s->C, s->n, &a, pb, b->c);
    int za = m->nodes[b->node_a].dof[IR_UZ];
    add_axial(s->K, s->n, za, zb, b->kzz);
    add_axial(s->C, s->n, za, zb, b->czz);
    if (b->pedestal_node >= 0) {
        const ir_node *p = &m->nodes[b->pedestal_node];
        for (int d = 0; d < 2; d++) {
            int i = p->dof[d];
            AT(s->M, s->n, i, i) += b->ped_mass;
            AT(s->K, s->n, i, i) += b->ped_k[d];
            AT(s->C, s->n, i, i) += b->ped_c[d];
        }
    }
}

int asm_build(const ir_model *m, asm_system *s)
{
    memset(s, 0, sizeof *s);
    int n = m->ndof;
    size_t nn = (size_t)n * (size_t)n;
    s->n = n;
    s->nrotors = m->nrotors;
    s->M = calloc(nn ? nn : 1, sizeof *s->M);
    s->C = calloc(nn ? nn : 1, sizeof *s->C);
    s->K = calloc(nn ? nn : 1, sizeof *s->K);
    s->G = calloc((size_t)(m->nrotors ? m->nrotors : 1), sizeof *s->G);
    if (!s->M || !s->C || !s->K || !s->G) goto oom;
    for (int r = 0; r < m->nrotors; r++)
        if (!(s->G[r] = calloc(nn ? nn : 1, sizeof **s->G))) goto oom;
    for (int e = 0; e < m->nelements; e++) add_shaft_element(m, &m->elements[e], s);
    for (int d = 0; d < m->ndisks; d++) add_disk(m, &m->disks[d], s);
    for (int b = 0; b < m->nbearings; b++) add_bearing(m, &m->bearings[b], s);
    for (int r = 0; r < m->nrotors; r++) { /* a drive: a torsional coupling to the speed law */
        const ir_rotor *ro = &m->rotors[r];
        if (ro->drive_node < 0) continue;
        int d = m->nodes[ro->drive_node].dof[IR_RZ];
        add_axial(s->K, s->n, d, -1, ro->drive_k);
        add_axial(s->C, s->n, d, -1, ro->drive_c);
    }
    return 0;
oom:
    asm_free(s);
    return -1;
}

void asm_free(asm_system *s)
{
    if (s->G)
        for (int r = 0; r < s->nrotors; r++) free(s->G[r]);
    free(s->G);
    free(s->M);
    free(s->C);
    free(s->K);
    memset(s, 0, sizeof *s);
}

void asm_damping(const asm_system *s, const double *speeds, double *D)
{
    size_t nn = (size_t)s->n * (size_t)s->n;
    memcpy(D, s->C, nn * sizeof *D);
    for (int r = 0; r < s->nrotors; r++) {
        double w = speeds[r];
        if (w == 0.0) continue;
        const double *G = s->G[r];
        for (size_t i = 0; i < nn; i++) D[i] += w * G[i];
    }
}
