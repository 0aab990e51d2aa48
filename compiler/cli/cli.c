/*
 * cli.c — option parsing and the steps every command shares.
 */
#include "compiler/cli/cli.h"

#include "runtime/memory.h"
#include "runtime/drive/analysis.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int usage_error(const char *cmd, const char *fmt, const char *arg)
{
    fprintf(stderr, "whirl %s: ", cmd);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(see 'whirl %s --help')\n", cmd);
    return EXIT_USAGE;
}

static bool need_dim(const char *cmd, const char *opt, const char *text, double *v,
                     const char *unit)
{
    unit_dim d;
    char want[32], got[32];
    if (!units_quantity(text, v, &d)) {
        fprintf(stderr, "whirl %s: %s: cannot read '%s' (write e.g. 8800rpm)\n", cmd, opt, text);
        return false;
    }
    if (!dim_same(d, dim_of(unit))) {
        fprintf(stderr, "whirl %s: %s expects %s but got %s\n", cmd, opt,
                dim_format(dim_of(unit), want, sizeof want), dim_format(d, got, sizeof got));
        return false;
    }
    return true;
}

/* FROM:TO:STEP with a unit on any part; parts without one take the last unit. */
static bool parse_speeds(const char *cmd, const char *text, cli_opts *o)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text);
    char *part[3];
    int n = 0;
    for (char *p = buf, *tok; n < 3 && (tok = strtok_r(p, ":", &p)) != NULL;) part[n++] = tok;
    if (n != 3) {
        fprintf(stderr, "whirl %s: --speeds expects FROM:TO:STEP, e.g. 0:15000:250rpm\n", cmd);
        return false;
    }
    const char *unit = part[2];
    while (*unit && (strchr("0123456789.eE+- ", *unit))) unit++;
    double *dst[3] = {&o->from, &o->to, &o->step};
    for (int i = 0; i < 3; i++) {
        char q[128];
        int has_unit =
            strpbrk(part[i], "abcdfghijklmnopqrstuvwxyzABCDFGHIJKLMNOPQRSTUVWXYZ") != NULL;
        snprintf(q, sizeof q, "%s%s", part[i], has_unit ? "" : unit);
        if (!need_dim(cmd, "--speeds", q, dst[i], "rad/s")) return false;
    }
    if (!(o->to > o->from) || !(o->step > 0)) {
        fprintf(stderr, "whirl %s: --speeds must increase with a positive step\n", cmd);
        return false;
    }
    o->has_speeds = true;
    return true;
}

static bool parse_set(const char *cmd, const char *text, cli_opts *o)
{
    const char *eq = strchr(text, '=');
    if (!eq || eq == text || o->nsets >= CLI_MAX_SETS) {
        fprintf(stderr, "whirl %s: --set expects NAME=VALUE, e.g. --set c0=0.08mm\n", cmd);
        return false;
    }
    param_override *s = &o->sets[o->nsets];
    char *name = malloc((size_t)(eq - text) + 1);
    if (!name) return false;
    memcpy(name, text, (size_t)(eq - text));
    name[eq - text] = '\0';
    memset(s, 0, sizeof *s);
    if (!override_parse(eq + 1, s)) {
        fprintf(stderr, "whirl %s: --set %s: cannot read '%s'\n", cmd, name, eq + 1);
        free(name);
        return false;
    }
    s->name = name;
    o->nsets++;
    return true;
}

/* Handle one option that takes a value; returns false on a usage error. */
static bool option_value(const char *cmd, char opt, const char *flag, const char *val, cli_opts *o)
{
    switch (opt) {
    case 's': return o->has_speed = need_dim(cmd, flag, val, &o->speed, "rad/s");
    case 'S': return parse_speeds(cmd, val, o);
    case 'm': {
        char *end;
        long n = strtol(val, &end, 10);
        if (*end || n < 1 || n > 200) {
            fprintf(stderr, "whirl %s: --modes expects a whole number from 1 to 200\n", cmd);
            return false;
        }
        o->modes = (int)n;
        return true;
    }
    case 'M':
        if (dv_mem_parse(val, &o->max_memory) == 0) return true;
        fprintf(stderr, "whirl %s: --max-memory expects a size, e.g. 200MB or 2GiB (got '%s')\n",
                cmd, val);
        return false;
    case 'o': o->out = val; return true;
    case 'd':
    case 'h': { /* --duration T, --step H: the transients' fields, as --set sets them */
        char set[128];
        if (snprintf(set, sizeof set, "transient.%s=%s", opt == 'd' ? "duration" : "step", val) >=
            (int)sizeof set) {
            fprintf(stderr, "whirl %s: %s: the value is too long\n", cmd, flag);
            return false;
        }
        return parse_set(cmd, set, o);
    }
    case 'r': o->reference = val; return true;
    case 'b':
        if (!strcmp(val, "rest") || !strcmp(val, "equilibrium")) {
            o->about = strcmp(val, "rest") ? 2 : 1;
            return true;
        }
        fprintf(stderr, "whirl %s: --about expects rest or equilibrium (got '%s')\n", cmd, val);
        return false;
    case 'p': return parse_set(cmd, val, o);
    case 'a': o->analysis = val; return true;
    case 't': {
        char *end;
        long n = strtol(val, &end, 10);
        if (*end || n < 0 || n > 1024) {
            fprintf(stderr, "whirl %s: --threads expects a whole number (0: all cores)\n", cmd);
            return false;
        }
        o->threads = (int)n;
        return true;
    }
    case 'O':
        if (dv_parse_size(val, &o->max_output) == 0) return true;
        fprintf(stderr, "whirl %s: --max-output expects a size, e.g. 20G, 500MB or none\n", cmd);
        return false;
    }
    return false;
}

static const struct {
    const char *name;
    char opt;
    bool takes_value;
} options[] = {
    {"--speed", 's', true},    {"--speeds", 'S', true},     {"--modes", 'm', true},
    {"--out", 'o', true},      {"-o", 'o', true},           {"--reference", 'r', true},
    {"--set", 'p', true},      {"--quiet", 'q', false},     {"-q", 'q', false},
    {"--analysis", 'a', true}, {"--threads", 't', true},    {"--resume", 'R', false},
    {"--plot", 'P', false},    {"--max-memory", 'M', true}, {"--max-output", 'O', true},
    {"--duration", 'd', true}, {"--step", 'h', true},       {"--about", 'b', true},
};

int cli_parse(int argc, char **argv, const char *accepts, cli_opts *o)
{
    memset(o, 0, sizeof *o);
    o->command = argv[0];
    o->argc = argc;
    o->argv = argv;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-' || a[1] == '\0') {
            if (o->file) return usage_error(o->command, "more than one model file ('%s')", a);
            o->file = a;
            continue;
        }
        size_t k = 0, nopt = sizeof options / sizeof options[0];
        while (k < nopt && strcmp(options[k].name, a) != 0) k++;
        if (k == nopt || !strchr(accepts, options[k].opt))
            return usage_error(o->command, "unknown option '%s'", a);
        if (!options[k].takes_value) {
            if (options[k].opt == 'q')
                o->quiet = true;
            else if (options[k].opt == 'P')
                o->plot = true;
            else
                o->resume = true;
            continue;
        }
        if (i + 1 >= argc) return usage_error(o->command, "option '%s' needs a value", a);
        if (!option_value(o->command, options[k].opt, a, argv[++i], o)) return EXIT_USAGE;
    }
    if (!o->file) return usage_error(o->command, "%s", "no model file given");
    return 0;
}

void cli_opts_free(cli_opts *o)
{
    for (int i = 0; i < o->nsets; i++) free((char *)o->sets[i].name);
    o->nsets = 0;
}

session cli_session(const cli_opts *o, char *who, size_t whosize)
{
    snprintf(who, whosize, "whirl %s", o->command);
    session s = {.who = who,
                 .path = o->file,
                 .sets = o->sets,
                 .nsets = o->nsets,
                 .out = o->out,
                 .quiet = o->quiet,
                 .threads = o->threads,
                 .resume = o->resume,
                 .max_memory = o->max_memory,
                 .max_output = o->max_output,
                 .argc = o->argc,
                 .argv = o->argv};
    return s;
}

int cli_reference(const cli_opts *o, const ir_model *ir, int fallback)
{
    if (!o->reference) return fallback;
    for (int r = 0; r < ir->nrotors; r++)
        if (strcmp(ir->rotors[r].name, o->reference) == 0) {
            if (ir->rotors[r].speed_of >= 0) {
                fprintf(stderr, "whirl %s: rotor '%s' follows the speed of '%s'; use that one\n",
                        o->command, o->reference, ir->rotors[ir->rotors[r].speed_of].name);
                return -1;
            }
            return r;
        }
    fprintf(stderr, "whirl %s: the model has no rotor '%s'\n", o->command, o->reference);
    return -1;
}

int cli_wants_help(int argc, char **argv, const char *text)
{
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(text, stdout);
            return 1;
        }
    return 0;
}
