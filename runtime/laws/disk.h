/*
 * disk.h — rigid disk (or rigid-rotor body, or point mass) at a node.
 *
 * Friswell et al. 2010, §5.3, eqs. (5.23)–(5.24): on local DOFs
 * (x, y, θx, θy) the mass matrix is diag(m, m, Id, Id) and the gyroscopic
 * matrix per rad/s of spin has G[θx][θy] = +Ip, G[θy][θx] = −Ip, so that
 *     Id θ̈x + Ω Ip θ̇y = Mx,   Id θ̈y − Ω Ip θ̇x = My.
 * With torsion on, θz carries Ip; with axial motion on, z carries m.
 */
#ifndef WHIRL_KERNEL_DISK_H
#define WHIRL_KERNEL_DISK_H

/* Lateral matrices, row-major 4×4. */
static inline void disk_lateral_matrices(double m, double Id, double Ip, double M[16], double G[16])
{
    for (int i = 0; i < 16; i++) M[i] = G[i] = 0.0;
    M[0] = M[5] = m;
    M[10] = M[15] = Id;
    G[2 * 4 + 3] = Ip;
    G[3 * 4 + 2] = -Ip;
}

#endif
