/*
 * quadrature.h — the 4-point Gauss–Legendre rule on [−1, 1], one table for
 * every law that integrates with it (shaft.h over an element's length,
 * axial_rub.h over a face's radius):
 *
 *     ∫₋₁¹ f(x) dx ≈ Σᵢ quad_gl4_w[i] f(quad_gl4_x[i]),  exact to degree 7.
 *
 * Nodes ±√(3/7 ∓ (2/7)√(6/5)), weights (18 ± √30)/36 (Abramowitz & Stegun,
 * Handbook of Mathematical Functions, 1964, table 25.4, n = 4), written to
 * 17 significant digits: each is the double nearest the exact value.
 * Pure data, so that it compiles pasted into a generated solver.
 */
#ifndef WHIRL_KERNEL_QUADRATURE_H
#define WHIRL_KERNEL_QUADRATURE_H

static const double quad_gl4_x[4] = {-0.86113631159405258, -0.33998104358485626,
                                     0.33998104358485626, 0.86113631159405258};
static const double quad_gl4_w[4] = {0.34785484513745385, 0.65214515486254614, 0.65214515486254614,
                                     0.34785484513745385};

#endif
