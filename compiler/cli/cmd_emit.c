/*
 * cmd_emit.c — `whirl emit MODEL -o solver.c` and `whirl build MODEL -o
 * solver [--mpi] [--no-lapack]`: write a generated solver (emit.h) and
 * compile it with $CC (mpicc for --mpi).  A compiler failure is whirl's
 * fault, not the user's: it is reported as an internal error, with the C
 * file and the compiler's log kept.
 */
#include "compiler/cli/cli.h"
#include "compiler/emit/emit.h"
#include "runtime/io/outfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char emit_help[] =
    "usage: whirl emit MODEL.rotor -o SOLVER.c [--set NAME=VALUE]... [--max-memory SIZE]\n"
    "                  [--quiet]\n"
    "       whirl build MODEL.rotor -o SOLVER [--set NAME=VALUE]... [--max-memory SIZE]\n"
    "                   [--mpi] [--no-lapack] [--standalone]\n\n"
    "emit writes one self-contained C file: the model's matrices and forces, its nonlinear\n"
    "elements, the Newmark integrator specialised for its sizes, and its transient, sweep\n"
    "and bifurcation analyses, with a command line (SOLVER --help).  build also compiles\n"
    "it with $CC (default cc; mpicc with --mpi, so that mpirun -n K SOLVER splits sweeps\n"
    "across ranks); --no-lapack builds without LAPACK (declared settings only).  build\n"
    "links whirl's solver core, compiled with whirl (libwhirl_solver_core.a), and compiles\n"
    "only the model's part; --standalone compiles the one self-contained file instead.\n"
    "It links with GNU gold where ld.gold is on $PATH (faster), else with $CC's linker.\n"
    "$CC may hold words (\"ccache gcc\"); $CFLAGS are added to whirl's -O2 -std=c11.\n"
    "It lists which parameters the solver can change at run time (docs/codegen.md).\n"
    "Emitting needs memory in proportion to the band matrices it bakes in; it is estimated\n"
    "first and refused above SIZE (e.g. 500MB; default: half the physical memory).\n";

/* Write the solver to path atomically (a temporary renamed into place;
   only over a regular file, never through a link: runtime/io/outfile.h). */
static int write_solver(const cli_opts *o, const char *path, const char *core, int quiet)
{
    outfile f;
    if (outfile_open(&f, path) != 0) {
        fprintf(stderr, "whirl %s: cannot write %s: %s\n", o->command, path, io_strerror(errno));
        return EXIT_RUN_ERROR;
    }
    char err[1024] = "", sets[2048] = "";
    size_t at = 0;
    for (int i = 1; i + 1 < o->argc; i++) /* the --set options as written */
        if (!strcmp(o->argv[i], "--set") && at + strlen(o->argv[i + 1]) + 8 < sizeof sets)
            at += (size_t)snprintf(sets + at, sizeof sets - at, "%s--set %s", at ? " " : "",
                                   o->argv[i + 1]);
    int rc = emit_solver(f.f, o->file, path, o->sets, o->nsets, sets, core, quiet ? NULL : stderr,
                         o->max_memory, err, sizeof err);
    if (outfile_close(&f, rc == 0) != 0 && rc == 0) {
        snprintf(err, sizeof err, "cannot write %s: %s", path, io_strerror(errno));
        rc = -1;
    }
    if (rc) fprintf(stderr, "whirl %s: %s\n", o->command, err);
    return rc ? EXIT_MODEL_ERROR : 0;
}

/* The solver core library (CMakeLists.txt, whirl_solver_core) of this
   whirl: next to the binary in the build tree, or in LIBDIR/whirl of an
   installed tree, found from the binary's own path.  0 with its path, or
   −1 with the places looked in. */
static const char core_name[] = "libwhirl_solver_core.a";

static int find_core(char *path, size_t size, char *looked, size_t lsize)
{
    char exe[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) return snprintf(looked, lsize, "(the whirl binary's own path is unknown)"), -1;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (slash) *slash = '\0';
    const char *dirs[2] = {"", "/" WHIRL_CORE_FROM_BIN};
    looked[0] = '\0';
    for (int i = 0; i < 2; i++) {
        snprintf(path, size, "%s%s/%s", exe, dirs[i], core_name);
        if (access(path, R_OK) == 0) return 0;
        size_t at = strlen(looked);
        snprintf(looked + at, lsize - at, "%s%s", at ? " or " : "", path);
    }
    return -1;
}

/* Is the program on $PATH? */
static int on_path(const char *name)
{
    const char *path = getenv("PATH");
    char dir[4096];
    while (path && *path) {
        size_t n = strcspn(path, ":");
        if (n > 0 && n + strlen(name) + 2 < sizeof dir) {
            snprintf(dir, sizeof dir, "%.*s/%s", (int)n, path, name);
            if (access(dir, X_OK) == 0) return 1;
        }
        path += n + (path[n] == ':');
    }
    return 0;
}

/* Run the compiler ($CC may hold words: "ccache gcc", "gcc -m64"); its
   output goes to log.  core: the solver core library to link, or NULL.
   gold: link with GNU gold (-fuse-ld=gold), which links a solver in a
   third of the default linker's time; the code is the same. */
static int compile(const char *cc, const char *src, const char *out, const char *log, int mpi,
                   int lapack, const char *core, int gold)
{
    char words[512];
    snprintf(words, sizeof words, "%s", cc);
    const char *argv[64];
    int a = 0;
    for (char *w = strtok(words, " \t"); w && a < 40; w = strtok(NULL, " \t")) argv[a++] = w;
    if (a == 0) argv[a++] = "cc";
    argv[a++] = "-O2";
    argv[a++] = "-std=c11";
    char flags[512]; /* $CFLAGS, added after whirl's own */
    snprintf(flags, sizeof flags, "%s", getenv("CFLAGS") ? getenv("CFLAGS") : "");
    for (char *w = strtok(flags, " \t"); w && a < 52; w = strtok(NULL, " \t")) argv[a++] = w;
    if (mpi) argv[a++] = "-DWHIRL_MPI";
    if (lapack) argv[a++] = "-DWHIRL_LAPACK";
    if (gold) argv[a++] = "-fuse-ld=gold";
    argv[a++] = "-o";
    argv[a++] = out;
    argv[a++] = src;
    if (core) argv[a++] = core;
    argv[a++] = "-lm";
    argv[a++] = "-lpthread";
    if (lapack) argv[a++] = "-ldl"; /* dlopen of LAPACK (solver_rt.c): libc's since glibc 2.34 */
    argv[a] = NULL;
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        FILE *l = freopen(log, "w", stdout);
        if (!l || dup2(fileno(stdout), 2) < 0) _exit(127);
        execvp(argv[0], (char *const *)argv);
        dprintf(2, "cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    int status;
    if (waitpid(pid, &status, 0) < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static int build(const cli_opts *o, int mpi, int lapack, int standalone)
{
    char core[4200], looked[8600];
    if (!standalone && find_core(core, sizeof core, looked, sizeof looked) != 0) {
        fprintf(stderr,
                "whirl build: the solver core %s is not where this whirl's build or install "
                "put it (looked for %s): rebuild or reinstall whirl, or build one "
                "self-contained file with --standalone\n",
                core_name, looked);
        return EXIT_RUN_ERROR;
    }
    size_t n = strlen(o->out) + 16;
    char *src = malloc(n), *log = malloc(n);
    if (!src || !log) return EXIT_RUN_ERROR;
    snprintf(src, n, "%s.c", o->out);
    snprintf(log, n, "%s.build.log", o->out);
    int rc = 0;
    const char *bad = io_check_target(o->out) != 0 ? o->out /* the compiler writes these */
                      : io_check_target(log) != 0  ? log
                                                   : NULL;
    if (bad) {
        fprintf(stderr, "whirl build: cannot write %s: %s\n", bad, io_strerror(errno));
        rc = EXIT_RUN_ERROR;
    }
    if (rc == 0) rc = write_solver(o, src, standalone ? NULL : core, o->quiet);
    if (rc == 0) {
        const char *cc = mpi ? "mpicc" : getenv("CC") && *getenv("CC") ? getenv("CC") : "cc";
        /* gold where it is installed; if that fails, the compiler's own linker */
        int gold = on_path("ld.gold"), status = -1;
        if (gold) status = compile(cc, src, o->out, log, mpi, lapack, standalone ? NULL : core, 1);
        if (status != 0)
            status = compile(cc, src, o->out, log, mpi, lapack, standalone ? NULL : core, 0);
        if (status != 0) {
            fprintf(stderr,
                    "whirl build: internal error: the generated solver did not compile (%s "
                    "exited with %d).\nThis is a whirl bug, not a model error; the C file is "
                    "kept at %s and the compiler's messages at %s.\n",
                    cc, status, src, log);
            rc = EXIT_RUN_ERROR;
        } else {
            unlink(log);
            if (!o->quiet) printf("built %s (from %s; source kept at %s)\n", o->out, o->file, src);
        }
    }
    free(src), free(log);
    return rc;
}

int cmd_emit(int argc, char **argv)
{
    if (cli_wants_help(argc, argv, emit_help)) return 0;
    int mpi = 0, lapack = 1, standalone = 0, k = 0;
    char **args = calloc((size_t)argc + 1, sizeof *args);
    if (!args) return EXIT_RUN_ERROR;
    for (int i = 0; i < argc; i++) {
        int is_build = !strcmp(argv[0], "build");
        if (is_build && !strcmp(argv[i], "--mpi"))
            mpi = 1;
        else if (is_build && !strcmp(argv[i], "--no-lapack"))
            lapack = 0;
        else if (is_build && !strcmp(argv[i], "--standalone"))
            standalone = 1;
        else
            args[k++] = argv[i];
    }
    cli_opts o;
    int rc = cli_parse(k, args, "opqM", &o);
    if (rc == 0 && !o.out) {
        fprintf(stderr, "whirl %s: give the output with -o (see whirl %s --help)\n", o.command,
                o.command);
        rc = EXIT_USAGE;
    }
    if (rc == 0)
        rc = !strcmp(o.command, "build") ? build(&o, mpi, lapack, standalone)
                                         : write_solver(&o, o.out, NULL, o.quiet);
    if (rc == 0 && !o.quiet && !strcmp(o.command, "emit"))
        printf("wrote %s (from %s)\n", o.out, o.file);
    cli_opts_free(&o);
    free(args);
    return rc;
}
