/*
 * bearing.h — linear bearing between a station and ground, a pedestal or
 * another rotor's station.
 *
 * A station at axial offset a from its node (rigid rotors; 0 on a shaft)
 * moves as x_s = x + a θy, y_s = y − a θx (θy = ∂x/∂z, θx = −∂y/∂z).
 * With d = u_A − u_B the relative station displacement, the bearing force
 * on A is f = −k d − c ḋ, with k = [kxx kxy; kyx kyy] (cross-coupling
 * kept, k need not be symmetric), and −f on B.
 */
#ifndef WHIRL_KERNEL_BEARING_H
#define WHIRL_KERNEL_BEARING_H

/* Station map T (2×4, row-major) from node DOFs (x, y, θx, θy). */
static inline void bearing_station_map(double a, double T[8])
{
    T[0] = 1.0, T[1] = 0.0, T[2] = 0.0, T[3] = a;
    T[4] = 0.0, T[5] = 1.0, T[6] = -a, T[7] = 0.0;
}

/* Force on side A from relative displacement d and velocity v. */
static inline void bearing_linear_force(const double k[4], const double c[4], const double d[2],
                                        const double v[2], double f[2])
{
    f[0] = -(k[0] * d[0] + k[1] * d[1]) - (c[0] * v[0] + c[1] * v[1]);
    f[1] = -(k[2] * d[0] + k[3] * d[1]) - (c[2] * v[0] + c[3] * v[1]);
}

#endif
