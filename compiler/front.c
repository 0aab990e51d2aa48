/*
 * front.c — read, parse, check, lower.
 */
#include "compiler/front.h"

#include "compiler/check_journal.h"
#include "compiler/coef_range.h"

#include "grammar/parse.h"
#include "compiler/lower.h"
#include "compiler/magnitude.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_SOURCE = 64 * 1024 * 1024 };

char *front_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) break;
        if (n + 1 == cap) {
            if (cap >= MAX_SOURCE) {
                free(buf);
                buf = NULL;
                errno = EFBIG;
                break;
            }
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
    }
    int err = errno;
    if (buf && ferror(f)) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (!buf) {
        errno = err ? err : EIO;
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

ir_model *front_compile(front_unit *unit, const char *path, const char *text, size_t len,
                        const param_override *ov, int nov)
{
    memset(unit, 0, sizeof *unit);
    unit->path = malloc(strlen(path) + 1);
    if (!unit->path) { /* name the caller's path: it is printed at once */
        diag_init(&unit->diag, path, NULL, 0);
        diag_oom(&unit->diag);
        return NULL;
    }
    strcpy(unit->path, path);
    diag_init(&unit->diag, unit->path, NULL, 0);
    char *owned = NULL;
    if (!text) {
        owned = front_read_file(path, &len);
        if (!owned) {
            if (errno == ENOMEM)
                diag_oom(&unit->diag);
            else
                diag_error(&unit->diag, diag_noloc(), "cannot read the file: %s", strerror(errno));
            return NULL;
        }
        text = owned;
    }
    unit->ast = parse_source(unit->path, text, len, &unit->diag);
    free(owned);
    if (!unit->ast) return NULL; /* out of memory, said in unit->diag */
    model *m = NULL;
    /* after a syntax error the tree has holes: checking it would mostly report noise.
       Errors the scanner corrected in place (a unit in the wrong case) do not stop it. */
    if (unit->ast->syntax_errors) return NULL;
    if (check_file(unit->ast, &unit->diag, ov, nov, &m) != 0) return NULL;
    if (unit->diag.nerrors > 0) { /* errors the scanner corrected still count */
        model_free(m);
        return NULL;
    }
    ir_model *ir = lower_model(m, path);
    model_free(m);
    if (!ir) {
        diag_oom(&unit->diag);
        return NULL;
    }
    if (mag_check(ir, &unit->diag) + check_journal_models(ir, &unit->diag) > 0) {
        /* before any solver sees the numbers */
        ir_free(ir);
        return NULL;
    }
    coef_range_check(ir, &unit->diag); /* warnings: tables the analyses leave */
    ir_hash_text(unit->ast->text, unit->ast->len, ir->hash);
    return ir;
}

void front_unit_free(front_unit *unit)
{
    diag_free(&unit->diag);
    ast_file_free(unit->ast);
    free(unit->path);
    memset(unit, 0, sizeof *unit);
}
