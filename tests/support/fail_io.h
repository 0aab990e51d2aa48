/*
 * fail_io.h — a disk that fills up on demand, for the results-folder tests
 * (tests/unit/test_results_folder.c).
 *
 * Included by one file of a test program, first (it defines _GNU_SOURCE),
 * it defines fsync, which whirl's libraries, linked statically into the
 * program, call instead of the C library's: while fail_io.armed, every call
 * is counted (fail_io.calls) and the one numbered fail_io.fail_at, and
 * every later one, fails with fail_io.err (ENOSPC: what a full disk gives
 * at fsync when the data did not fit) without syncing.  Otherwise it syncs
 * through the system call.  Every result file whirl commits is fsync'ed
 * before its rename, so refusing the k-th fsync for k = 1, 2, … puts a
 * full disk at every commit of a run in turn.
 */
#ifndef WHIRL_TEST_FAIL_IO_H
#define WHIRL_TEST_FAIL_IO_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* syscall */
#endif

#include <errno.h>
#include <sys/syscall.h>
#include <unistd.h>

static struct {
    int armed;
    long calls, fail_at, refused;
    int err;
} fail_io = {.err = ENOSPC};

int fsync(int fd)
{
    if (fail_io.armed && ++fail_io.calls >= fail_io.fail_at && fail_io.fail_at > 0) {
        fail_io.refused++;
        errno = fail_io.err;
        return -1;
    }
    return (int)syscall(SYS_fsync, fd);
}

#endif
