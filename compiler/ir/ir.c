/*
 * ir.c — creating, growing and freeing the IR, and small queries on it.
 */
#include "compiler/ir/ir.h"

#include "runtime/laws/line_switch.h"
#include "runtime/laws/speed_law.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

ir_model *ir_create(void)
{
    return calloc(1, sizeof(ir_model));
}

void ir_free(ir_model *m)
{
    if (!m) return;
    for (int i = 0; i < m->nrotors; i++) free(m->rotors[i].name);
    for (int i = 0; i < m->nstations; i++) free(m->stations[i].name);
    for (int i = 0; i < m->ndisks; i++) free(m->disks[i].name);
    for (int i = 0; i < m->nbearings; i++) {
        free(m->bearings[i].name);
        for (int j = 0; j < BEARING_NCOEF; j++) {
            free(m->bearings[i].tab[j].speed);
            free(m->bearings[i].tab[j].value);
        }
    }
    for (int i = 0; i < m->nrotors; i++) {
        free(m->rotors[i].table_t);
        free(m->rotors[i].table_w);
    }
    for (int i = 0; i < m->nnl; i++) free(m->nl[i].name);
    for (int i = 0; i < m->nforces; i++) free(m->forces[i].name);
    for (int i = 0; i < m->nmaneuvers; i++) {
        free(m->maneuvers[i].name);
        free(m->maneuvers[i].profile_t);
        free(m->maneuvers[i].profile_s);
    }
    free(m->maneuvers);
    free(m->events);
    free(m->triggers);
    for (int i = 0; i < m->nanalyses; i++) {
        ir_analysis *a = &m->analyses[i];
        for (int k = 0; k < a->nprobes; k++) free(a->probes[k].name);
        free(a->probes);
        free(a->measures);
        free(a->vary);
        free(a->vary_values);
        free(a->speed_values);
    }
    free(m->nl);
    free(m->forces);
    free(m->rotors);
    free(m->nodes);
    free(m->stations);
    free(m->elements);
    free(m->disks);
    free(m->bearings);
    free(m->analyses);
    free(m->source);
    free(m);
}

char *ir_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

/* Append one zeroed element of `size` bytes to *arr (count *n): its index,
   or −1 when out of memory (the array is left as it was). */
static int grow(void **arr, int *n, size_t size)
{
    if ((*n & (*n - 1)) == 0) { /* capacity doubles at powers of two */
        size_t cap = *n ? (size_t)*n * 2 : 1;
        void *p = realloc(*arr, cap * size);
        if (!p) return -1;
        *arr = p;
    }
    memset((char *)*arr + (size_t)*n * size, 0, size);
    return (*n)++;
}

#define GROW(m, field, count) grow((void **)&(m)->field, &(m)->count, sizeof *(m)->field)

int ir_add_rotor(ir_model *m)
{
    int i = GROW(m, rotors, nrotors);
    if (i < 0) return -1;
    m->rotors[i].speed_of = -1;
    m->rotors[i].speed_ratio = 1.0;
    return i;
}

int ir_add_node(ir_model *m)
{
    int i = GROW(m, nodes, nnodes);
    if (i < 0) return -1;
    for (int k = 0; k < IR_NLOCAL; k++) m->nodes[i].dof[k] = -1;
    return i;
}

int ir_add_station(ir_model *m)
{
    return GROW(m, stations, nstations);
}
int ir_element_layers(const ir_shaft_element *e, shaft_layer *out)
{
    shaft_layer own = {e->od, e->id, e->od2, e->id2, e->density, e->E, e->G, 1};
    out[0] = own;
    for (int i = 0; i < e->nlayers; i++) out[1 + i] = e->layers[i];
    return 1 + e->nlayers;
}

int ir_add_element(ir_model *m)
{
    return GROW(m, elements, nelements);
}
int ir_add_disk(ir_model *m)
{
    return GROW(m, disks, ndisks);
}

int ir_add_bearing(ir_model *m)
{
    int i = GROW(m, bearings, nbearings);
    if (i < 0) return -1;
    m->bearings[i].node_b = -1;
    m->bearings[i].pedestal_node = -1;
    m->bearings[i].speed_rotor = -1;
    return i;
}

int ir_add_analysis(ir_model *m)
{
    int i = GROW(m, analyses, nanalyses);
    if (i >= 0) m->analyses[i].maneuver = -1;
    return i;
}
int ir_add_maneuver(ir_model *m)
{
    return GROW(m, maneuvers, nmaneuvers);
}
int ir_add_event(ir_model *m)
{
    return GROW(m, events, nevents);
}

int ir_add_trigger(ir_model *m)
{
    return GROW(m, triggers, ntriggers);
}

const ir_maneuver *ir_maneuver_of(const ir_model *m, const ir_analysis *a)
{
    if (!a || a->maneuver < 0 || a->maneuver >= m->nmaneuvers) return NULL;
    return &m->maneuvers[a->maneuver];
}
int ir_add_nl(ir_model *m)
{
    return GROW(m, nl, nnl);
}
int ir_add_force(ir_model *m)
{
    return GROW(m, forces, nforces);
}

const char *ir_method_name(ir_method m)
{
    return m == IR_NEWMARK ? "newmark" : m == IR_RK4 ? "rk4" : "dp54";
}

const char *ir_analysis_name(ir_analysis_kind k)
{
    static const char *const names[] = {"modes",  "campbell",    "transient",    "unbalance",
                                        "sweep",  "bifurcation", "spectrum",     "waterfall",
                                        "static", "frf",         "critical_map", "stability",
                                        "hbm"};
    return k <= IR_ANALYSIS_HBM ? names[k] : "?";
}

const char *ir_frf_dir_name(int dir)
{
    static const char *const names[] = {"x", "y", "forward", "backward"};
    return dir >= 0 && dir <= IR_FRF_BACKWARD ? names[dir] : "?";
}

const char *ir_window_name(ir_window w)
{
    return w == IR_WINDOW_RECT ? "rect" : w == IR_WINDOW_HANN ? "hann" : "flattop";
}

/* The law of an independent rotor at t (runtime/laws/speed_law.h). */
static speed_law law_of(const ir_rotor *r)
{
    speed_law law = {(int)r->law, r->speed,  r->ramp_t0, r->ramp_t1, r->ramp_w0,
                     r->ramp_w1,  r->ntable, r->table_t, r->table_w};
    return law;
}

double ir_speed_break_after(const ir_model *m, double t)
{
    return ir_speed_break_switched(m, NULL, t);
}

double ir_speed_break_switched(const ir_model *m, const line_switch *sw, double t)
{
    double next = 1e300;
    for (int r = 0; r < m->nrotors; r++)
        if (m->rotors[r].speed_of < 0) {
            if (!sw && m->rotors[r].law == IR_SPEED_CONSTANT) continue; /* no break: 1e300 */
            speed_law law = law_of(&m->rotors[r]);
            double b = speed_law_next_break(&law, t);
            next = fmin(next, sw ? line_switch_break(&sw[r], b, t) : b);
        }
    return next;
}

/* Recursion depth bounded by the number of rotors (at most IR_MAX_ROTORS;
   the checker rejects loops of followers, and depth stops one anyway). */
static double peak_speed(const ir_model *m, int r, int depth)
{
    const ir_rotor *ro = &m->rotors[r];
    if (ro->speed_of >= 0 && ro->speed_of != r && depth < m->nrotors)
        return fabs(ro->speed_ratio) * peak_speed(m, ro->speed_of, depth + 1) +
               fabs(ro->speed_offset);
    speed_law law = law_of(ro);
    return speed_law_peak(&law);
}

double ir_rotor_peak_speed(const ir_model *m, int r)
{
    return peak_speed(m, r, 0);
}

void ir_speeds_at(const ir_model *m, double t, double *speed, double *accel, double *angle)
{
    ir_speeds_at_side(m, t, 1, speed, accel, angle);
}

void ir_speeds_at_side(const ir_model *m, double t, int side, double *speed, double *accel,
                       double *angle)
{
    ir_speeds_switched(m, NULL, t, side, speed, accel, angle);
}

void ir_speeds_switched(const ir_model *m, const line_switch *sw, double t, int side, double *speed,
                        double *accel, double *angle)
{
    /* independent rotors first, then followers in dependency order (the
       checker rejects loops, so nrotors passes suffice) */
    for (int r = 0; r < m->nrotors; r++)
        if (m->rotors[r].speed_of < 0) {
            const ir_rotor *ro = &m->rotors[r];
            if (sw && line_switch_covers(&sw[r], t, side)) {
                line_switch_at(&sw[r], t, side, &speed[r], &accel[r], &angle[r]);
            } else if (ro->law == IR_SPEED_CONSTANT) { /* speed_law_at_side's steps, in line */
                speed[r] = ro->speed, accel[r] = 0;
                angle[r] = ro->speed * t - ro->speed * 0.0; /* G(t) − G(0) */
            } else {
                speed_law law = law_of(ro);
                speed_law_at_side(&law, t, side, &speed[r], &accel[r], &angle[r]);
            }
        }
    for (int pass = 0; pass < m->nrotors; pass++)
        for (int r = 0; r < m->nrotors; r++) {
            const ir_rotor *ro = &m->rotors[r];
            if (ro->speed_of < 0) continue;
            int s = ro->speed_of;
            speed_law_follow(ro->speed_ratio, ro->speed_offset, t, speed[s], accel[s], angle[s],
                             &speed[r], &accel[r], &angle[r]);
        }
}

int ir_dofs_per_node(ir_dofset s)
{
    return s == IR_DOFS_LATERAL ? 4 : s == IR_DOFS_LATERAL_TORSION ? 5 : 6;
}

const char *ir_dofset_name(ir_dofset s)
{
    return s == IR_DOFS_LATERAL           ? "lateral"
           : s == IR_DOFS_LATERAL_TORSION ? "lateral+torsion"
                                          : "all";
}

const char *ir_local_dof_name(int local)
{
    static const char *const names[IR_NLOCAL] = {"x", "y", "rx", "ry", "rz", "z"};
    return local >= 0 && local < IR_NLOCAL ? names[local] : "?";
}

/* Speed of rotor r given the reference; recursion depth is bounded by the
   number of rotors because the checker rejects cycles. */
static double rotor_speed(const ir_model *m, int r, int ref, double speed, int depth)
{
    const ir_rotor *ro = &m->rotors[r];
    if (r == ref) return speed;
    if (ro->speed_of < 0 || depth > m->nrotors) return ro->speed;
    return ro->speed_ratio * rotor_speed(m, ro->speed_of, ref, speed, depth + 1) + ro->speed_offset;
}

void ir_rotor_speeds(const ir_model *m, int ref, double speed, double *speeds)
{
    for (int r = 0; r < m->nrotors; r++) speeds[r] = rotor_speed(m, r, ref, speed, 0);
}

_Static_assert((int)IR_SPEED_CONSTANT == SPEED_LAW_CONSTANT &&
                   (int)IR_SPEED_RAMP == SPEED_LAW_RAMP && (int)IR_SPEED_TABLE == SPEED_LAW_TABLE,
               "the IR's speed laws and the kernel's must agree");
