/*
 * ast.c — arena allocation and node constructors for the syntax tree.
 */
#include "grammar/ast.h"

#include <stdlib.h>
#include <string.h>

typedef struct arena_block {
    struct arena_block *next;
    size_t used, cap;
    max_align_t data[];
} arena_block;

struct ast_arena {
    arena_block *head;
};

enum { ARENA_BLOCK = 64 * 1024 };

void *ast_alloc(ast_file *f, size_t size)
{
    if (f->out_of_memory) return NULL;
    size_t align = sizeof(max_align_t);
    size = (size + align - 1) / align * align;
    arena_block *b = f->arena->head;
    if (!b || b->used + size > b->cap) {
        size_t cap = size > ARENA_BLOCK ? size : ARENA_BLOCK;
        b = malloc(sizeof *b + cap);
        if (!b) {
            f->out_of_memory = 1;
            return NULL;
        }
        b->next = f->arena->head;
        b->used = 0;
        b->cap = cap;
        f->arena->head = b;
    }
    void *p = (char *)b->data + b->used;
    b->used += size;
    memset(p, 0, size);
    return p;
}

const char *ast_strdup(ast_file *f, const char *s, size_t n)
{
    char *p = ast_alloc(f, n + 1);
    if (!p) return NULL;
    memcpy(p, s, n);
    p[n] = '\0';
    return p;
}

int ast_vec_push(ast_file *f, ast_vec *vec, void *item)
{
    if (vec->n == vec->cap) {
        int cap = vec->cap ? vec->cap * 2 : 4;
        void **v = ast_alloc(f, (size_t)cap * sizeof *v);
        if (!v) return 0;
        if (vec->n) memcpy(v, vec->v, (size_t)vec->n * sizeof *v);
        vec->v = v;
        vec->cap = cap;
    }
    vec->v[vec->n++] = item;
    return 1;
}

ast_file *ast_file_create(const char *path, const char *text, size_t len)
{
    ast_file *f = calloc(1, sizeof *f);
    if (!f) return NULL;
    f->arena = calloc(1, sizeof *f->arena);
    char *copy = malloc(len + 1);
    if (!f->arena || !copy) {
        free(f->arena);
        free(copy);
        free(f);
        return NULL;
    }
    memcpy(copy, text, len);
    copy[len] = '\0';
    f->text = copy;
    f->len = len;
    f->path = ast_strdup(f, path, strlen(path));
    if (!f->path) {
        ast_file_free(f);
        return NULL;
    }
    return f;
}

void ast_file_free(ast_file *f)
{
    if (!f) return;
    arena_block *b = f->arena->head;
    while (b) {
        arena_block *next = b->next;
        free(b);
        b = next;
    }
    free(f->arena);
    free((char *)f->text);
    free(f);
}

ast_expr *ast_expr_new(ast_file *f, ast_expr_kind kind, src_loc loc)
{
    ast_expr *e = ast_alloc(f, sizeof *e);
    if (!e) return NULL;
    e->kind = kind;
    e->loc = loc;
    e->unit_factor = 1.0;
    e->depth = 1;
    return e;
}

src_loc ast_span(src_loc a, src_loc b)
{
    src_loc r = a;
    r.end_line = b.end_line;
    r.end_col = b.end_col;
    return r;
}

ast_expr *ast_binary(ast_file *f, ast_expr_kind kind, ast_expr *a, ast_expr *b)
{
    ast_expr *e = ast_expr_new(f, kind, ast_span(a->loc, b->loc));
    if (!e) return NULL;
    e->a = a;
    e->b = b;
    e->depth = 1 + (a->depth > b->depth ? a->depth : b->depth);
    return e;
}

const char *ast_expr_kind_name(ast_expr_kind kind)
{
    switch (kind) {
    case AST_NUM: return "a number";
    case AST_PATH: return "a name";
    case AST_NEG:
    case AST_ADD:
    case AST_SUB:
    case AST_MUL:
    case AST_DIV:
    case AST_POW: return "an expression";
    case AST_CALL: return "a function call";
    case AST_RANGE: return "a range";
    case AST_PLACE: return "a place";
    case AST_LIST: return "a list";
    case AST_TAG: return "a qualified value";
    case AST_STRING: return "a string";
    }
    return "a value";
}
