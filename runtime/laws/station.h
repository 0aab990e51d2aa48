/*
 * station.h — the motion of a station of a rotor from the global state:
 * x_s = x + a θy, y_s = y − a θx for a station at axial offset a from its
 * node (rigid rotors), with the node's DOFs dof = {x, y, θx, θy} (−1: held).
 * Shared by the interpreter's probes (runtime/tsys.c) and generated solvers.
 */
#ifndef WHIRL_KERNEL_STATION_H
#define WHIRL_KERNEL_STATION_H

static inline void station_motion(const int dof[4], double offset, const double *q, const double *v,
                                  double xy[2], double vxy[2])
{
    xy[0] = dof[0] >= 0 ? q[dof[0]] : 0;
    xy[1] = dof[1] >= 0 ? q[dof[1]] : 0;
    vxy[0] = dof[0] >= 0 ? v[dof[0]] : 0;
    vxy[1] = dof[1] >= 0 ? v[dof[1]] : 0;
    if (offset != 0.0 && dof[2] >= 0) {
        xy[0] += offset * q[dof[3]];
        xy[1] -= offset * q[dof[2]];
        vxy[0] += offset * v[dof[3]];
        vxy[1] -= offset * v[dof[2]];
    }
}

#endif
