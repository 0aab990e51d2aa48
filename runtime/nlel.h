/*
 * nlel.h — the nonlinear force element framework of the interpreter.
 *
 * An element acts at ports (points of rotors); its kind (runtime/laws/
 * kinds.h) names the law that computes its force and Jacobians from the
 * ports' motion.  The framework maps ports to global DOFs (x_s = x + a θy,
 * y_s = y − a θx for a station at offset a) and keeps every force and
 * Jacobian on S, the union of DOFs the elements touch, so the integrators
 * do nonlinear work only there.  A new kind needs nothing here
 * (docs/architecture.md, "Adding an element").
 */
#ifndef WHIRL_NLEL_H
#define WHIRL_NLEL_H

#include "compiler/ir/ir.h"
#include "runtime/laws/kinds.h"

#include <stddef.h>

enum { NL_MAX_PORTS = 2, NL_MAX_ELDOF = 12, NL_MAX_COORD = 8, NL_MAX_OUT = 8 };

/* What nl_eval returns instead of the elements in contact: a force that is
   not finite, or a state beyond an element's law (LAW_BEYOND). */
enum { NL_NOT_FINITE = -1, NL_BEYOND = -2 };

typedef struct nl_inst {
    const law_kind *kind;
    const ir_element *el;
    double param[LAW_MAX_PARAMS]; /* the law's parameters: el's, as events change them */
    double on;                    /* 1; 0 while an event disables it: no force, outputs 0 */
    int rotor, rotor2;            /* the ports' rotors (rotor2 = rotor for one port) */
    int ndof;                     /* DOFs touched */
    int dof[NL_MAX_ELDOF];        /* global DOF numbers */
    int s[NL_MAX_ELDOF];          /* their positions in S */
    double T[NL_MAX_COORD * NL_MAX_ELDOF]; /* port coordinates = T · q_el */
    int m;                                 /* port coordinates: kind->coords · ports */
    /* T's nonzero entries (nlel.c's port_terms), kg a row and ks a column
       at most: row r's columns and coefficients gcol/gcoef[r · NL_MAX_ELDOF
       + k] and column j's rows and coefficients srow/scoef[j · NL_MAX_COORD
       + k] for k < kg (ks), in T's order, padded with coefficients 0. */
    int kg, ks;
    int shape; /* nd, m, kg, ks as one key (nlel.c's NL_SHAPE_KEY) */
    unsigned char gcol[NL_MAX_COORD * NL_MAX_ELDOF], srow[NL_MAX_ELDOF * NL_MAX_COORD];
    double gcoef[NL_MAX_COORD * NL_MAX_ELDOF], scoef[NL_MAX_ELDOF * NL_MAX_COORD];
    void
        *ctx; /* law_motion.ctx: an ir_extern's, a rolling bearing's cage (rolling_cage), or NULL */
} nl_inst;

typedef struct nl_set {
    int count;
    nl_inst *el;
    int ns;                    /* |S| */
    int *S;                    /* global DOF numbers, increasing */
    int inertia;               /* some element's force depends on accelerations */
    struct rolling_cage *cage; /* the rolling bearings' cage geometry, their ctx */
} nl_set;

/* Build the element instances of a model: ir->nl's, then ir->ext's (a
   script's forces).  0, or −1 with a message. */
int nl_build(const ir_model *ir, nl_set *set, char *err, size_t errsize);
void nl_free(nl_set *set);

/* Add each element's largest stiffness (law_kind.stiffness, isotropic
   at its ports) to the diagonal of the n-vector kdiag: k Σ_r T_rj² on DOF j,
   r over the ports' x, y rows. */
void nl_add_stiffness_diagonal(const nl_set *set, double *kdiag);

/* The rotors' state from their laws: speeds, angular accelerations, angles.
   theta_el, when not NULL, gives each element its own angles (2 per
   element: the ports' rotors') in place of its rotors' theta: a torus of
   harmonic balance (runtime/hbm_torus.h) hands a rolling bearing's cage
   its angle on the torus, which no rotor's angle is. */
typedef struct nl_rotors {
    const double *w, *alpha, *theta;
    const double *theta_el;
} nl_rotors;

/* Forces of all elements at time t and global q, v, a (a may be NULL when
   no element has inertia): fS (ns) is overwritten; Jq, Jv, Ja (ns × ns,
   column-major) likewise if not NULL (Ja only with inertia); each
   element's outputs go to out[e · NL_MAX_OUT ...] if out is not NULL.
   Returns the number of elements in contact (kernel return values summed);
   NL_NOT_FINITE (the element in *bad) if a force is not finite; or, with
   every force and Jacobian filled, NL_BEYOND (the first such element in
   *bad) if the state is beyond an element's law. */
int nl_eval(const nl_set *set, double t, const double *q, const double *v, const double *a,
            const nl_rotors *rot, double *fS, double *Jq, double *Jv, double *Ja, double *out,
            int *bad);

#endif
