/*
 * fail_alloc.h — an allocator that counts and refuses on demand, for the
 * out-of-memory tests (tests/unit/test_front_oom.c, test_runtime_oom.c).
 *
 * Included by one file of a test program, first (it defines _GNU_SOURCE),
 * it defines malloc, calloc, realloc, the memalign family and free, which
 * pass on to glibc's __libc_* functions.  While fail_al.armed, every
 * allocation is counted (fail_al.calls); the one numbered fail_al.fail_at,
 * and with fail_al.fail_rest every later one, is refused with ENOMEM.
 * fail_al.live counts the blocks not freed, armed or not.  Not refused: a
 * thread's while fail_exempt is set, and those made by the code of FFTW,
 * OpenBLAS and libgfortran once fail_alloc_exempt_libraries() has run.
 *
 * FAIL_ALLOC is defined where this works: glibc, and no sanitizer (which
 * intercepts malloc itself).  Elsewhere a test should skip (exit 77).
 */
#ifndef WHIRL_TEST_FAIL_ALLOC_H
#define WHIRL_TEST_FAIL_ALLOC_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* dl_iterate_phdr */
#endif

#include <stddef.h>
#include <string.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FAIL_ALLOC_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||                         \
    __has_feature(memory_sanitizer)
#define FAIL_ALLOC_SANITIZED 1
#endif
#endif
#if defined(__GLIBC__) && !defined(FAIL_ALLOC_SANITIZED)
#define FAIL_ALLOC 1
#endif

#ifdef FAIL_ALLOC

#include <errno.h>
#include <link.h>
#include <stdint.h>

extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t k, size_t n);
extern void *__libc_realloc(void *p, size_t n);
extern void *__libc_memalign(size_t align, size_t n);
extern void __libc_free(void *p);

static struct {
    int armed;     /* counting (and refusing) the calls */
    long calls;    /* allocations asked for while armed */
    long fail_at;  /* refuse the call with this number (0: none) */
    int fail_rest; /* and every one after it */
    long refused;  /* calls refused */
    long live;     /* blocks handed out and not freed, armed or not */
} fail_al;         /* sweeps allocate on several threads: updated atomically */

static __thread int fail_exempt; /* this thread's allocations are not refused */

/* The code of the libraries whose allocations are not refused. */
enum { FAIL_MAX_FOREIGN = 32 };
static struct {
    uintptr_t lo, hi;
} fail_foreign[FAIL_MAX_FOREIGN];
static int fail_nforeign;

static inline int fail_note_library(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size, (void)data;
    const char *name = info->dlpi_name;
    if (!strstr(name, "fftw") && !strstr(name, "openblas") && !strstr(name, "gfortran")) return 0;
    for (int i = 0; i < info->dlpi_phnum && fail_nforeign < FAIL_MAX_FOREIGN; i++) {
        const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
        if (ph->p_type != PT_LOAD || !(ph->p_flags & PF_X)) continue;
        fail_foreign[fail_nforeign].lo = info->dlpi_addr + ph->p_vaddr;
        fail_foreign[fail_nforeign].hi = fail_foreign[fail_nforeign].lo + ph->p_memsz;
        fail_nforeign++;
    }
    return 0;
}

static inline void fail_alloc_exempt_libraries(void)
{
    dl_iterate_phdr(fail_note_library, NULL);
}

static int fail_is_foreign(const void *caller)
{
    uintptr_t a = (uintptr_t)caller;
    for (int i = 0; i < fail_nforeign; i++)
        if (a >= fail_foreign[i].lo && a < fail_foreign[i].hi) return 1;
    return 0;
}

/* Should this allocation, asked for by code at `caller`, fail? */
static int fail_refuse(const void *caller)
{
    if (!__atomic_load_n(&fail_al.armed, __ATOMIC_SEQ_CST) || fail_exempt ||
        fail_is_foreign(caller))
        return 0;
    long n = __atomic_add_fetch(&fail_al.calls, 1, __ATOMIC_SEQ_CST);
    if (fail_al.fail_at > 0 &&
        (n == fail_al.fail_at || (fail_al.fail_rest && n > fail_al.fail_at))) {
        __atomic_add_fetch(&fail_al.refused, 1, __ATOMIC_SEQ_CST);
        errno = ENOMEM;
        return 1;
    }
    return 0;
}

static void *fail_counted(void *p)
{
    if (p) __atomic_add_fetch(&fail_al.live, 1, __ATOMIC_SEQ_CST);
    return p;
}

#define FAIL_CALLER __builtin_return_address(0)

void *malloc(size_t n)
{
    return fail_counted(fail_refuse(FAIL_CALLER) ? NULL : __libc_malloc(n));
}

void *calloc(size_t k, size_t n)
{
    return fail_counted(fail_refuse(FAIL_CALLER) ? NULL : __libc_calloc(k, n));
}

void *realloc(void *p, size_t n)
{
    if (fail_refuse(FAIL_CALLER)) return NULL;
    void *q = __libc_realloc(p, n);
    if (q && !p) fail_counted(q);
    if (!q && p && n == 0) __atomic_sub_fetch(&fail_al.live, 1, __ATOMIC_SEQ_CST); /* freed */
    return q;
}

void *memalign(size_t align, size_t n)
{
    return fail_counted(fail_refuse(FAIL_CALLER) ? NULL : __libc_memalign(align, n));
}

int posix_memalign(void **out, size_t align, size_t n)
{
    void *p = fail_counted(fail_refuse(FAIL_CALLER) ? NULL : __libc_memalign(align, n));
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}

void *aligned_alloc(size_t align, size_t n)
{
    return fail_counted(fail_refuse(FAIL_CALLER) ? NULL : __libc_memalign(align, n));
}

void free(void *p)
{
    if (p) __atomic_sub_fetch(&fail_al.live, 1, __ATOMIC_SEQ_CST);
    __libc_free(p);
}

#endif /* FAIL_ALLOC */
#endif
