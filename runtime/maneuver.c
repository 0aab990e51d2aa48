/*
 * maneuver.c — a maneuver's matrices and loads on the assembled system
 * (maneuver.h), body by body from runtime/laws/maneuver.h: disks, point
 * masses and rigid bodies at their node (axial DOF included with `dofs
 * all`), shaft elements integrated over their length with their own shape functions (4-point Gauss,
 * exact for these polynomials), pedestal masses at their bearing's seat.
 */
#include "runtime/maneuver.h"

#include "runtime/laws/maneuver.h"
#include "runtime/laws/quadrature.h"
#include "runtime/laws/shaft.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The blocks and loads of one body, on its coordinates (x, y, θx, θy, θz). */
typedef struct mv_body {
    double D[MAN_NC * MAN_NC], K1[MAN_NC * MAN_NC], K2[MAN_NC * MAN_NC], K3[MAN_NC * MAN_NC];
    double fa[MAN_NC], fd[MAN_NC], fc[MAN_NC], fg[MAN_NC];
} mv_body;

static void add_band(band_mat *A, int i, int j, double v)
{
    if (A && v != 0.0) *band_at(A, i, j) += v;
}

/* Rows R (MAN_NC × nd) map the element's DOFs to the body's coordinates: add
   Rᵀ B R and Rᵀ f on the DOFs dofs[nd] (−1: held). */
static void scatter_body(mv_system *s, int rotor, const mv_body *b, const double *R,
                         const int *dofs, int nd)
{
    band_mat *K3 = s->nk > 2 ? s->K[MAN_K_SPIN + rotor] : NULL;
    for (int i = 0; i < nd; i++) {
        if (dofs[i] < 0) continue;
        for (int a = 0; a < MAN_NC; a++) {
            double ra = R[a * nd + i];
            if (ra == 0.0) continue;
            s->fa[dofs[i]] += ra * b->fa[a];
            s->fd[dofs[i]] += ra * b->fd[a];
            s->fc[dofs[i]] += ra * b->fc[a];
            s->fg[(size_t)rotor * s->n + dofs[i]] += ra * b->fg[a];
        }
        for (int j = 0; j < nd; j++) {
            if (dofs[j] < 0) continue;
            double d = 0, k1 = 0, k2 = 0, k3 = 0;
            for (int a = 0; a < MAN_NC; a++)
                for (int c = 0; c < MAN_NC; c++) {
                    double rr = R[a * nd + i] * R[c * nd + j];
                    if (rr == 0.0) continue;
                    int ac = a * MAN_NC + c;
                    d += rr * b->D[ac], k1 += rr * b->K1[ac];
                    k2 += rr * b->K2[ac], k3 += rr * b->K3[ac];
                }
            add_band(s->D, dofs[i], dofs[j], d);
            add_band(s->K[MAN_K_RATE], dofs[i], dofs[j], k1);
            add_band(s->K[MAN_K_SQUARE], dofs[i], dofs[j], k2);
            add_band(K3, dofs[i], dofs[j], k3);
        }
    }
}

/* A body of mass m, inertias Id, Ip (Jz of its twist) at global axial
   position z. */
static void body_at(const mv_system *s, double m, double Id, double Ip, double Jz, double z,
                    mv_body *b)
{
    const ir_maneuver *v = s->man;
    memset(b, 0, sizeof *b);
    double r[3] = {v->at[0], v->at[1], v->at[2] + z};
    maneuver_body_blocks(m, Id, Ip, v->omega, b->D, b->K1, b->K2, b->K3);
    maneuver_body_loads(m, Id, Ip, Jz, v->accel, v->omega, r, b->fa, b->fd, b->fc, b->fg);
}

static double node_z(const ir_model *ir, int node)
{
    const ir_node *nd = &ir->nodes[node];
    return nd->rotor >= 0 ? ir->rotors[nd->rotor].origin + nd->z : nd->z;
}

static void add_disks(const ir_model *ir, mv_system *s)
{
    double I6[MAN_NC * MAN_NC] = {0}; /* the node's x, y, θx, θy, θz, z (IR_UX … IR_UZ) */
    for (int i = 0; i < MAN_NC; i++) I6[i * MAN_NC + i] = 1;
    for (int d = 0; d < ir->ndisks; d++) {
        const ir_disk *dk = &ir->disks[d];
        mv_body b;
        body_at(s, dk->mass, dk->Id, dk->Ip, dk->Ip, node_z(ir, dk->node), &b);
        scatter_body(s, dk->rotor, &b, I6, ir->nodes[dk->node].dof, MAN_NC);
    }
}

static void add_pedestals(const ir_model *ir, mv_system *s)
{
    static const double R[2 * MAN_NC] = {1, 0, 0, 1}; /* x, y only */
    for (int i = 0; i < ir->nbearings; i++) {
        const ir_bearing *br = &ir->bearings[i];
        if (br->pedestal_node < 0 || br->ped_mass == 0.0) continue;
        mv_body b;
        body_at(s, br->ped_mass, 0, 0, 0, node_z(ir, br->node_a) + br->offset_a, &b);
        b.fg[0] = b.fg[1] = 0; /* not a rotor's: no spin */
        const int *d = ir->nodes[br->pedestal_node].dof;
        int dofs[2] = {d[IR_UX], d[IR_UY]};
        int rotor = ir->nodes[br->node_a].rotor;
        scatter_body(s, rotor, &b, R, dofs, 2);
    }
}

/* A shaft element: the bodies of its Gauss points, ρA, ρI, ρJ times the
   weight, on the rows of its shape functions (shaft.h's DOF order) — the
   uniform element's by 4 points, a tapered one's own (shaft_tapered_shape)
   with its section at each of 8 points, as its mass matrix is built. */
static void add_shaft(const ir_model *ir, const ir_shaft_element *e, mv_system *s)
{
    static const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
    static const double sy[4] = {1.0, -1.0, 1.0, -1.0};
    shaft_layer ly[SHAFT_MAX_LAYERS];
    int nly = ir_element_layers(e, ly), tapered = !shaft_layers_uniform(ly, nly);
    double L = e->length, ends[5];
    shaft_props p = shaft_with_theory(shaft_layers_at(ly, nly, L, 0.0), e->theory);
    shaft_tapered_basis t = {{0}, {0}};
    if (tapered) {
        shaft_tapered_integrals(ly, nly, L, e->theory, L, ends);
        t = shaft_tapered_solve(L, ends);
    }
    const ir_node *a = &ir->nodes[e->node1], *b = &ir->nodes[e->node2];
    enum { ND = 12 }; /* the lateral DOFs of both nodes, their twists, their axial DOFs */
    int dofs[ND];
    for (int i = 0; i < 4; i++) dofs[i] = a->dof[i], dofs[4 + i] = b->dof[i];
    dofs[8] = a->dof[IR_RZ], dofs[9] = b->dof[IR_RZ];
    dofs[10] = a->dof[IR_UZ], dofs[11] = b->dof[IR_UZ];
    double z1 = node_z(ir, e->node1);
    for (int q = 0; q < (tapered ? 8 : 4); q++) {
        double z, w, Nw[4], Nb[4], dNw[4], dNb[4], R[MAN_NC * ND] = {0};
        if (tapered) {
            shaft_gl8_on(L, q, &z, &w);
            p = shaft_with_theory(shaft_layers_at(ly, nly, L, z / L), e->theory);
            shaft_tapered_shape(ly, nly, L, e->theory, &t, z, Nw, Nb, dNw, dNb);
        } else {
            z = 0.5 * (1.0 + quad_gl4_x[q]) * L, w = 0.5 * quad_gl4_w[q] * L;
            shaft_shape(z / L, L, p.phi, Nw, Nb, dNw, dNb);
        }
        double xi = z / L;
        for (int j = 0; j < 4; j++) {
            R[0 * ND + ix[j]] = Nw[j];          /* x */
            R[1 * ND + iy[j]] = sy[j] * Nw[j];  /* y */
            R[2 * ND + iy[j]] = -sy[j] * Nb[j]; /* θx */
            R[3 * ND + ix[j]] = Nb[j];          /* θy */
        }
        R[4 * ND + 8] = 1.0 - xi, R[4 * ND + 9] = xi;   /* θz: the bar's linear twist */
        R[5 * ND + 10] = 1.0 - xi, R[5 * ND + 11] = xi; /* z: the bar's linear stretch */
        mv_body bd;
        body_at(s, w * p.rhoA, w * p.rotary * p.rhoI, w * p.rotary * p.rhoJ, w * p.rhoJ, z1 + z,
                &bd);
        scatter_body(s, e->rotor, &bd, R, dofs, ND);
    }
}

/* M u for a unit translation along axis d. */
static void unit_gravity(const ir_model *ir, const band_mat *M, int d, double *u, double *out)
{
    int n = M->n;
    memset(u, 0, (size_t)n * sizeof *u);
    for (int k = 0; k < ir->nnodes; k++)
        if (ir->nodes[k].dof[d] >= 0) u[ir->nodes[k].dof[d]] = 1.0;
    band_matvec(M, 1.0, u, 0.0, out);
}

static int alloc(mv_system *s, int n, int k, int nrot)
{
    s->nk = 2 + (s->man->omega[2] != 0.0 ? nrot : 0);
    s->D = band_create(n, k);
    s->K = calloc((size_t)s->nk, sizeof *s->K);
    s->fa = calloc((size_t)n + 1, sizeof *s->fa);
    s->fd = calloc((size_t)n + 1, sizeof *s->fd);
    s->fc = calloc((size_t)n + 1, sizeof *s->fc);
    s->fg = calloc((size_t)n * nrot + 1, sizeof *s->fg);
    if (!s->D || !s->K || !s->fa || !s->fd || !s->fc || !s->fg) return -1;
    for (int j = 0; j < s->nk; j++)
        if (!(s->K[j] = band_create(n, k))) return -1;
    return 0;
}

int mv_build(const ir_model *ir, const ir_maneuver *man, const band_mat *M, mv_system *s, char *err,
             size_t errsize)
{
    memset(s, 0, sizeof *s);
    s->man = man;
    s->n = ir->ndof;
    s->nrot = ir->nrotors;
    if (alloc(s, ir->ndof, ir->half_bandwidth, ir->nrotors)) goto oom;
    if (M) {
        s->gx = calloc((size_t)s->n + 1, sizeof *s->gx);
        s->gy = calloc((size_t)s->n + 1, sizeof *s->gy);
        s->gz = calloc((size_t)s->n + 1, sizeof *s->gz);
        double *u = calloc((size_t)s->n + 1, sizeof *u);
        int ok = s->gx && s->gy && s->gz && u;
        if (ok) {
            unit_gravity(ir, M, IR_UX, u, s->gx), unit_gravity(ir, M, IR_UY, u, s->gy);
            unit_gravity(ir, M, IR_UZ, u, s->gz); /* zero without axial DOFs */
        }
        free(u);
        if (!ok) goto oom;
    }
    memcpy(s->g0, ir->gravity, sizeof s->g0);
    const double *w = man->omega;
    s->wnorm = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (int i = 0; i < 3; i++) s->axis[i] = s->wnorm > 0 ? w[i] / s->wnorm : 0.0;
    /* ‖M⁻¹X‖ per unit coefficient, with G/M ≤ Ip/Id ≤ 2 as the gyroscopic drift's */
    s->rate_d = 2.0 * s->wnorm;
    s->rate_k[0] = 2.0 * s->wnorm;
    s->rate_k[1] = 2.0 * s->wnorm * s->wnorm;
    for (int e = 0; e < ir->nelements; e++) add_shaft(ir, &ir->elements[e], s);
    add_disks(ir, s);
    add_pedestals(ir, s);
    return 0;
oom:
    mv_free(s);
    snprintf(err, errsize, "out of memory for the terms of maneuver '%s' (%d DOFs)", man->name,
             ir->ndof);
    return -1;
}

void mv_free(mv_system *s)
{
    band_free(s->D);
    if (s->K)
        for (int j = 0; j < s->nk; j++) band_free(s->K[j]);
    free(s->K);
    free(s->fa), free(s->fd), free(s->fc), free(s->fg), free(s->gx), free(s->gy), free(s->gz);
    memset(s, 0, sizeof *s);
}

void mv_profile(const mv_system *s, double t, int side, double *sc, double *sdot, double *integ)
{
    maneuver_profile(s->man->nprofile, s->man->profile_t, s->man->profile_s, t, side, sc, sdot,
                     integ);
}

double mv_next_break(const mv_system *s, double t)
{
    return maneuver_break_after(s->man->nprofile, s->man->profile_t, t);
}

void mv_coefs(const mv_system *s, double sc, double sdot, const double *w, double *cd, double *ck)
{
    maneuver_coefs(s->nk, sc, sdot, w, cd, ck);
}

void mv_loads(const mv_system *s, double sc, double sdot, double integ, const double *w, double *f)
{
    maneuver_add_loads(s->n, s->nrot, s->fa, s->fd, s->fc, s->fg, s->gx, s->gy, s->gz, s->g0,
                       s->axis, s->wnorm, sc, sdot, integ, w, f);
}

static void add_scaled(band_mat *A, double c, const band_mat *X)
{
    if (c == 0.0) return;
    size_t len = (size_t)A->ld * A->n;
    for (size_t i = 0; i < len; i++) A->a[i] += c * X->a[i];
}

void mv_add_damping(const mv_system *s, double cd, band_mat *A)
{
    add_scaled(A, cd, s->D);
}

void mv_add_stiffness(const mv_system *s, const double *ck, band_mat *A)
{
    for (int j = 0; j < s->nk; j++) add_scaled(A, ck[j], s->K[j]);
}
