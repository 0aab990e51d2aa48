/*
 * dim.h — a physical dimension as exponents of metre, kilogram, second and
 * radian: the one type the front end's units (compiler/units.h) and the
 * generated solvers' --set parsing share.
 */
#ifndef WHIRL_DIM_H
#define WHIRL_DIM_H

typedef struct ast_dim {
    signed char m, kg, s, rad;
} ast_dim;

#endif
