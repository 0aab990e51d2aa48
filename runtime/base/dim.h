/*
 * dim.h — a physical dimension as exponents of metre, kilogram, second and
 * radian: the one type the front end's units (runtime/base/units.h) and the
 * generated solvers' --set parsing share.
 */
#ifndef WHIRL_DIM_H
#define WHIRL_DIM_H

typedef struct unit_dim {
    signed char m, kg, s, rad;
} unit_dim;

#endif
