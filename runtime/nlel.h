/*
 * nlel.h — the nonlinear force element framework.
 *
 * An element acts at ports (points of rotors); each kind is a kernel in
 * runtime/kernels/ (pure: force and its Jacobians from the ports' motion)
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

#include "../compiler/ir.h"

#include <stddef.h>

enum { NL_MAX_PORTS = 2, NL_MAX_ELDOF = 4 * NL_MAX_PORTS, NL_MAX_OUT = 8 };

/* A kernel: ports' displacements q and velocities v (2 per port), the
   rotor's speed and angle (and the second port's rotor's angle); force f on the ports, Jacobians (row-major, 2·np square),
   outputs for recording. */
typedef int (*nl_kernel)(const double *param, const double *q, const double *v, double omega,
                         double theta, double theta2, double *f, double *dfdq, double *dfdv,
                         double *out);

typedef struct nl_kind {
    ir_element_kind kind;
    const char *name;
    int nports;
    int nout;
    const char *const *out_names; /* "fn", "ft", ... */
    nl_kernel kernel;
    int stiffness_param; /* the parameter bounding its stiffness (N/m), −1 if none:
                            for the explicit step limit */
} nl_kind;

typedef struct nl_inst {
    const nl_kind *kind;
    const ir_element *el;
    int rotor, rotor2; /* the ports' rotors (rotor2 = rotor for one port) */
    int ndof;                                  /* DOFs touched */
    int dof[NL_MAX_ELDOF];                     /* global DOF numbers */
    int s[NL_MAX_ELDOF];                       /* their positions in S */
    double T[2 * NL_MAX_PORTS * NL_MAX_ELDOF]; /* port coordinates = T · q_el */
} nl_inst;

typedef struct nl_set {
    int count;
    nl_inst *el;
    int ns; /* |S| */
    int *S; /* global DOF numbers, increasing */
} nl_set;

const nl_kind *nl_kind_of(ir_element_kind k);

/* Does maxforce of this kind read its first output alone (a rub's normal
   force)?  Otherwise its first two outputs are (f_x, f_y). */
int nl_measures_normal(const nl_kind *k);

/* Build the element instances of a model.  0, or −1 with a message. */
int nl_build(const ir_model *ir, nl_set *set, char *err, size_t errsize);
void nl_free(nl_set *set);

/* Add each element's largest stiffness (nl_kind.stiffness_param, isotropic
   at its ports) to the diagonal of the n-vector kdiag: k Σ_r T_rj² on DOF j. */
void nl_add_stiffness_diagonal(const nl_set *set, double *kdiag);

/* Forces of all elements at global q, v with rotor speeds and angles: fS (ns) is
   overwritten; Jq, Jv (ns × ns, column-major) likewise if not NULL; each
   element's outputs go to out[e · NL_MAX_OUT ...] if out is not NULL.
   Returns the number of elements in contact (kernel return values summed),
   or −1 (with the element in *bad) if a result is not finite. */
int nl_eval(const nl_set *set, const double *q, const double *v, const double *speeds,
            const double *angles, double *fS, double *Jq, double *Jv, double *out, int *bad);

#endif
