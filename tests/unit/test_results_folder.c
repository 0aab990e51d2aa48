/*
 * test_results_folder.c — a results folder holds one whole run, and whirl
 * writes nowhere else (docs/results.md, "One run, whole"; runtime/drive/
 * layout.h, runtime/io/outfile.h).
 *
 * 1. A full disk at every commit of a transient in turn (the k-th fsync
 *    refused with ENOSPC by tests/support/fail_io.h, k = 1, 2, …): the run
 *    fails with "ENOSPC: No space left on device" in its message, the
 *    folder keeps the previous run's files byte for byte (no table of one
 *    run beside the summary of another), and the partial files are in
 *    DIR.partial/.  Past the last commit the run succeeds and the folder
 *    holds the new run whole.
 *    A sweep meeting a full disk at each of its commits in turn keeps the
 *    previous sweep whole, and --resume from what it left ends with the
 *    files of an uninterrupted sweep, byte for byte.
 * 2. A disk that fills up in the middle of the run (RLIMIT_FSIZE of 64 KiB
 *    in a child process: writes fail with EFBIG): the message names the
 *    time and "EFBIG: File too large"; the previous run stays whole.
 * 3. Two runs into one folder: while another process holds it, a run is
 *    refused with "is in use by pid N" (N that process's id) and changes
 *    nothing; once it has ended, the run goes ahead.
 * 4. Targets whirl did not write are refused, saying why, and left as they
 *    were: a results folder that is a symbolic link, a pipe, a folder of
 *    someone else's files, a whirl folder holding a link; a single result
 *    file over a link, a pipe or a device (/dev/null: only opened, then
 *    discarded, so that no device is ever replaced even where this fails).
 * 5. Results-folder names: an empty --out and a model name that leaves no
 *    stem ("...rotor") are errors; others are sanitised.
 */
#include "tests/support/fail_io.h" /* first: it defines fsync */

#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/drive/layout.h"
#include "runtime/io/outfile.h"
#include "runtime/sweep.h"
#include "runtime/transient.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* A Jeffcott rotor's transient; DURATION and the step set the rows. */
static const char *model_text =
    "rigid JR { speed 2900 rpm; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
    "  unbalance 200 g*mm; station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
    "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\n"
    "bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }\n"
    "analysis transient { duration %s; step 20 us; method newmark; record JR.C; }\n";

static char root[] = "/tmp/whirl_folder_XXXXXX";

static char *at(const char *name)
{
    static char buf[8][512];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", root, name);
    return buf[k];
}

/* A transient of this duration into dir: 0, or −1 with the message. */
static int run_transient(const char *dir, const char *duration, char *err, size_t errsize)
{
    char text[1024];
    snprintf(text, sizeof text, model_text, duration);
    front_unit u;
    ir_model *ir = front_compile(&u, "folder.rotor", text, strlen(text), NULL, 0);
    front_unit_free(&u);
    if (!ir) return snprintf(err, errsize, "the model does not compile"), -1;
    an_context cx = {dir, "folder.rotor", 0, NULL, 0, 1, 0, NULL, 0};
    tr_summary sum;
    int rc = tr_run(ir, &ir->analyses[0], &cx, &sum, err, errsize);
    ir_free(ir);
    return rc;
}

/* --- a folder's files, compared ------------------------------------------------ */

enum { MAX_FILES = 16 };

typedef struct snapshot {
    int n;
    char name[MAX_FILES][256];
    char *text[MAX_FILES];
    size_t len[MAX_FILES];
} snapshot;

static int by_name(const void *a, const void *b)
{
    return strcmp(a, b);
}

static void snap(snapshot *s, const char *dir)
{
    memset(s, 0, sizeof *s);
    DIR *d = opendir(dir);
    for (struct dirent *e; d && (e = readdir(d)) && s->n < MAX_FILES;)
        if (e->d_name[0] != '.') snprintf(s->name[s->n++], 256, "%s", e->d_name);
    if (d) closedir(d);
    qsort(s->name, (size_t)s->n, sizeof s->name[0], by_name);
    for (int i = 0; i < s->n; i++) {
        char path[800];
        snprintf(path, sizeof path, "%s/%s", dir, s->name[i]);
        s->text[i] = front_read_file(path, &s->len[i]);
    }
}

static void snap_free(snapshot *s)
{
    for (int i = 0; i < s->n; i++) free(s->text[i]);
    s->n = 0;
}

static int snap_same(const snapshot *a, const snapshot *b)
{
    if (a->n != b->n) return 0;
    for (int i = 0; i < a->n; i++)
        if (strcmp(a->name[i], b->name[i]) || !a->text[i] || !b->text[i] ||
            a->len[i] != b->len[i] || memcmp(a->text[i], b->text[i], a->len[i]))
            return 0;
    return 1;
}

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

/* --- 1. a full disk at every commit ------------------------------------------------ */

static void full_disk(void)
{
    char err[1024];
    const char *dir = at("full/transient");
    CHECK(run_transient(dir, "20 ms", err, sizeof err) == 0); /* the previous run: 1001 rows */
    snapshot before, now;
    snap(&before, dir);
    CHECK(before.n == 4); /* transient.csv, .json, .key, .npy */
    int failures = 0, k;
    for (k = 1; k < 40; k++) {
        fail_io.calls = fail_io.refused = 0;
        fail_io.fail_at = k;
        fail_io.armed = 1;
        int rc = run_transient(dir, "30 ms", err, sizeof err);
        fail_io.armed = 0;
        if (fail_io.refused == 0) { /* past the last fsync: the new run, whole */
            CHECK(rc == 0);
            snap(&now, dir);
            CHECK(now.n == 4 && !snap_same(&before, &now));
            CHECK(now.n == 4 && strstr(now.text[1], "\"rows\": 1501"));
            snap_free(&now);
            break;
        }
        if (rc == 0) { /* only a folder's sync was refused: the run is in place */
            CHECK(!exists(at("full/transient.partial")));
            CHECK(run_transient(dir, "20 ms", err, sizeof err) == 0); /* back to the first */
            continue;
        }
        failures++;
        if (!strstr(err, "ENOSPC: No space left on device"))
            printf("fsync %d refused: the message lacks the OS error: %s\n", k, err);
        CHECK(strstr(err, "ENOSPC: No space left on device") != NULL);
        snap(&now, dir);
        if (!snap_same(&before, &now)) printf("fsync %d refused: the folder changed\n", k);
        CHECK(snap_same(&before, &now));
        snap_free(&now);
    }
    printf("full disk: %d of %d commits refused failed the run, the previous results kept\n",
           failures, k - 1);
    CHECK(failures >= 4); /* key, CSV, NPY and JSON commits at least */
    snap_free(&before);
}

static const char *sweep_text =
    "rigid JR { speed 250 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
    "  unbalance 200 g*mm; station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
    "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\n"
    "bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }\n"
    "analysis sweep { vary JR.speed over 200 rad/s .. 300 rad/s step 50 rad/s;\n"
    "  settle 5 rev; keep 4 rev; steps_per_rev 32; measure rms(JR.C), poincare(JR.C); }\n";

static ir_model *sweep_model(void *ctx, double value, char *err, size_t errsize)
{
    (void)ctx;
    param_override ov = {.name = "JR.speed", .value = value, .dim = {0, 0, -1, 1}};
    front_unit u;
    ir_model *ir = front_compile(&u, "sweep.rotor", sweep_text, strlen(sweep_text), &ov, 1);
    if (!ir) snprintf(err, errsize, "the sweep's model does not compile");
    front_unit_free(&u);
    return ir;
}

static int run_sweep(const char *dir, int resume, char *err, size_t errsize)
{
    ir_model *ir = sweep_model(NULL, 0, err, errsize);
    if (!ir) return -1;
    an_context cx = {dir, "sweep.rotor", 0, NULL, 0, 1, resume, NULL, 0};
    sw_summary sum;
    int rc = sw_run(ir, 0, sweep_model, NULL, &cx, &sum, err, errsize);
    ir_free(ir);
    return rc;
}

static void full_disk_sweep(void)
{
    char err[1024];
    const char *ref = at("sweep-ref/sweep"), *dir = at("sweep-full/sweep");
    CHECK(run_sweep(ref, 0, err, sizeof err) == 0);
    snapshot want, before, now;
    snap(&want, ref);
    int k, failures = 0;
    for (k = 1; k < 40; k++) {
        CHECK(run_sweep(dir, 0, err, sizeof err) == 0); /* a complete sweep in place */
        snap(&before, dir);
        fail_io.calls = fail_io.refused = 0;
        fail_io.fail_at = k;
        fail_io.armed = 1;
        int rc = run_sweep(dir, 0, err, sizeof err);
        fail_io.armed = 0;
        if (fail_io.refused == 0) {
            CHECK(rc == 0);
            snap_free(&before);
            break;
        }
        if (rc != 0) {
            failures++;
            CHECK(strstr(err, "ENOSPC: No space left on device") != NULL);
            snap(&now, dir);
            CHECK(snap_same(&before, &now));
            snap_free(&now);
        }
        /* what it left resumes to the uninterrupted sweep's tables */
        CHECK(run_sweep(dir, 1, err, sizeof err) == 0);
        snap(&now, dir);
        CHECK(now.n == want.n && now.n >= 4);
        for (int i = 0; i < now.n && i < want.n; i++)
            if (strstr(now.name[i], ".csv")) /* sweep.json holds times */
                CHECK(!strcmp(now.name[i], want.name[i]) && now.len[i] == want.len[i] &&
                      !memcmp(now.text[i], want.text[i], now.len[i]));
        snap_free(&now), snap_free(&before);
    }
    printf("full disk in a sweep: %d of %d commits refused failed it, each resumed whole\n",
           failures, k - 1);
    CHECK(failures >= 3); /* key, tables, summary */
    snap_free(&want);
}

/* --- 2. a disk that fills up while the run writes ------------------------------------ */

static void filling_disk(void)
{
    char err[1024];
    const char *dir = at("fill/transient");
    CHECK(run_transient(dir, "5 ms", err, sizeof err) == 0);
    snapshot before, now;
    snap(&before, dir);
    fflush(NULL);
    int fd[2];
    CHECK(pipe(fd) == 0);
    pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        struct rlimit rl = {64 * 1024, 64 * 1024};
        signal(SIGXFSZ, SIG_IGN);
        setrlimit(RLIMIT_FSIZE, &rl);
        int rc = run_transient(dir, "100 ms", err, sizeof err); /* 5001 rows: ~1 MB of CSV */
        if (rc == 0) snprintf(err, sizeof err, "(it succeeded)");
        if (write(fd[1], err, strlen(err) + 1) < 0) _exit(2);
        _exit(rc == 0 ? 1 : 0);
    }
    close(fd[1]);
    char msg[1024] = "";
    ssize_t got = read(fd[0], msg, sizeof msg - 1);
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    msg[got > 0 ? got : 0] = '\0';
    printf("a disk full while writing: %s\n", msg);
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    CHECK(strstr(msg, "EFBIG: File too large") != NULL);
    CHECK(strstr(msg, "at t = ") != NULL);
    CHECK(strstr(msg, "previous results") != NULL && strstr(msg, "transient.partial") != NULL);
    snap(&now, dir);
    CHECK(snap_same(&before, &now));
    CHECK(exists(at("fill/transient.partial/transient.json"))); /* what the run got to */
    snap_free(&now), snap_free(&before);
    /* the next run replaces the partial folder and the results */
    CHECK(run_transient(dir, "6 ms", err, sizeof err) == 0);
    CHECK(!exists(at("fill/transient.partial")) && !exists(at("fill/transient.lock")));
}

/* --- 3. two runs into one folder ---------------------------------------------------- */

static void concurrent_runs(void)
{
    char err[1024];
    const char *dir = at("busy/transient");
    CHECK(run_transient(dir, "5 ms", err, sizeof err) == 0);
    snapshot before, now;
    snap(&before, dir);
    fflush(NULL);
    int ready[2], done[2];
    CHECK(pipe(ready) == 0 && pipe(done) == 0);
    pid_t pid = fork();
    if (pid == 0) { /* another run holds the folder until told to end */
        close(ready[0]), close(done[1]);
        dv_run run;
        char cerr[512];
        int rc = dv_run_begin(&run, dir, "transient", "0123456789abcdef", 0, cerr, sizeof cerr);
        char c = rc == 0 ? 'y' : 'n';
        if (write(ready[1], &c, 1) != 1) _exit(2);
        if (read(done[0], &c, 1) < 0) _exit(2);
        dv_run_release(&run);
        _exit(0);
    }
    close(ready[1]), close(done[0]);
    char c = 0;
    CHECK(read(ready[0], &c, 1) == 1 && c == 'y');
    int rc = run_transient(dir, "7 ms", err, sizeof err);
    char want[128];
    snprintf(want, sizeof want, "is in use by pid %ld", (long)pid);
    printf("a second run: %s\n", rc ? err : "(it ran)");
    CHECK(rc != 0 && strstr(err, want) != NULL);
    snap(&now, dir);
    CHECK(snap_same(&before, &now));
    snap_free(&now), snap_free(&before);
    close(done[1]);
    int status;
    waitpid(pid, &status, 0);
    close(ready[0]);
    CHECK(run_transient(dir, "7 ms", err, sizeof err) == 0); /* free again */
}

/* --- 4. what whirl did not write -------------------------------------------------- */

static void foreign_targets(void)
{
    char err[1024];
    int fd;
    /* a results folder that is a link to another folder */
    mkdir(at("elsewhere"), 0777);
    fd = open(at("elsewhere/precious.txt"), O_WRONLY | O_CREAT, 0644);
    CHECK(fd >= 0 && write(fd, "mine\n", 5) == 5);
    close(fd);
    mkdir(at("t"), 0777);
    CHECK(symlink(at("elsewhere"), at("t/transient")) == 0);
    CHECK(run_transient(at("t/transient"), "2 ms", err, sizeof err) != 0);
    printf("a link: %s\n", err);
    CHECK(strstr(err, "symbolic link") != NULL);
    struct stat st;
    CHECK(lstat(at("t/transient"), &st) == 0 && S_ISLNK(st.st_mode));
    CHECK(!exists(at("elsewhere/transient.csv")) && exists(at("elsewhere/precious.txt")));
    /* a pipe */
    CHECK(mkfifo(at("t/fifo"), 0666) == 0);
    CHECK(run_transient(at("t/fifo"), "2 ms", err, sizeof err) != 0);
    printf("a pipe: %s\n", err);
    CHECK(strstr(err, "not a folder") != NULL);
    CHECK(lstat(at("t/fifo"), &st) == 0 && S_ISFIFO(st.st_mode));
    /* someone else's folder */
    CHECK(run_transient(at("elsewhere"), "2 ms", err, sizeof err) != 0);
    printf("a folder of other files: %s\n", err);
    CHECK(strstr(err, "whirl did not write") != NULL);
    CHECK(!exists(at("elsewhere/transient.csv")) && exists(at("elsewhere/precious.txt")));
    /* a whirl folder into which a link was put */
    CHECK(run_transient(at("w/transient"), "2 ms", err, sizeof err) == 0);
    CHECK(symlink(at("elsewhere/precious.txt"), at("w/transient/link")) == 0);
    CHECK(run_transient(at("w/transient"), "3 ms", err, sizeof err) != 0);
    CHECK(strstr(err, "'link'") != NULL && strstr(err, "not a file whirl wrote") != NULL);
    CHECK(exists(at("elsewhere/precious.txt")));
    /* single files: over a link, a pipe, a device */
    outfile o;
    CHECK(symlink(at("elsewhere/precious.txt"), at("t/out.json")) == 0);
    errno = 0;
    CHECK(outfile_open(&o, at("t/out.json")) == -1 && errno == IO_ELINK);
    CHECK(strstr(io_strerror(IO_ELINK), "symbolic link") != NULL);
    CHECK(outfile_open(&o, at("t/fifo")) == -1 && errno == IO_ENOTREG);
    int opened = outfile_open(&o, "/dev/null") == 0;
    if (opened) outfile_close(&o, 0); /* discarded: /dev/null stays a device */
    CHECK(!opened && errno == IO_ENOTREG);
    CHECK(stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode));
    CHECK(outfile_open(&o, "") == -1 && errno == EINVAL);
    fd = open(at("elsewhere/precious.txt"), O_RDONLY);
    char buf[16] = "";
    CHECK(fd >= 0 && read(fd, buf, sizeof buf) == 5 && !strncmp(buf, "mine\n", 5));
    if (fd >= 0) close(fd);
}

/* --- 5. names ---------------------------------------------------------------------- */

static void check_base(const char *out, const char *model, const char *want)
{
    char err[512] = "";
    char *base = dv_layout_base(out, model, err, sizeof err);
    if (want) {
        if (!base || strcmp(base, want))
            printf("base of %s: %s, not %s\n", model, base ? base : "(none)", want);
        CHECK(base && !strcmp(base, want));
    } else {
        printf("base of --out \"%s\", %s: %s\n", out ? out : "(none)", model, err);
        CHECK(!base && err[0]);
    }
    free(base);
}

static void names(void)
{
    check_base("", "d.rotor", NULL);
    check_base(NULL, "...rotor", NULL);
    check_base(NULL, "models/..rotor", NULL);
    check_base(NULL, "d.rotor", "results/d");
    check_base(NULL, "./a/b/d.rotor", "results/d");
    check_base(NULL, "my model;rm.rotor", "results/my_model_rm");
    check_base(NULL, "../x/.hidden.v2.rotor", "results/hidden.v2");
    check_base("out", "...rotor", "out");
    char err[512];
    dv_run run;
    CHECK(dv_run_begin(&run, at("."), "x", "k", 0, err, sizeof err) != 0);
    CHECK(dv_run_begin(&run, "", "x", "k", 0, err, sizeof err) != 0);
}

int main(void)
{
    CHECK(mkdtemp(root) != NULL);
    full_disk();
    full_disk_sweep();
    filling_disk();
    concurrent_runs();
    foreign_targets();
    names();
    if (test_failures == 0) {
        char cmd[600];
        snprintf(cmd, sizeof cmd, "rm -rf %s", root);
        CHECK(system(cmd) == 0);
    }
    return test_report("results_folder");
}
