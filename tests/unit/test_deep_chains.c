/*
 * test_deep_chains.c — untrusted model files cannot overflow the stack of
 * the front end.
 *
 * Generates models with chains of every kind of reference, far longer
 * than the front end's bounds (docs/language.md, "Limits"): params that
 * each use the next (written in reverse order of use, and in a loop),
 * fields of materials and bearings, params and fields alternating, rotor
 * speeds that follow one another, long operator chains, nested
 * parentheses, signs, powers, calls and blocks, and expressions deep
 * enough that a few of them chained exceed the evaluation bound.  Each
 * must give its error at the reference or operation that goes too deep
 * (file:line:col, computed here from the generated text), never a crash;
 * chains within the bounds must compile, with the values they stand for.
 * Sizes (LONG, BLOCKS below) are past where the old recursion overflowed.
 */
#include "compiler/front.h"
#include "tests/support/testlib.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* The bounds (compiler/sema.h, grammar/parse.h, grammar/parser.y). */
enum { MAX_REFS = 200, MAX_EVAL = 1000, MAX_EXPR = 500, MAX_ROTORS = 64 };
/* Chains of params and expressions: 30 000 (the old release build
   overflowed from 30 000 params); of blocks: 3 000 (the old ASan build
   overflowed from 1 000–2 000 params, 3 000 rotors; each block costs the
   checker more than a param). */
enum { LONG = 30000, BLOCKS = 3000 };

/* --- a growing text ------------------------------------------------------ */

typedef struct text {
    char *s;
    size_t n, cap;
    int lines; /* newlines so far */
} text;

static void put(text *t, const char *fmt, ...)
{
    va_list ap, aq;
    va_start(ap, fmt);
    va_copy(aq, ap);
    int len = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (t->n + (size_t)len + 1 > t->cap) {
        t->cap = 2 * (t->n + (size_t)len + 1);
        t->s = realloc(t->s, t->cap);
        if (!t->s) exit(2);
    }
    vsnprintf(t->s + t->n, (size_t)len + 1, fmt, aq);
    va_end(aq);
    for (int i = 0; i < len; i++) t->lines += t->s[t->n + (size_t)i] == '\n';
    t->n += (size_t)len;
}

/* `s` repeated n times. */
static void repeat(text *t, const char *s, int n)
{
    for (int i = 0; i < n; i++) put(t, "%s", s);
}

static const char *const MATERIAL =
    "material steel { density 7810 kg/m^3; E 211 GPa; G 81.2 GPa; }\n";

static void rotor(text *t, const char *name, const char *speed)
{
    put(t,
        "rotor %s { speed %s; shaft steel { section 500 mm od 40 mm elements 2; } "
        "disk D at 250 mm { mass 5 kg; Ip 0.01 kg*m^2; Id 0.005 kg*m^2; } }\n",
        name, speed);
}

/* One rotor on two bearings: a model that checks, whatever comes before. */
static void machine(text *t)
{
    put(t, "%s", MATERIAL);
    rotor(t, "R", "3000 rpm");
    put(t, "bearing B1 at R:0 mm { k 1e6 N/m; }\nbearing B2 at R:500 mm { k 1e6 N/m; }\n");
}

/* --- expectations -------------------------------------------------------- */

/* The model must fail with an error at line:col (col 0: any column) whose
   message contains `message`. */
static void expect_error(const char *what, text *t, int line, int col, const char *message)
{
    char *out = test_compile_errors(t->s);
    char want[128];
    if (col > 0)
        snprintf(want, sizeof want, "test.rotor:%d:%d: error: ", line, col);
    else
        snprintf(want, sizeof want, "test.rotor:%d:", line);
    const char *at = out ? strstr(out, want) : NULL;
    const char *eol = at ? strchr(at, '\n') : NULL;
    const char *msg = at ? strstr(at, message) : NULL;
    int ok = msg && (!eol || msg < eol);
    CHECK(ok);
    if (!ok)
        fprintf(stderr, "%s: expected \"%s...%s\", got:\n%.1500s\n", what, want, message,
                out ? out : "(nothing)");
    free(out);
    free(t->s);
    memset(t, 0, sizeof *t);
}

/* The model must compile; returns its IR (free it) and, when path is not
   NULL, the value of that param or field (SI) in *value. */
static ir_model *expect_ok(const char *what, text *t, const char *path, double *value)
{
    front_unit u;
    ir_model *ir = front_compile(&u, "test.rotor", t->s, t->n, NULL, 0);
    if (!ir) {
        diag_print(&u.diag, stderr);
        fprintf(stderr, "%s: does not compile\n", what);
    }
    CHECK(ir != NULL);
    if (ir && path) {
        unit_dim dim;
        int rc = check_eval_path(u.ast, &u.diag, NULL, 0, path, value, &dim);
        if (rc) diag_print(&u.diag, stderr);
        CHECK(rc == 0);
    }
    if (ir) { /* the IR of a long model goes through the JSON writer too */
        FILE *null = fopen("/dev/null", "w");
        if (null) {
            ir_write_json(ir, null);
            fclose(null);
        }
    }
    front_unit_free(&u);
    free(t->s);
    memset(t, 0, sizeof *t);
    return ir;
}

static const char *const TOO_MANY_REFS = "params and fields that each use the next";
static const char *const TOO_DEEP_EVAL = "this value is nested too deeply to evaluate";
static const char *const TOO_LONG_EXPR = "the expression is too long or nested too deeply";
static const char *const TOO_NESTED = "the file is nested too deeply (blocks or parentheses)";

/* --- references ---------------------------------------------------------- */

/* param p0 = p1 + 1 mm; param p1 = p2 + 1 mm; ...: p0 is checked first and
   the reference to p(MAX_REFS+1), in p(MAX_REFS)'s line, is one too many. */
static void params_reverse(int loop)
{
    text t = {0};
    for (int i = 0; i < LONG; i++)
        put(&t, "param p%d = p%d + 1 mm;\n", i, loop && i == LONG - 1 ? 0 : i + 1);
    if (!loop) put(&t, "param p%d = 1 mm;\n", LONG);
    machine(&t);
    char col[32];
    int c = snprintf(col, sizeof col, "param p%d = ", MAX_REFS) + 1;
    expect_error(loop ? "params in a loop" : "params in reverse order", &t, MAX_REFS + 1, c,
                 TOO_MANY_REFS);
}

/* The same chain in order of use is no problem: pN = N mm, also when
   asked for alone (check_eval_path, as Lua's m:get and emit do). */
static void params_forward(void)
{
    text t = {0};
    put(&t, "param p0 = 0 mm;\n");
    for (int i = 1; i <= LONG; i++) put(&t, "param p%d = p%d + 1 mm;\n", i, i - 1);
    machine(&t);
    char last[32];
    snprintf(last, sizeof last, "p%d", LONG);
    double v = 0;
    ir_free(expect_ok("params in order", &t, last, &v));
    CHECK_CLOSE(v, LONG * 1e-3, 1e-12); /* LONG additions of 1 mm, exact below 2^53 ulps */
}

/* material m0 { density m1.density; ... }: fields of materials. */
static void material_fields(void)
{
    text t = {0};
    for (int i = 0; i < BLOCKS; i++)
        put(&t, "material m%d { density m%d.density; E 211 GPa; G 81.2 GPa; }\n", i, i + 1);
    put(&t, "material m%d { density 7810 kg/m^3; E 211 GPa; G 81.2 GPa; }\n", BLOCKS);
    machine(&t);
    int c = snprintf(NULL, 0, "material m%d { density ", MAX_REFS) + 1;
    expect_error("material fields", &t, MAX_REFS + 1, c, TOO_MANY_REFS);
}

/* bearing B0 at R:0 mm { k B1.k; }: fields of bearings, after the rotor. */
static void bearing_fields(void)
{
    text t = {0};
    put(&t, "%s", MATERIAL);
    rotor(&t, "R", "3000 rpm");
    int first = t.lines + 1;
    for (int i = 0; i < BLOCKS; i++) put(&t, "bearing K%d at R:0 mm { k K%d.k; }\n", i, i + 1);
    put(&t, "bearing K%d at R:500 mm { k 1e6 N/m; }\n", BLOCKS);
    int c = snprintf(NULL, 0, "bearing K%d at R:0 mm { k ", MAX_REFS) + 1;
    expect_error("bearing fields", &t, first + MAX_REFS, c, TOO_MANY_REFS);
}

/* param q0 = m0.density; material m0 { density q1; } ...: both kinds. */
static void mixed_chain(void)
{
    text t = {0};
    for (int i = 0; i < BLOCKS / 2; i++) {
        put(&t, "param q%d = m%d.density;\n", i, i);
        put(&t, "material m%d { density q%d; E 211 GPa; G 81.2 GPa; }\n", i, i + 1);
    }
    put(&t, "param q%d = 7810 kg/m^3;\n", BLOCKS / 2);
    machine(&t);
    /* references: q_i → m_i.density is the (2i+1)th, m_i → q(i+1) the (2i+2)th;
       the 201st is in q100's line, 201 */
    int c = snprintf(NULL, 0, "param q%d = ", MAX_REFS / 2) + 1;
    expect_error("params and fields alternating", &t, MAX_REFS + 1, c, TOO_MANY_REFS);
}

/* --- rotor speeds -------------------------------------------------------- */

/* R0 follows R1, which follows R2, ...: the rotor past the limit is
   refused before anything depends on the count. */
static void speeds_follow(void)
{
    text t = {0};
    put(&t, "%s", MATERIAL);
    char speed[64];
    for (int i = 0; i < BLOCKS; i++) {
        snprintf(speed, sizeof speed, "1.01 * R%d.speed", i + 1);
        snprintf(speed + 32, 32, "R%d", i);
        rotor(&t, speed + 32, speed);
    }
    rotor(&t, "RLAST", "3000 rpm");
    expect_error("speeds following speeds", &t, 2 + MAX_ROTORS, 7, "at most 64 rotors");
}

/* The same chain reached from a param before the rotors are checked. */
static void speeds_from_param(void)
{
    text t = {0};
    put(&t, "param w = R0.speed;\n%s", MATERIAL);
    char speed[64];
    for (int i = 0; i < BLOCKS; i++) {
        snprintf(speed, sizeof speed, "1.01 * R%d.speed", i + 1);
        snprintf(speed + 32, 32, "R%d", i);
        rotor(&t, speed + 32, speed);
    }
    rotor(&t, "RLAST", "3000 rpm");
    /* w → R0.speed is the 1st reference, R_k's R(k+1).speed the (k+2)th */
    int k = MAX_REFS - 1;
    int c = snprintf(NULL, 0, "rotor R%d { speed 1.01 * ", k) + 1;
    expect_error("speeds reached from a param", &t, 3 + k, c, TOO_MANY_REFS);
}

/* The longest chain allowed, in reverse order: 63 followers of the last
   rotor, each 1.01 times the next, so R0 turns at 1.01^63 · 3000 rpm. */
static void speeds_longest(void)
{
    text t = {0};
    put(&t, "%s", MATERIAL);
    char speed[64];
    for (int i = 0; i < MAX_ROTORS - 1; i++) {
        snprintf(speed, sizeof speed, "1.01 * R%d.speed", i + 1);
        snprintf(speed + 32, 32, "R%d", i);
        rotor(&t, speed + 32, speed);
    }
    rotor(&t, "R63", "3000 rpm");
    for (int i = 0; i < MAX_ROTORS; i++)
        put(&t,
            "bearing B%d at R%d:0 mm { k 1e6 N/m; }\nbearing C%d at R%d:500 mm { k 1e6 N/m; }\n", i,
            i, i, i);
    ir_model *ir = expect_ok("64 rotors in a chain", &t, NULL, NULL);
    if (!ir) return;
    CHECK(ir->nrotors == MAX_ROTORS);
    CHECK(ir->rotors[0].speed_of == 1 && ir->rotors[62].speed_of == 63);
    CHECK(ir->rotors[63].speed_of < 0);
    CHECK_CLOSE(ir->rotors[0].speed, pow(1.01, 63) * 3000 * 2 * M_PI / 60, 1e-12);
    CHECK_CLOSE(ir_rotor_peak_speed(ir, 0), pow(1.01, 63) * 3000 * 2 * M_PI / 60, 1e-12);
    double w[MAX_ROTORS];
    ir_rotor_speeds(ir, 63, 100.0, w);
    CHECK_CLOSE(w[0], pow(1.01, 63) * 100.0, 1e-12);
    ir_free(ir);
}

/* 64 rotors whose speeds follow one another in a loop. */
static void speeds_loop(void)
{
    text t = {0};
    put(&t, "%s", MATERIAL);
    char speed[64];
    for (int i = 0; i < MAX_ROTORS; i++) {
        snprintf(speed, sizeof speed, "1.01 * R%d.speed", (i + 1) % MAX_ROTORS);
        snprintf(speed + 32, 32, "R%d", i);
        rotor(&t, speed + 32, speed);
    }
    int c = snprintf(NULL, 0, "rotor R0 { speed ") + 1;
    expect_error("speeds in a loop", &t, 2, c, "refer to each other in a loop");
}

/* A speed table one point longer than allowed: refused at that point,
   before any is read (it used to drop the points past the limit). */
static void long_speed_table(void)
{
    enum { MAX_POINTS = 100000 };
    text t = {0};
    put(&t, "%s", MATERIAL);
    put(&t, "rotor R { shaft steel { section 500 mm od 40 mm elements 2; }\nspeed table {\n");
    int first = t.lines + 1;
    for (int i = 0; i <= MAX_POINTS; i++) put(&t, "point %d s, %d rpm;\n", i, i % 3000);
    put(&t, "} }\n");
    expect_error("speed table", &t, first + MAX_POINTS, 1, "at most 100000 points");
}

/* --- expressions --------------------------------------------------------- */

/* param a = 1 + 1 + ...: the parser bounds the tree's height. */
static void long_operator_chain(const char *op)
{
    text t = {0};
    put(&t, "param a = 1");
    for (int i = 0; i < LONG; i++) put(&t, " %s 1", op);
    put(&t, ";\n");
    machine(&t);
    expect_error(op, &t, 1, 11, TOO_LONG_EXPR);
}

/* The same in a tagged value (`ramp A .. B`, whose first bound starts
   with a number). */
static void long_ramp_chain(void)
{
    text t = {0};
    put(&t, "%s", MATERIAL);
    put(&t, "rotor R { speed ramp 0 rpm");
    for (int i = 0; i < LONG; i++) put(&t, " + 1 rpm");
    put(&t, " .. 3000 rpm over 1 s; shaft steel { section 500 mm od 40 mm elements 2; } }\n");
    int c = snprintf(NULL, 0, "rotor R { speed ramp ") + 1;
    expect_error("ramp", &t, 2, c, TOO_LONG_EXPR);
}

/* Prefixes and brackets that nest on the parser's stack. */
static void nested(const char *what, const char *open, const char *close)
{
    text t = {0};
    put(&t, "param a = ");
    repeat(&t, open, LONG);
    put(&t, "1");
    repeat(&t, close, LONG);
    put(&t, ";\n");
    machine(&t);
    expect_error(what, &t, 1, 0, TOO_NESTED);
}

/* 2 ^ 2 ^ ... is right-associative: it nests on the parser's stack. */
static void power_chain(void)
{
    text t = {0};
    put(&t, "param a = 1");
    repeat(&t, " ^ 1", LONG);
    put(&t, ";\n");
    machine(&t);
    expect_error("powers", &t, 1, 0, TOO_NESTED);
}

/* Blocks within blocks. */
static void nested_blocks(void)
{
    text t = {0};
    machine(&t);
    int line = t.lines + 1;
    repeat(&t, "a { ", LONG);
    repeat(&t, "} ", LONG);
    put(&t, "\n");
    expect_error("blocks", &t, line, 0, TOO_NESTED);
}

/* Params each as deep as the parser allows, that use one another: each
   alone is fine, a few of them chained exceed the evaluation bound.  The
   reference is the deepest leaf (a left-deep sum), so param k's
   operations are evaluated at depths per·k+1 .. per·k+per. */
static void deep_params(void)
{
    enum { OPS = MAX_EXPR - 50, PER = OPS + 1, N = 30 };
    text t = {0};
    for (int i = 0; i < N; i++) {
        put(&t, "param p%d = p%d", i, i + 1);
        repeat(&t, " + 1", OPS);
        put(&t, ";\n");
    }
    put(&t, "param p%d = 0;\n", N);
    machine(&t);
    int k = MAX_EVAL / PER; /* the param holding evaluation MAX_EVAL + 1 */
    int c = snprintf(NULL, 0, "param p%d = ", k) + 1;
    expect_error("deep params", &t, k + 1, c, TOO_DEEP_EVAL);
}

/* The deepest expression the parser accepts, and one param that uses
   another such: both within the evaluation bound. */
static void deepest_allowed(void)
{
    text t = {0};
    put(&t, "param b = 1");
    repeat(&t, " + 1", MAX_EXPR - 1);
    put(&t, ";\nparam a = b");
    repeat(&t, " + 1", MAX_EXPR - 1);
    put(&t, ";\n");
    machine(&t);
    double v = 0;
    ir_free(expect_ok("deepest expressions", &t, "a", &v));
    CHECK_CLOSE(v, 2.0 * MAX_EXPR - 1, 0);
}

static void params_in_reverse(void)
{
    params_reverse(0);
}
static void params_in_a_loop(void)
{
    params_reverse(1);
}
static void sums(void)
{
    long_operator_chain("+");
}
static void products(void)
{
    long_operator_chain("*");
}
static void quotients(void)
{
    long_operator_chain("/");
}
static void parentheses(void)
{
    nested("parentheses", "(", ")");
}
static void signs(void)
{
    nested("signs", "-", "");
}
static void plus_signs(void)
{
    nested("plus signs", "+", "");
}
static void calls(void)
{
    nested("calls", "sqrt(", ")");
}

static const struct {
    const char *name;
    void (*run)(void);
} cases[] = {
    {"params_in_reverse", params_in_reverse},
    {"params_in_a_loop", params_in_a_loop},
    {"params_forward", params_forward},
    {"material_fields", material_fields},
    {"bearing_fields", bearing_fields},
    {"mixed_chain", mixed_chain},
    {"speeds_follow", speeds_follow},
    {"speeds_from_param", speeds_from_param},
    {"speeds_longest", speeds_longest},
    {"speeds_loop", speeds_loop},
    {"long_speed_table", long_speed_table},
    {"sums", sums},
    {"products", products},
    {"quotients", quotients},
    {"long_ramp_chain", long_ramp_chain},
    {"parentheses", parentheses},
    {"signs", signs},
    {"plus_signs", plus_signs},
    {"calls", calls},
    {"power_chain", power_chain},
    {"nested_blocks", nested_blocks},
    {"deep_params", deep_params},
    {"deepest_allowed", deepest_allowed},
};

/* deep_chains [CASE]: every case, or the one named. */
int main(int argc, char **argv)
{
    int ran = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        if (argc < 2 || strcmp(argv[1], cases[i].name) == 0) {
            cases[i].run();
            ran++;
        }
    if (!ran) {
        fprintf(stderr, "unknown case '%s'\n", argv[1]);
        return 2;
    }
    return test_report("deep chains");
}
