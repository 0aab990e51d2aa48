/*
 * parse.c — drive the flex scanner and bison parser over one source text.
 */
#include "grammar/parse.h"

#include "grammar/parser.h"
#define YYSTYPE WHIRL_YYSTYPE
#define YYLTYPE WHIRL_YYLTYPE
#include "grammar/lexer.h"

void parse_scanner_failed(parse_state *ps, const char *msg)
{
    ps->fatal = 1;
    if (!ps->file->out_of_memory) /* flex's own words for what cannot happen */
        diag_error(ps->diag, diag_noloc(), "internal error in the scanner: %s", msg);
    longjmp(*ps->scanner_failed, 1);
}

/* Scan and parse into ps->top.  Everything flex allocates is in the tree's
   arena (lexer.l), so a jump back from parse_scanner_failed leaves nothing
   to free; and bison's stacks are on the C stack (parser.y). */
static void scan_and_parse(parse_state *ps)
{
    yyscan_t scanner;
    if (whirl_yylex_init_extra(ps, &scanner) != 0) return; /* out of memory: the arena says so */
    jmp_buf failed;
    ps->scanner_failed = &failed;
    if (setjmp(failed) == 0) {
        YY_BUFFER_STATE buf = whirl_yy_scan_bytes(ps->file->text, (int)ps->file->len, scanner);
        whirl_yyparse(scanner, ps);
        whirl_yy_delete_buffer(buf, scanner);
        whirl_yylex_destroy(scanner);
    }
    ps->scanner_failed = NULL;
}

ast_file *parse_source(const char *path, const char *text, size_t len, diag_ctx *diag)
{
    ast_file *f = ast_file_create(path, text, len);
    if (!f) {
        diag_init(diag, path, NULL, 0);
        diag_oom(diag);
        return NULL;
    }
    diag_init(diag, f->path, f->text, f->len);

    parse_state ps = {0};
    ps.file = f;
    ps.diag = diag;
    ps.line = 1;
    ps.col = 1;
    scan_and_parse(&ps);

    f->stmts = (ast_stmt **)ps.top.v;
    f->nstmts = ps.top.n;
    f->syntax_errors = ps.fatal;
    if (f->out_of_memory) { /* the tree is incomplete */
        diag_oom(diag);
        f->syntax_errors = 1;
    }
    return f;
}
