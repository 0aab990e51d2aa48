/*
 * nlel.h — the nonlinear force element framework.
 *
 * An element acts at ports (points of rotors); each kind is a kernel in
 * runtime/laws/ (pure: force and its Jacobians from the ports' motion)
 * and one entry in the table of nlel.c.  The framework maps ports to global
 * DOFs (x_s = x + a θy, y_s = y − a θx for a station at offset a) and keeps
 * every force and Jacobian on S, the union of DOFs the elements touch, so
 * the integrators do nonlinear work only there.
 *
 * Adding a kind: a kernel header, an IR kind, a table row here, a grammar
 * and check rule (compiler/check_element.c), a docs/physics.md section.
 */
#ifndef WHIRL_NLEL_H
#define WHIRL_NLEL_H

#include "compiler/ir/ir.h"

#include <stddef.h>

enum { NL_MAX_PORTS = 2, NL_MAX_ELDOF = 12, NL_MAX_COORD = 8, NL_MAX_OUT = 8 };

/* The coordinates of a port: a station's (x, y); or (x, y, θz), adding the
   twist (torsion DOFs); or all six (x, y, θx, θy, θz, z). */
typedef enum nl_coords { NL_XY = 2, NL_XYT = 3, NL_ALL = 6 } nl_coords;

/* What a kernel sees: the ports' coordinates (coords per port), their
   rates and accelerations; the rotor's speed, angular acceleration and
   angle from its law, the second port's rotor's angle, and the time. */
typedef struct nl_motion {
    const double *q, *v, *a;
    double omega, alpha, theta, theta2, t;
} nl_motion;

/* A kernel: force f on the ports' coordinates, Jacobians with respect to
   q, v and a (row-major, m × m, m = coords · ports; dfda is zeroed by the
   caller and only kinds with inertia fill it), outputs for recording. */
typedef int (*nl_kernel)(const double *param, const nl_motion *mo, double *f, double *dfdq,
                         double *dfdv, double *dfda, double *out);

typedef struct nl_kind {
    ir_element_kind kind;
    const char *name;
    int nports;
    nl_coords coords; /* per port */
    int inertia;      /* the force depends on accelerations (dfda) */
    int nout;
    const char *const *out_names; /* "fn", "ft", ... */
    nl_kernel kernel;
    int stiffness_param; /* the parameter bounding its stiffness (N/m), −1 if none:
                            for the explicit step limit */
    int length_param;    /* a length setting Newton's tolerance scale, −1 if none */
} nl_kind;

typedef struct nl_inst {
    const nl_kind *kind;
    const ir_element *el;
    int rotor, rotor2; /* the ports' rotors (rotor2 = rotor for one port) */
    int ndof;                                  /* DOFs touched */
    int dof[NL_MAX_ELDOF];                     /* global DOF numbers */
    int s[NL_MAX_ELDOF];                       /* their positions in S */
    double T[NL_MAX_COORD * NL_MAX_ELDOF]; /* port coordinates = T · q_el */
} nl_inst;

typedef struct nl_set {
    int count;
    nl_inst *el;
    int ns; /* |S| */
    int *S; /* global DOF numbers, increasing */
    int inertia; /* some element's force depends on accelerations */
} nl_set;

const nl_kind *nl_kind_of(ir_element_kind k);

/* Does maxforce of this kind read its first output alone (a rub's normal
   force)?  Otherwise its first two outputs are (f_x, f_y). */
int nl_measures_normal(const nl_kind *k);

/* Build the element instances of a model.  0, or −1 with a message. */
int nl_build(const ir_model *ir, nl_set *set, char *err, size_t errsize);
void nl_free(nl_set *set);

/* Add each element's largest stiffness (nl_kind.stiffness_param, isotropic
   at its ports) to the diagonal of the n-vector kdiag: k Σ_r T_rj² on DOF j,
   r over the ports' x, y rows. */
void nl_add_stiffness_diagonal(const nl_set *set, double *kdiag);

/* The rotors' state from their laws: speeds, angular accelerations, angles. */
typedef struct nl_rotors {
    const double *w, *alpha, *theta;
} nl_rotors;

/* Forces of all elements at time t and global q, v, a (a may be NULL when
   no element has inertia): fS (ns) is overwritten; Jq, Jv, Ja (ns × ns,
   column-major) likewise if not NULL (Ja only with inertia); each
   element's outputs go to out[e · NL_MAX_OUT ...] if out is not NULL.
   Returns the number of elements in contact (kernel return values summed),
   or −1 (with the element in *bad) if a result is not finite. */
int nl_eval(const nl_set *set, double t, const double *q, const double *v, const double *a,
            const nl_rotors *rot, double *fS, double *Jq, double *Jv, double *Ja, double *out,
            int *bad);

#endif
