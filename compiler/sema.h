/*
 * sema.h — internals shared by the checker's files: the checker context,
 * the symbol table, expression evaluation and field access helpers.
 * Not a public interface; compiler/check.h is.
 */
#ifndef WHIRL_SEMA_H
#define WHIRL_SEMA_H

#include "grammar/ast.h"
#include "runtime/base/diag.h"
#include "compiler/model.h"
#include "compiler/check.h"
#include "compiler/names.h"
#include "runtime/base/units.h"

#include <stdbool.h>

typedef enum sym_kind {
    SYM_PARAM,
    SYM_MATERIAL,
    SYM_ROTOR,
    SYM_BEARING,
    SYM_ELEMENT, /* a nonlinear force element (runtime/laws/kinds.h) */
    SYM_FORCE,
    SYM_MANEUVER,
} sym_kind;

typedef struct sym {
    const char *name;
    sym_kind kind;
    ast_stmt *stmt;
    int index; /* position in the model array of its kind, once checked */
    int dup;   /* defined twice: reported once, uses stay silent */
} sym;

/* Memo of one evaluated expression (params and fields are evaluated once). */
typedef struct memo {
    const ast_expr *key;
    int state; /* MEMO_VISITING, MEMO_DONE, MEMO_FAILED */
    double value;
    unit_dim dim;
} memo;

/* Open-addressing table keyed by expression pointer; cap is a power of two. */
typedef struct memo_table {
    memo *slots;
    int n, cap;
} memo_table;

/* Values set from outside the file (CLI, scripts, sweeps): a param by name,
   or a field by path ("R1.clearance", "LP.speed", "LP.LPC.mass"). */
typedef struct check_override {
    const char *name;
    double value; /* SI */
    unit_dim dim;
    int si;   /* takes the dimension of what it sets */
    int form; /* OVR_ONE, OVR_RANGE, OVR_PAIR (check.h) */
    double value2;
    unit_dim dim2;
    const char *text; /* OVR_TABLE: the table's text */
    int used;
    int reported; /* a dimension mismatch already said */
} check_override;

typedef struct chk {
    ast_file *file;
    diag_ctx *diag;
    sym *syms;
    int nsyms, capsyms;
    name_table sym_index;          /* name → position in syms */
    memo_table values;             /* params and fields evaluated so far */
    memo_table scratch;            /* speed probing and dependency walks */
    memo_table *memo;              /* the table in use */
    int quiet;                     /* evaluate without reporting (speed probing) */
    const ast_expr *override_expr; /* evaluate this expression as override_value */
    double override_value;
    check_override *overrides;
    int noverrides;
    int seen_dofs;      /* a `dofs` statement was checked */
    int eval_depth;     /* expressions being evaluated, one within another */
    int ref_depth;      /* references to params and fields being evaluated, nested */
    int depth_reported; /* CHECK_MAX_EVAL_DEPTH or CHECK_MAX_REF_DEPTH exceeded, said once */
    int rotors_refused; /* more than IR_MAX_ROTORS rotors, said once */
    model *m;
} chk;

/* Evaluation recurses: through the operations of an expression (each at
   most PARSE_MAX_EXPR_DEPTH deep) and into the params and fields it names
   that are not evaluated yet.  Both nestings are bounded, so a chain of
   params or fields written in reverse order of use is an error at the
   reference that goes too deep, not a stack overflow. */
enum { CHECK_MAX_EVAL_DEPTH = 1000, CHECK_MAX_REF_DEPTH = 200 };

/* A value as evaluated: SI number and dimension. */
typedef struct value {
    double v;
    unit_dim dim;
    bool ok;
} value;

/* --- memory (check.c) ---
   Out of memory is reported once (diag_oom) and stops the checking at the
   next statement; the functions below return NULL then. */
/* p grown (or shrunk) to n elements of `size` bytes; on failure p is left
   as it was. */
void *chk_realloc(chk *c, void *p, size_t n, size_t size);
/* n zeroed elements of `size` bytes. */
void *chk_calloc(chk *c, size_t n, size_t size);
/* A copy of s[0..n) in the tree's arena. */
const char *chk_strdup(chk *c, const char *s, size_t n);

/* --- symbols (check.c) --- */
sym *sym_find(chk *c, const char *name);
const char *sym_kind_name(sym_kind k);
/* A name like `name` among the symbols of kind `kind` (−1: any), or NULL. */
const char *sym_suggest(chk *c, const char *name, int kind);
/* Top-level statement words (for hints). */
int is_top_level_word(const char *w);

/* --- evaluation (eval.c) --- */
void memo_clear(memo_table *t);
void memo_free(memo_table *t);
/* True if this expression was evaluated before and failed (already reported). */
bool memo_failed(chk *c, const ast_expr *e);
/* Forget the evaluations that failed: evaluated again when next used. */
void memo_forget_failed(memo_table *t);
/* The override for field `field` of block `owner` (NULL: a param named
   field), or NULL.  Marks it used. */
check_override *override_find(chk *c, const char *owner, const char *field);
/* Apply an override to a value just evaluated with dimension `dim`:
   false (reported) if the dimensions disagree. */
bool override_apply(chk *c, check_override *o, unit_dim dim, double *v);
/* The same for a field of two values written in the given form (OVR_RANGE:
   `sector A .. B`, OVR_PAIR: `offset DX, DY`): both replaced. */
bool override_apply2(chk *c, check_override *o, int form, unit_dim dim, double v[2]);

/* Report an error unless the checker is probing quietly. */
#define CHK_ERROR(c, loc, ...)                                                                     \
    do {                                                                                           \
        if (!(c)->quiet) diag_error((c)->diag, (loc), __VA_ARGS__);                                \
    } while (0)
value eval_expr(chk *c, const ast_expr *e);
/* The value of a param (evaluated once, errors reported once). */
value eval_param(chk *c, sym *y);
/* Evaluate and require a dimension given as a unit string ("N/m"; NULL:
   dimensionless).  `what` names the field in messages. */
bool eval_as(chk *c, const ast_expr *e, const char *unit, const char *what, double *out);
/* Value of a field statement inside a block: `speed` of rotor LP. */
ast_stmt *block_field(const ast_stmt *block, const char *name);
/* Rotors whose `speed` the expression depends on (directly or through
   params and fields).  Writes up to `max` rotor symbol pointers. */
int speed_dependencies(chk *c, const ast_expr *e, sym **out, int max);

/* --- fields of a block and pairs of a statement (fields.c) --- */
enum {
    FLD_REQUIRED = 1,
    FLD_POSITIVE = 2, /* > 0 */
    FLD_NONNEG = 4,   /* >= 0 */
};

typedef struct fieldset {
    chk *c;
    const ast_stmt *block; /* the statement whose body holds the fields */
    const char *what;      /* "material 'steel'" for messages */
    const char *owner;     /* path of the block for overrides ("R1", "LP.LPC"), or NULL */
    const char *known[48]; /* field names asked for (for did-you-mean) */
    int nknown;
    const char *missing[8]; /* required fields not given */
    int nmissing;
    unsigned char *used; /* per body statement */
} fieldset;

/* Out of memory (reported) opens the fields of an empty block instead. */
void fields_begin(fieldset *fs, chk *c, const ast_stmt *block, const char *what);
/* Unknown fields are reported here; releases the fieldset. */
void fields_end(fieldset *fs);
/* The one body statement with this head (duplicates reported), or NULL. */
const ast_stmt *field_stmt(fieldset *fs, const char *name);
/* The first body statement with this head, without marking or reporting
   anything (for its place in a message, or whether it is there). */
const ast_stmt *field_find(const fieldset *fs, const char *name);
/* Mark a sub-block kind as known (handled by the caller's own loop). */
void field_known(fieldset *fs, const char *name);
bool field_number(fieldset *fs, const char *name, const char *unit, unsigned flags, double *out);
bool field_int(fieldset *fs, const char *name, int lo, int hi, unsigned flags, int *out);
/* A bare name value (`material steel;`); returns it and its location. */
const char *field_name(fieldset *fs, const char *name, unsigned flags, src_loc *loc);
/* A field naming one of n choices ("method newmark;"): its index, dflt
   when absent or unknown (an unknown name is reported, with a suggestion;
   list says the choices). */
int field_choice(chk *c, fieldset *fs, const char *key, const char *const *names, int n, int dflt,
                 const char *list);
/* The statement must be `name value;` with no pairs and no body. */
bool stmt_plain(chk *c, const ast_stmt *s);
/* `name X, Y;` (s may be NULL: nothing given), both in unit. */
bool stmt_pair(chk *c, const ast_stmt *s, const char *unit, const char *what, double out[2]);
/* Field `name` of fs as `name A, B;` (stmt_pair), a --set of it applied:
   true when absent. */
bool field_pair(fieldset *fs, const char *name, const char *unit, double out[2]);

typedef struct pairset {
    chk *c;
    const ast_stmt *stmt;
    unsigned char used[32];
    const char *known[16];
    int nknown;
} pairset;

void pairs_begin(pairset *ps, chk *c, const ast_stmt *s);
void pairs_end(pairset *ps);
const ast_expr *pair_value(pairset *ps, const char *key);
bool pair_number(pairset *ps, const char *key, const char *unit, unsigned flags, double *out);

/* Range checks with a message naming the field and the value. */
bool check_range(chk *c, src_loc loc, const char *what, double v, unsigned flags, const char *unit);
/* How a unit string reads in messages: "rad/s" → "an angular speed (rad/s, rpm or Hz)". */
const char *unit_description(const char *unit);

/* --- statement checkers --- */
void check_material(chk *c, const ast_stmt *s);
void check_rotor(chk *c, const ast_stmt *s, sym *y);
void check_rigid(chk *c, const ast_stmt *s, sym *y);
void check_rotor_speeds(chk *c);
void check_bearing(chk *c, const ast_stmt *s);
/* `seal NAME at PLACE { … }`: a bearing between rotor and casing, flagged. */
void check_seal(chk *c, const ast_stmt *s);
/* A bearing's coefficients tabulated against speed (check_coef_table.c):
   `kxx table { point 3000 rpm, 1.2e8 N/m; … }` (s is that statement; i its
   coefficient) and `coefficients "file.csv";`.  False if wrong (reported). */
bool check_coef_table(chk *c, const ast_stmt *s, int i, ir_coef_table *out);
bool check_coef_csv(chk *c, const ast_stmt *s, m_bearing *b);
void check_analysis(chk *c, const ast_stmt *s);
void check_rub(chk *c, const ast_stmt *s);
void check_rolling(chk *c, const ast_stmt *s);
void check_crack(chk *c, const ast_stmt *s);
void check_misalignment(chk *c, const ast_stmt *s);
void check_force(chk *c, const ast_stmt *s);
void check_gravity(chk *c, const ast_stmt *s);
/* Maneuvers (check_maneuver.c): the block, and an analysis's `maneuver M;`
   (its index, −1 when absent or wrong, reported). */
void check_maneuver(chk *c, const ast_stmt *s);
int check_maneuver_ref(chk *c, fieldset *fs, ir_analysis_kind kind);
/* `events { at T { ... } }` (check_events.c), and the timeline once all
   are read: sorted by time, against the transients. */
void check_events(chk *c, const ast_stmt *s);
void check_event_timeline(chk *c);
/* `damping modal ZETA;` or `damping modal { mode N, ZETA; default ZETA; }` (check_modal.c). */
void check_modal_damping(chk *c, const ast_stmt *s);
/* Axial and torsional elements (check_axial.c). */
void check_axial_rub(chk *c, const ast_stmt *s);
void check_drive(chk *c, const ast_stmt *s);
bool check_steady_force(chk *c, fieldset *fs, m_force *f);
void check_spins(chk *c);
bool check_method_allowed(chk *c, src_loc loc, ir_method method);
/* Shared by the element checkers (check_element.c). */
bool element_begin(chk *c, const ast_stmt *s, const char *kind, const char *label, m_place *at,
                   const ast_expr **where, fieldset *fs, char what[128]);

/* --- nonlinear elements through their law's schema (check_law.c) --- */
/* Parameter i of kind k as the field of its name (its unit, default,
   constraints, range; extra: flags on top of the schema's, such as
   LAW_REQUIRED), into p[i]; skipped when its condition does not hold.
   False if it is wrong, or required and missing (reported either way). */
bool law_field(fieldset *fs, const law_kind *k, int i, unsigned extra, double *p);
/* Every plain field (LAW_FIELD) of the kind. */
bool law_fields(fieldset *fs, const law_kind *k, double *p);
/* `WORD NAME at PLACE {`: e zeroed, named, placed, its parameters at
   their defaults; the fieldset opened (close it with fields_end). */
bool law_element_begin(chk *c, const ast_stmt *s, law_kind_id kind, m_element *e,
                       const ast_expr **where, fieldset *fs, char what[128]);
/* The second port's field (k->port2: `casing BODY.STATION;`), if given. */
bool law_port2(chk *c, fieldset *fs, const law_kind *k, m_element *e);
/* The DOF set the kind needs (k->dofs), or an error at loc. */
bool law_dofs(chk *c, src_loc loc, const law_kind *k, const char *what);
/* The DOF set needed (LAW_NEEDS_TORSION, LAW_NEEDS_ALL) by what acts at loc. */
bool needs_dofs(chk *c, src_loc loc, const char *what, int needs);
/* Append a checked element to the model. */
void add_element(chk *c, const m_element *e);
/* An element whose fields are all plain ones: place, fields, second port. */
void check_law_element(chk *c, const ast_stmt *s, law_kind_id kind);
/* Analyses that integrate in time (check_sim.c); false if s is not one. */
/* `speeds FROM .. TO step STEP;` of a campbell or unbalance analysis, into
   a->from, a->to, a->step (rad/s): increasing, at most max_speeds. */
void check_speed_range(chk *c, fieldset *fs, m_analysis *a, const char *kind, int max_speeds);
bool check_sim_analysis(chk *c, const ast_stmt *s, m_analysis *a, const char *kind);
/* A station probe of a at place e (`what` names the field in messages): its
   index (one already there by that name), or −1 (reported). */
int check_station_probe(chk *c, m_analysis *a, const ast_expr *e, const char *what);
/* Probe p added to a: its index (one already there by that name), or −1
   (reported). */
int check_add_probe(chk *c, m_analysis *a, m_probe p);
/* `analysis critical_map { ... }`, `analysis stability { ... }`
   (check_api617.c). */
void check_api617_analysis(chk *c, const ast_stmt *s, m_analysis *a, int stability);
/* `analysis frf { ... }` (check_frf.c). */
void check_frf_analysis(chk *c, const ast_stmt *s, m_analysis *a);
/* `analysis hbm { ... }` (check_hbm.c). */
void check_hbm_analysis(chk *c, const ast_stmt *s, m_analysis *a);
/* A sweep's `vary PATH over FROM .. TO step STEP;` (check_sim.c). */
void check_vary(chk *c, fieldset *fs, m_analysis *a);
/* An angle written with its unit (`200 rev`); a plain number is refused. */
bool eval_angle(chk *c, const ast_expr *e, const char *what, double *out);
bool check_place(chk *c, const ast_expr *e, const char *what, m_place *out);
/* `damping rayleigh ALPHA, BETA;` (check_damping.c): the value v of a
   statement or a section's pair (at: where to point when it is missing),
   α ≥ 0 in 1/s, β ≥ 0 in s; false (reported) if wrong. */
bool check_damping_value(chk *c, const ast_expr *v, src_loc at, double *alpha, double *beta);
/* The block's `damping` field, if given (true when absent). */
bool check_damping_field(chk *c, fieldset *fs, double *alpha, double *beta);
/* Name a material: `steel`; −1 with a message (and a suggestion) if it is not one. */
int check_material_ref(chk *c, const ast_expr *e, const char *what);
/* A section's geometry (check_section.c): a diameter `65 mm` or a cone's
   `60 mm .. 40 mm` (left end, right end) into *left, *right, checked
   against flags; the section's inner diameters below its outer ones at
   both ends (ide: where to point); the `layer`s of its block. */
bool check_diameters(chk *c, const ast_expr *e, const char *what, unsigned flags, double *left,
                     double *right);
bool check_section_tube(chk *c, const ast_expr *ide, m_section *sec);
bool check_section_layers(chk *c, const ast_stmt *s, m_section *sec);

#endif
