/*
 * layout.c — results folders (layout.h): their names, their keys, and a
 * run's hold on one — the lock, the staging folder and the swap.
 */
#include "runtime/drive/layout.h"

#include "runtime/io/outfile.h"
#include "runtime/io/runinfo.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* --- names ------------------------------------------------------------------- */

/* The model's stem made a folder name: [A-Za-z0-9_+-] kept, inner dots
   kept, anything else '_', leading dots dropped ("...rotor" leaves ""). */
static void lo_sanitise(char *s)
{
    char *w = s;
    for (const char *r = s; *r; r++) {
        char c = *r;
        int plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '+';
        if (c == '.' && w == s) continue;
        *w++ = plain || c == '.' ? c : '_';
    }
    while (w > s && w[-1] == '.') w--;
    *w = '\0';
}

char *dv_layout_base(const char *out, const char *model_path, char *err, size_t errsize)
{
    if (out && !*out) {
        snprintf(err, errsize, "--out needs a folder name (it is empty)");
        return NULL;
    }
    char *base = NULL;
    if (out) {
        base = strdup(out);
    } else {
        char stem[256] = "";
        const char *name = model_path ? model_path : "";
        const char *slash = strrchr(name, '/');
        snprintf(stem, sizeof stem, "%s", slash ? slash + 1 : name);
        char *dot = strrchr(stem, '.');
        if (dot && dot > stem) *dot = '\0'; /* the extension */
        lo_sanitise(stem);
        if (!stem[0]) {
            snprintf(err, errsize,
                     "cannot name a results folder after the model '%s' (no name before its "
                     "extension): give --out DIR",
                     name);
            return NULL;
        }
        base = path_join("results", stem);
    }
    if (!base) snprintf(err, errsize, "out of memory for the results folder's name");
    return base;
}

void dv_layout_analysis(const char *const *kinds, int n, int k, char *buf, size_t size)
{
    int same = 0, total = 0;
    for (int i = 0; i < n; i++)
        if (!strcmp(kinds[i], kinds[k])) {
            total++;
            if (i <= k) same++;
        }
    if (total > 1 && same > 1)
        snprintf(buf, size, "%s-%d", kinds[k], same);
    else
        snprintf(buf, size, "%s", kinds[k]);
}

/* dir/STEM.key (malloc'ed). */
static char *key_path(const char *dir, const char *stem)
{
    char name[64];
    snprintf(name, sizeof name, "%s.key", stem);
    return path_join(dir, name);
}

int dv_layout_key(const char *dir, const char *stem, char *old, size_t size)
{
    old[0] = '\0';
    char *path = key_path(dir, stem);
    if (!path) return -1;
    FILE *f = fopen(path, "r");
    if (f) {
        if (!fgets(old, (int)size, f)) old[0] = '\0';
        fclose(f);
        old[strcspn(old, "\n")] = '\0';
    }
    free(path);
    return 0;
}

/* --- whose folder -------------------------------------------------------------- */

static int lo_ends_with(const char *s, const char *tail)
{
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && !strcmp(s + a - b, tail);
}

/* whirl plot's folder of figures inside a results folder (compiler/plot/):
   regular files only.  1 if path is one, else 0. */
static int lo_is_plots(const char *path, const char *name)
{
    if (strcmp(name, "plots") != 0) return 0;
    DIR *d = opendir(path);
    int ok = d != NULL;
    for (struct dirent *e; ok && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *p = path_join(path, e->d_name);
        struct stat st;
        ok = p && lstat(p, &st) == 0 && S_ISREG(st.st_mode);
        free(p);
    }
    if (d) closedir(d);
    return ok;
}

/* Is dir whirl's?  1 missing, 0 whirl's (regular files only, with
   need_key a key file among them, or empty), −1 with a message (errno
   set).  A stage (DIR.partial, named by whirl) needs no key: a run can
   fail before writing it. */
static int lo_check_ours(const char *dir, int need_key, char *err, size_t errsize)
{
    struct stat st;
    if (lstat(dir, &st) != 0) {
        if (errno == ENOENT) return 1;
        return io_fail(err, errsize, errno, "cannot use the results folder %s: %s", dir,
                       io_strerror(errno));
    }
    if (S_ISLNK(st.st_mode) || !S_ISDIR(st.st_mode)) {
        int e = S_ISLNK(st.st_mode) ? IO_ELINK : IO_ENOTREG;
        return io_fail(err, errsize, e, "will not replace %s: %s", dir,
                       S_ISLNK(st.st_mode) ? io_strerror(e) : "it is not a folder");
    }
    DIR *d = opendir(dir);
    if (!d)
        return io_fail(err, errsize, errno, "cannot read the results folder %s: %s", dir,
                       io_strerror(errno));
    int files = 0, key = 0, rc = 0, oom = 0;
    char stranger[256] = "";
    for (struct dirent *e; (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *path = path_join(dir, e->d_name);
        oom |= !path;
        int regular = path && lstat(path, &st) == 0 && S_ISREG(st.st_mode);
        int plots = path && !regular && S_ISDIR(st.st_mode) && lo_is_plots(path, e->d_name);
        free(path);
        if (!path) continue;
        if (plots) continue; /* whirl plot's figures of these results */
        if (!regular && !stranger[0]) snprintf(stranger, sizeof stranger, "%s", e->d_name);
        files++;
        key |= regular && lo_ends_with(e->d_name, ".key");
    }
    closedir(d);
    if (oom)
        rc = io_fail(err, errsize, ENOMEM, "cannot read the results folder %s: out of memory", dir);
    else if (stranger[0])
        rc = io_fail(err, errsize, IO_ENOTOURS,
                     "will not replace %s: it holds '%s', which is not a file whirl wrote (move it "
                     "away or give another --out)",
                     dir, stranger);
    else if (files && !key && need_key)
        rc = io_fail(err, errsize, IO_ENOTOURS,
                     "will not replace %s: it holds files whirl did not write (no key file; move "
                     "them away or give another --out)",
                     dir);
    return rc;
}

/* Remove the files of a folder whirl wrote (regular files only), then the
   folder if asked.  0 or −1/errno. */
static int lo_clear_dir(const char *dir, int remove_it)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int rc = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *path = path_join(dir, e->d_name);
        struct stat st;
        int ok = path && lstat(path, &st) == 0;
        if (ok && S_ISDIR(st.st_mode) && lo_is_plots(path, e->d_name))
            ok = lo_clear_dir(path, 1) == 0; /* figures of the results removed */
        else
            ok = ok && S_ISREG(st.st_mode) && unlink(path) == 0;
        if (!ok) rc = -1;
        free(path);
        if (!path) errno = ENOMEM;
    }
    closedir(d);
    if (rc == 0 && remove_it && rmdir(dir) != 0) rc = -1;
    return rc;
}

/* --- the lock ------------------------------------------------------------------ */

/* Lock path (created), or say who holds it.  The fd, or −1 with a message. */
static int lo_take_lock(const char *path, const char *dir, char *err, size_t errsize)
{
    for (int attempt = 0; attempt < 8; attempt++) {
        int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0)
            return io_fail(err, errsize, errno, "cannot lock the results folder %s (%s): %s", dir,
                           path, io_strerror(errno));
        struct flock fl = {.l_type = F_WRLCK, .l_whence = SEEK_SET};
        if (fcntl(fd, F_SETLK, &fl) != 0) {
            int e = errno;
            struct flock who = {.l_type = F_WRLCK, .l_whence = SEEK_SET};
            long pid = fcntl(fd, F_GETLK, &who) == 0 && who.l_type != F_UNLCK ? (long)who.l_pid : 0;
            close(fd);
            if (e != EACCES && e != EAGAIN)
                return io_fail(err, errsize, e, "cannot lock the results folder %s: %s", dir,
                               io_strerror(e));
            if (pid > 0)
                return io_fail(err, errsize, EBUSY,
                               "the results folder %s is in use by pid %ld (another run writes "
                               "it: wait for it, or give another --out)",
                               dir, pid);
            return io_fail(err, errsize, EBUSY,
                           "the results folder %s is in use by another run (give another --out)",
                           dir);
        }
        /* the file locked must still be the one at path (a run that ended
           may have removed it between our open and our lock) */
        struct stat a, b;
        if (fstat(fd, &a) == 0 && lstat(path, &b) == 0 && a.st_ino == b.st_ino &&
            a.st_dev == b.st_dev && S_ISREG(b.st_mode)) {
            char pid[32];
            int n = snprintf(pid, sizeof pid, "%ld\n", (long)getpid());
            if (ftruncate(fd, 0) != 0 || pwrite(fd, pid, (size_t)n, 0) != n) { /* informative */
            }
            return fd;
        }
        close(fd);
    }
    return io_fail(err, errsize, EBUSY, "cannot lock the results folder %s: %s keeps changing", dir,
                   path);
}

/* Does dir hold nothing but key files? */
static int lo_only_keys(const char *dir)
{
    DIR *d = opendir(dir);
    int only = d != NULL;
    for (struct dirent *e; d && (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && !lo_ends_with(e->d_name, ".key"))
            only = 0;
    if (d) closedir(d);
    return only;
}

void dv_run_release(dv_run *r)
{
    if (r->fd >= 0 && r->stage && lo_only_keys(r->stage)) /* nothing to keep */
        lo_clear_dir(r->stage, 1);
    if (r->fd >= 0) {
        unlink(r->lock); /* while locked: a waiting run then sees another file */
        close(r->fd);
        r->fd = -1;
    }
    free(r->dir), free(r->stage), free(r->lock), free(r->old);
    r->dir = r->stage = r->lock = r->old = NULL;
}

/* --- a run --------------------------------------------------------------------- */

static char *lo_with_suffix(const char *dir, const char *suffix)
{
    size_t n = strlen(dir), k = strlen(suffix);
    char *p = malloc(n + k + 1);
    if (p) memcpy(p, dir, n), memcpy(p + n, suffix, k + 1);
    return p;
}

/* The last component of dir (trailing '/' removed) must name a folder. */
static int lo_names_folder(const char *dir)
{
    const char *s = strrchr(dir, '/');
    s = s ? s + 1 : dir;
    return *s && strcmp(s, ".") != 0 && strcmp(s, "..") != 0;
}

static int lo_paths(dv_run *r, const char *dir, char *err, size_t errsize)
{
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') n--;
    r->dir = malloc(n + 1);
    if (r->dir) memcpy(r->dir, dir, n), r->dir[n] = '\0';
    if (!r->dir || !(r->stage = lo_with_suffix(r->dir, ".partial")) ||
        !(r->lock = lo_with_suffix(r->dir, ".lock")) || !(r->old = lo_with_suffix(r->dir, ".old")))
        return io_fail(err, errsize, ENOMEM, "out of memory for the results folder's name");
    if (!lo_names_folder(r->dir))
        return io_fail(err, errsize, EINVAL,
                       "cannot write results into '%s': a run replaces its folder as a whole, so "
                       "it must be a named folder",
                       dir);
    char *slash = strrchr(r->dir, '/');
    if (slash && slash != r->dir) {
        *slash = '\0';
        int rc = make_dirs(r->dir), e = errno;
        *slash = '/';
        if (rc != 0)
            return io_fail(err, errsize, e, "cannot create the results folder %s: %s", r->dir,
                           io_strerror(e));
    }
    return 0;
}

/* A crash between the two renames of a commit left dir.old and no dir:
   put the previous results back. */
static void lo_recover(dv_run *r)
{
    struct stat st;
    if (lstat(r->dir, &st) != 0 && errno == ENOENT && lstat(r->old, &st) == 0 &&
        S_ISDIR(st.st_mode))
        rename(r->old, r->dir);
}

/* The stage: kept for a resume of the same key, else made empty. */
static int lo_prepare_stage(dv_run *r, const char *stem, const char *key, int resume, char *err,
                            size_t errsize)
{
    int missing = lo_check_ours(r->stage, 0, err, errsize);
    if (missing < 0) return -1;
    if (!missing && resume) {
        char old[64];
        if (dv_layout_key(r->stage, stem, old, sizeof old))
            return io_fail(err, errsize, ENOMEM, "out of memory");
        DIR *d = opendir(r->stage);
        int files = 0;
        for (struct dirent *e; d && (e = readdir(d));) files += e->d_name[0] != '.';
        if (d) closedir(d);
        if (files && strcmp(old, key) != 0)
            return io_fail(err, errsize, EINVAL,
                           "cannot resume the %s in %s: it was run with another model or other "
                           "settings (start it again without --resume, or give another --out)",
                           stem, r->stage);
        if (files) return r->resumed = 1, 0;
    }
    if (!missing && lo_clear_dir(r->stage, 0) != 0)
        return io_fail(err, errsize, errno, "cannot empty %s: %s", r->stage, io_strerror(errno));
    if (missing && mkdir(r->stage, 0777) != 0)
        return io_fail(err, errsize, errno, "cannot create %s: %s", r->stage, io_strerror(errno));
    return 0;
}

static int lo_write_key(const char *dir, const char *stem, const char *key, char *err,
                        size_t errsize)
{
    char *path = key_path(dir, stem);
    outfile o;
    int rc = -1, e = ENOMEM;
    if (path && outfile_open(&o, path) == 0) {
        int written = fprintf(o.f, "%s\n", key) > 0;
        e = errno;
        rc = outfile_close(&o, written) == 0 && written ? 0 : -1;
        if (rc && written) e = errno;
    } else if (path) {
        e = errno;
    }
    if (rc) io_fail(err, errsize, e, "cannot write %s.key in %s: %s", stem, dir, io_strerror(e));
    free(path);
    return rc;
}

int dv_run_begin(dv_run *r, const char *dir, const char *stem, const char *key, int resume,
                 char *err, size_t errsize)
{
    memset(r, 0, sizeof *r);
    r->fd = -1;
    if (lo_paths(r, dir, err, errsize) ||
        (r->fd = lo_take_lock(r->lock, r->dir, err, errsize)) < 0) {
        dv_run_release(r);
        return -1;
    }
    lo_recover(r);
    char old[64] = "";
    int rc = lo_check_ours(r->dir, 1, err, errsize) < 0 ? -1 : 0;
    if (rc == 0 && dv_layout_key(r->dir, stem, old, sizeof old))
        rc = io_fail(err, errsize, ENOMEM, "out of memory");
    if (rc == 0) rc = lo_prepare_stage(r, stem, key, resume, err, errsize);
    if (rc == 0 && !r->resumed) rc = lo_write_key(r->stage, stem, key, err, errsize);
    if (rc) {
        int e = errno;
        dv_run_release(r);
        errno = e;
        return -1;
    }
    r->replaced = old[0] && strcmp(old, key) != 0;
    return 0;
}

/* fsync a folder, so that the renames in it reach the disk. */
static void lo_sync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) fsync(fd), close(fd);
}

static void lo_parent_of(const char *dir, char *buf, size_t size)
{
    const char *slash = strrchr(dir, '/');
    if (!slash)
        snprintf(buf, size, ".");
    else if (slash == dir)
        snprintf(buf, size, "/");
    else
        snprintf(buf, size, "%.*s", (int)(slash - dir), dir);
}

int dv_run_commit(dv_run *r, char *err, size_t errsize)
{
    if (!r->dir) return io_fail(err, errsize, EINVAL, "no run to commit");
    struct stat st;
    int had = lstat(r->dir, &st) == 0, rc = 0;
    if (lstat(r->old, &st) == 0 &&
        (lo_check_ours(r->old, 0, NULL, 0) != 0 || lo_clear_dir(r->old, 1) != 0))
        rc = io_fail(err, errsize, errno, "cannot remove %s (left by an earlier run): %s", r->old,
                     io_strerror(errno));
    if (rc == 0 && had && rename(r->dir, r->old) != 0)
        rc = io_fail(err, errsize, errno, "cannot move %s aside: %s", r->dir, io_strerror(errno));
    if (rc == 0 && rename(r->stage, r->dir) != 0) {
        rc = io_fail(err, errsize, errno, "cannot put %s into place as %s: %s", r->stage, r->dir,
                     io_strerror(errno));
        if (had) rename(r->old, r->dir);
    }
    if (rc == 0 && had) lo_clear_dir(r->old, 1); /* the previous run's: no longer anybody's */
    char parent[4096];
    lo_parent_of(r->dir, parent, sizeof parent);
    if (rc == 0) lo_sync_dir(parent);
    dv_run_release(r);
    return rc;
}
