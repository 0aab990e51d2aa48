/*
 * test_invariant.c — WHIRL_ASSERT (runtime/base/invariant.h) with invariants
 * on: a kept promise costs nothing visible, a broken one (a DOF outside the
 * system handed to band_ops_hold) prints the place, the condition and what
 * it protects, and aborts.  The broken call runs in a child process so that
 * this test can watch it die.
 */
#define WHIRL_CHECK_INVARIANTS 1

#include "tests/support/testlib.h"

#include "runtime/numerics/band_ops.h"

#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

enum { N = 4, K = 1, LD = 3 * K + 1 };

/* Run band_ops_hold(d) in a child; its stderr into msg, its status back. */
static int hold_in_child(int d, char *msg, size_t size)
{
    int fd[2];
    if (pipe(fd) != 0) return -1;
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fd[1], 2);
        double a[LD * N] = {0};
        band_ops_hold(N, K, LD, a, d);
        _exit(0);
    }
    close(fd[1]);
    size_t len = 0;
    ssize_t got;
    while (len + 1 < size && (got = read(fd[0], msg + len, size - 1 - len)) > 0) len += (size_t)got;
    msg[len] = '\0';
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

int main(void)
{
    char msg[1024];
    int status = hold_in_child(N - 1, msg, sizeof msg); /* the last DOF: kept */
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    CHECK(msg[0] == '\0');
    status = hold_in_child(N, msg, sizeof msg); /* one past the end: broken */
    CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT);
    CHECK(strstr(msg, "band_ops.h:") != NULL);
    CHECK(strstr(msg, "internal error: invariant 'd >= 0 && d < n' broken "
                      "(a held DOF is one of the system's)") != NULL);
    if (!strstr(msg, "invariant")) fprintf(stderr, "child said: %s\n", msg);
    return test_report("invariant");
}
