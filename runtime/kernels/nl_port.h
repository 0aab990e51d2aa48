/*
 * nl_port.h — the map between a nonlinear element's ports and the global
 * DOFs it touches (runtime/nlel.h): port coordinates from q and v through
 * T (rows: x, y of each port; columns: the element's DOFs), and the force
 * and Jacobians back onto S, the union of DOFs all elements touch:
 *     f_el = Tᵀ f_port,   J_el = Tᵀ J_port T.
 * Shared by the interpreter (runtime/nlel.c) and generated solvers.
 */
#ifndef WHIRL_KERNEL_NL_PORT_H
#define WHIRL_KERNEL_NL_PORT_H

#include <stddef.h>

enum { NL_PORT_MAXDOF = 8 }; /* the row stride of T: NL_MAX_ELDOF */

/* Port motion pq, pv (m = 2·ports values) of an element with nd DOFs. */
static inline void nl_port_gather(const double *T, const int *dof, int nd, int m, const double *q,
                                  const double *v, double *pq, double *pv)
{
    for (int r = 0; r < m; r++) pq[r] = pv[r] = 0.0;
    for (int r = 0; r < m; r++)
        for (int j = 0; j < nd; j++) {
            double t = T[r * NL_PORT_MAXDOF + j];
            pq[r] += t * q[dof[j]];
            pv[r] += t * v[dof[j]];
        }
}

/* Add the port force f onto fS at the element's positions s in S. */
static inline void nl_port_scatter_force(const double *T, const int *s, int nd, int m,
                                         const double *f, double *fS)
{
    for (int j = 0; j < nd; j++) {
        double acc = 0;
        for (int r = 0; r < m; r++) acc += T[r * NL_PORT_MAXDOF + j] * f[r];
        fS[s[j]] += acc;
    }
}

/* Add the port Jacobians dq, dv (m × m, row-major) onto Jq, Jv (ns × ns,
   column-major). */
static inline void nl_port_scatter_jacobian(const double *T, const int *s, int nd, int m, int ns,
                                            const double *dq, const double *dv, double *Jq,
                                            double *Jv)
{
    for (int i = 0; i < nd; i++)
        for (int j = 0; j < nd; j++) {
            double aq = 0, av = 0;
            for (int r = 0; r < m; r++)
                for (int c = 0; c < m; c++) {
                    double w = T[r * NL_PORT_MAXDOF + i] * T[c * NL_PORT_MAXDOF + j];
                    aq += w * dq[r * m + c];
                    av += w * dv[r * m + c];
                }
            Jq[(size_t)s[j] * ns + s[i]] += aq;
            Jv[(size_t)s[j] * ns + s[i]] += av;
        }
}

#endif
