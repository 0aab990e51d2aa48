/*
 * emit_sources.h — the source texts a generated solver is made of (the
 * shared kernels, the result writers, the solver runtime), embedded into
 * whirl at build time by embed_tool (CMakeLists.txt lists them).
 */
#ifndef WHIRL_EMIT_SOURCES_H
#define WHIRL_EMIT_SOURCES_H

typedef struct emit_source {
    const char *name; /* path relative to the repository */
    const char *text;
} emit_source;

extern const emit_source emit_sources[]; /* ends with {NULL, NULL} */

#endif
