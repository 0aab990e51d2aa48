/*
 * memlimit.h — the memory limit both back ends hold an analysis to: sizes
 * as written (--max-memory SIZE, Lua's max_memory), the default limit,
 * and the end of the message that refuses an estimate above it.  What an
 * analysis needs is each back end's estimate (runtime/memory.h for the
 * interpreter; a generated solver knows its sizes at compile time).
 */
#ifndef WHIRL_MEMLIMIT_H
#define WHIRL_MEMLIMIT_H

#include <stddef.h>

/* A size: a number of bytes, or with a unit: kB, MB, GB, TB (powers of
   1000), KiB, MiB, GiB, TiB or K, M, G, T (powers of 1024); case is
   ignored.  0 on success, −1 if text is no positive size. */
int dv_mem_parse(const char *text, double *bytes);

/* The physical memory in bytes, 0 if unknown. */
double dv_mem_physical(void);

/* The default limit: half the physical memory (4 GiB if unknown), which
   leaves the rest to the system and other processes; a model that would
   push the machine into swap or the OOM killer is refused instead. */
double dv_mem_default(void);

/* "35.2 MB" (powers of 1000). */
void dv_mem_format(double bytes, char *buf, size_t size);

/* Whether need (bytes) fits limit (≤ 0: the default): 0; else −1 with
   over = "the memory limit of 20 MB (--max-memory)" (or "the default
   memory limit of 12.6 GB (half the physical memory)") and raise =
   ", or raise the limit (--max-memory 38MB)", empty when need is beyond
   the machine's memory (flag: how the limit is set). */
int dv_mem_over(double need, double limit, const char *flag, char *over, size_t osize, char *raise,
                size_t rsize);

#endif
