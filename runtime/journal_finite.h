/*
 * journal_finite.h — the finite-length plain journal bearing: Reynolds'
 * equation with both the circumferential and the axial pressure flow,
 * solved by finite differences on a grid over θ and z, with the Swift–Stieber
 * (Reynolds) cavitation condition (p ≥ 0 and ∂p/∂n = 0 where the film
 * ruptures) or Gümbel's (half-Sommerfeld: negative pressures dropped), and
 * the static equilibrium and linearised stiffness and damping of a loaded
 * journal from it (docs/physics.md §9i, "Finite length").  The frequency-
 * domain analyses use it for a journal with `model finite;`; in time the
 * journal's film is the short one (runtime/laws/journal.h).
 *
 * Dimensionless form.  With H = h/c = 1 − (d/c)·n(θ), ζ = z/R and the
 * pressure p = (μ R²/c²) Π, Reynolds' equation is
 *     ∂/∂θ (H³ ∂Π/∂θ) + ∂/∂ζ (H³ ∂Π/∂ζ) = −12 ū·n,   ū = (ḋ − (Ω/2) ẑ × d)/c,
 * with Π = 0 at the ends ζ = ±L/(2R); the force on the journal is
 * f = −(μ R⁴/c²) ∫∫ Π n dθ dζ.
 */
#ifndef WHIRL_JOURNAL_FINITE_H
#define WHIRL_JOURNAL_FINITE_H

enum { JFIN_REYNOLDS, JFIN_GUMBEL }; /* cavitation condition */

/* The grid: ntheta points round the bearing, nz intervals over the half
   length (the film is symmetric about the mid-plane). */
typedef struct {
    int ntheta, nz, cavitation;
    int feed; /* 1: Π = 0 on the line θ = π (the film starts there), ntheta even */
} jfin_grid;

/* The grid `model finite;` uses (docs/physics.md §9i: its error against
   the converged solution is below 0.3 % in the Sommerfeld number). */
#define JFIN_GRID_DEFAULT                                                                          \
    ((jfin_grid){.ntheta = 120, .nz = 12, .cavitation = JFIN_REYNOLDS, .feed = 1})

typedef struct jfin_work jfin_work;

/* Work space for one grid; NULL when out of memory. */
jfin_work *jfin_create(jfin_grid g);
void jfin_free(jfin_work *w);

/* The dimensionless film force F (f = μ R⁴/c² · F) of a bearing of length
   ratio ld = L/D on a journal at e = d/c moving with ū (1/s, above).
   0, or −1 when the cavitation iteration does not settle or LAPACK fails. */
int jfin_force(jfin_work *w, double ld, const double e[2], const double ubar[2], double F[2]);

/* A journal spinning at Ω > 0 at rest at eccentricity eps: the magnitude of
   the film force per μ Ω R⁴/c² (the load it carries), and the attitude φ
   (rad) from the load line to the line of centres, toward the spin.  The
   Sommerfeld number of Raimondi & Boyd, S = (R/c)² μ N/P (N in rev/s, P =
   W/(LD)), is 2 ld/(π load). */
int jfin_static(jfin_work *w, double ld, double eps, double *load, double *attitude);

/* The journal element (JOURNAL_PARAMS) with its static load at speed omega:
   the eccentricity that carries it (held at JOURNAL_EPS_MAX where the film
   cannot), and the linearised stiffness k and damping c (xx, xy, yx, yy;
   the force on the journal is −k δd − c δḋ) by central differences of the
   film force about that equilibrium.  1: done; 0: no load; −1: the solve
   failed (out of memory, or the cavitation iteration did not settle). */
int jfin_linear(const double *p, double omega, jfin_grid g, double k[4], double c[4], double *eps);

#endif
