/*
 * parse.c — drive the flex scanner and bison parser over one source text.
 */
#include "grammar/parse.h"

#include "grammar/parser.h"
#define YYSTYPE WHIRL_YYSTYPE
#define YYLTYPE WHIRL_YYLTYPE
#include "grammar/lexer.h"

ast_file *parse_source(const char *path, const char *text, size_t len, diag_ctx *diag)
{
    ast_file *f = ast_file_create(path, text, len);
    if (!f) return NULL;
    diag_init(diag, f->path, f->text, f->len);

    parse_state ps = {0};
    ps.file = f;
    ps.diag = diag;
    ps.line = 1;
    ps.col = 1;

    yyscan_t scanner;
    if (whirl_yylex_init_extra(&ps, &scanner) != 0) {
        ast_file_free(f);
        return NULL;
    }
    YY_BUFFER_STATE buf = whirl_yy_scan_bytes(f->text, (int)f->len, scanner);
    whirl_yyparse(scanner, &ps);
    whirl_yy_delete_buffer(buf, scanner);
    whirl_yylex_destroy(scanner);

    f->stmts = (ast_stmt **)ps.top.v;
    f->nstmts = ps.top.n;
    f->syntax_errors = ps.fatal;
    return f;
}
