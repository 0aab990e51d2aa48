/*
 * parser.y — the grammar of the .rotor language (see docs/language.md).
 *
 *   file      = { statement } ;
 *   statement = "param" NAME "=" expr ";"
 *             | WORD [ value { WORD value } ] ( ";" | "{" { statement } "}" ) ;
 *   value     = item { "," item } ;
 *   item      = expr | expr ".." expr | NAME ":" expr ;
 *   expr      = arithmetic over numbers (with units), names, paths, calls.
 *
 * The parser builds the tree only; meaning is checked in compiler/check.c.
 * When the tree's arena runs out of memory, the action that notices stops
 * the parse (NEED), and the scanner ends the input; parse_source reports it.
 */
%define api.pure full
%define api.prefix {whirl_yy}
%define parse.error custom
%locations
%param {void *scanner}
%parse-param {parse_state *ps}

%code requires {
#include "grammar/ast.h"
#include "grammar/parse.h"
#define WHIRL_YYLTYPE src_loc
#define WHIRL_YYLTYPE_IS_DECLARED 1
#define WHIRL_YYLTYPE_IS_TRIVIAL 1
/* The stacks start at their largest size, on the C stack, and are never
   reallocated: bison's "memory exhausted" then only means nesting too deep. */
#define YYMAXDEPTH 2000
#define YYINITDEPTH YYMAXDEPTH
#define YYLOCATION_PRINT(File, Loc) ((void)0)
}

%code provides {
int whirl_yylex(WHIRL_YYSTYPE *lval, WHIRL_YYLTYPE *loc, void *scanner);
}

%code {
#include <string.h>

#define YYLLOC_DEFAULT(Cur, Rhs, N)                                                             \
    do {                                                                                        \
        if (N) {                                                                                \
            (Cur).line = YYRHSLOC(Rhs, 1).line;                                                 \
            (Cur).col = YYRHSLOC(Rhs, 1).col;                                                   \
            (Cur).end_line = YYRHSLOC(Rhs, N).end_line;                                         \
            (Cur).end_col = YYRHSLOC(Rhs, N).end_col;                                           \
        } else {                                                                                \
            (Cur).line = (Cur).end_line = YYRHSLOC(Rhs, 0).end_line;                            \
            (Cur).col = (Cur).end_col = YYRHSLOC(Rhs, 0).end_col;                               \
        }                                                                                       \
    } while (0)

/* Stop the parse when p is NULL: an allocation failed (the arena says so). */
#define NEED(p)                                                                                 \
    do {                                                                                        \
        if (!(p)) YYABORT;                                                                      \
    } while (0)

static void whirl_yyerror(src_loc *loc, void *scanner, parse_state *ps, const char *msg)
{
    (void)scanner;
    ps->fatal = 1;
    if (strcmp(msg, "memory exhausted") == 0)
        diag_error(ps->diag, *loc, "the file is nested too deeply (blocks or parentheses)");
    else
        diag_error(ps->diag, *loc, "%s", msg);
}

/* Expressions are evaluated recursively: bound their height.  The helpers
   below return NULL when out of memory, and pass a NULL on. */
static ast_expr *bounded(parse_state *ps, ast_expr *e)
{
    if (e && e->depth == PARSE_MAX_EXPR_DEPTH + 1) {
        diag_error(ps->diag, e->loc, "the expression is too long or nested too deeply "
                                     "(more than %d operations deep)", PARSE_MAX_EXPR_DEPTH);
        ps->fatal = 1;
    }
    return e;
}

static ast_expr *unary(parse_state *ps, ast_expr *a, src_loc loc)
{
    ast_expr *e = ast_expr_new(ps->file, AST_NEG, loc);
    if (!e) return NULL;
    e->a = a;
    e->depth = a->depth + 1;
    return bounded(ps, e);
}

static ast_expr *path_new(parse_state *ps, const char *name, src_loc loc)
{
    ast_expr *e = ast_expr_new(ps->file, AST_PATH, loc);
    if (!e || !(e->path = ast_alloc(ps->file, sizeof *e->path))) return NULL;
    e->path[0] = name;
    e->npath = 1;
    return e;
}

static ast_expr *path_extend(parse_state *ps, ast_expr *p, const char *name, src_loc loc)
{
    const char **np = ast_alloc(ps->file, (size_t)(p->npath + 1) * sizeof *np);
    if (!np) return NULL;
    memcpy(np, p->path, (size_t)p->npath * sizeof *np);
    np[p->npath] = name;
    p->path = np;
    p->npath++;
    p->loc = ast_span(p->loc, loc);
    return p;
}

/* `WORD value`: a value qualified by a word, as `ramp 0 rpm .. 12000 rpm`. */
static ast_expr *tagged(parse_state *ps, const char *word, src_loc word_loc, ast_expr *v,
                        src_loc loc)
{
    if (!v) return NULL;
    ast_expr *e = ast_expr_new(ps->file, AST_TAG, loc);
    if (!e || !(e->path = ast_alloc(ps->file, sizeof *e->path))) return NULL;
    e->path[0] = word;
    e->npath = 1;
    e->a = v;
    e->depth = v->depth + 1;
    (void)word_loc;
    return e;
}

static ast_expr *list_of(parse_state *ps, ast_vec *v, src_loc loc)
{
    ast_expr *e = ast_expr_new(ps->file, AST_LIST, loc);
    if (!e) return NULL;
    e->items = (ast_expr **)v->v;
    e->nitems = v->n;
    for (int i = 0; i < e->nitems; i++)
        if (e->items[i]->depth + 1 > e->depth) e->depth = e->items[i]->depth + 1;
    return e;
}

static ast_stmt *stmt_new(parse_state *ps, const char *head, src_loc head_loc)
{
    ast_stmt *s = ast_alloc(ps->file, sizeof *s);
    if (!s) return NULL;
    s->head = head;
    s->head_loc = head_loc;
    s->loc = head_loc;
    return s;
}

static void stmt_set_body(ast_stmt *s, ast_vec *body)
{
    s->has_body = 1;
    s->body = (ast_stmt **)body->v;
    s->nbody = body->n;
}

/* False when out of memory. */
static int stmt_set_pairs(parse_state *ps, ast_stmt *s, ast_vec *pairs)
{
    s->npairs = pairs->n;
    if (!pairs->n) return 1;
    s->pairs = ast_alloc(ps->file, (size_t)pairs->n * sizeof *s->pairs);
    if (!s->pairs) return 0;
    for (int i = 0; i < pairs->n; i++) s->pairs[i] = *(ast_pair *)pairs->v[i];
    return 1;
}
}

%union {
    ast_expr *expr;
    const char *str;
    ast_stmt *stmt;
    ast_vec vec;
}

%token <expr> NUMBER "number"
%token <str> IDENT "name"
%token <str> STRING "string"
%token PARAM "'param'"
%token DOTDOT "'..'"
%token BADCHAR "character"

%type <expr> expr primary path item value nexpr
%type <stmt> statement
%type <vec> statements items args arglist pairs body

%left '+' '-'
%left '*' '/'
%precedence NEG
%right '^'

%%

file
    : statements                    { ps->top = $1; }
    ;

statements
    : %empty                        { memset(&$$, 0, sizeof $$); }
    | statements statement          { $$ = $1; if ($2) NEED(ast_vec_push(ps->file, &$$, $2)); }
    ;

statement
    : PARAM IDENT '=' expr ';'      {
          NEED($$ = stmt_new(ps, "param", @1));
          $$->is_param = 1;
          $$->param_name = $2;
          $$->param_name_loc = @2;
          $$->value = $4;
          $$->loc = @$;
      }
    | IDENT ';'                     { NEED($$ = stmt_new(ps, $1, @1)); $$->loc = @$; }
    | IDENT body                    {
          NEED($$ = stmt_new(ps, $1, @1));
          stmt_set_body($$, &$2);
          $$->loc = @$;
      }
    | IDENT value pairs ';'         {
          NEED($$ = stmt_new(ps, $1, @1));
          $$->value = $2;
          NEED(stmt_set_pairs(ps, $$, &$3));
          $$->loc = @$;
      }
    | IDENT value pairs body        {
          NEED($$ = stmt_new(ps, $1, @1));
          $$->value = $2;
          NEED(stmt_set_pairs(ps, $$, &$3));
          stmt_set_body($$, &$4);
          $$->loc = @$;
      }
    | error ';'                     { $$ = NULL; yyerrok; }
    ;

/* A block; after an error inside it, recovery resumes at its own '}'. */
body
    : '{' statements '}'            { $$ = $2; }
    | '{' statements error '}'      { $$ = $2; yyerrok; }
    ;

pairs
    : %empty                        { memset(&$$, 0, sizeof $$); }
    | pairs IDENT value             {
          $$ = $1;
          ast_pair *pr = ast_alloc(ps->file, sizeof *pr);
          NEED(pr);
          pr->key = $2;
          pr->key_loc = @2;
          pr->value = $3;
          NEED(ast_vec_push(ps->file, &$$, pr));
      }
    ;

value
    : items                         { NEED($$ = $1.n == 1 ? (ast_expr *)$1.v[0] : list_of(ps, &$1, @$)); }
    ;

items
    : item                          { memset(&$$, 0, sizeof $$); NEED(ast_vec_push(ps->file, &$$, $1)); }
    | items ',' item                { $$ = $1; NEED(ast_vec_push(ps->file, &$$, $3)); }
    ;

item
    : expr                          { $$ = $1; }
    | expr DOTDOT expr              { NEED($$ = bounded(ps, ast_binary(ps->file, AST_RANGE, $1, $3))); }
    | IDENT ':' expr                {
          NEED($$ = ast_expr_new(ps->file, AST_PLACE, @$));
          NEED($$->path = ast_alloc(ps->file, sizeof *$$->path));
          $$->path[0] = $1;
          $$->npath = 1;
          $$->b = $3;
          $$->depth = $3->depth + 1;
          $$ = bounded(ps, $$);
      }
    | IDENT nexpr                   { NEED($$ = tagged(ps, $1, @1, $2, @$)); }
    | IDENT nexpr DOTDOT expr       {
          NEED($$ = tagged(ps, $1, @1, bounded(ps, ast_binary(ps->file, AST_RANGE, $2, $4)), @$));
      }
    ;

/* An expression that starts with a number: the value of a tagged item
   (`ramp 0 rpm .. 12000 rpm`), where a name cannot start it. */
nexpr
    : NUMBER                        { $$ = $1; }
    | nexpr '+' expr                { NEED($$ = bounded(ps, ast_binary(ps->file, AST_ADD, $1, $3))); }
    | nexpr '-' expr                { NEED($$ = bounded(ps, ast_binary(ps->file, AST_SUB, $1, $3))); }
    | nexpr '*' expr                { NEED($$ = bounded(ps, ast_binary(ps->file, AST_MUL, $1, $3))); }
    | nexpr '/' expr                { NEED($$ = bounded(ps, ast_binary(ps->file, AST_DIV, $1, $3))); }
    | nexpr '^' expr                { NEED($$ = bounded(ps, ast_binary(ps->file, AST_POW, $1, $3))); }
    ;

expr
    : primary                       { $$ = $1; }
    | expr '+' expr                 { NEED($$ = bounded(ps, ast_binary(ps->file, AST_ADD, $1, $3))); }
    | expr '-' expr                 { NEED($$ = bounded(ps, ast_binary(ps->file, AST_SUB, $1, $3))); }
    | expr '*' expr                 { NEED($$ = bounded(ps, ast_binary(ps->file, AST_MUL, $1, $3))); }
    | expr '/' expr                 { NEED($$ = bounded(ps, ast_binary(ps->file, AST_DIV, $1, $3))); }
    | expr '^' expr                 { NEED($$ = bounded(ps, ast_binary(ps->file, AST_POW, $1, $3))); }
    | '-' expr %prec NEG            { NEED($$ = unary(ps, $2, @$)); }
    | '+' expr %prec NEG            { $$ = $2; $$->loc = @$; }
    ;

primary
    : NUMBER                        { $$ = $1; }
    | STRING                        {
          NEED($$ = ast_expr_new(ps->file, AST_STRING, @$));
          $$->text = $1;
      }
    | path                          { $$ = $1; }
    | path '(' args ')'             {
          $$ = $1;
          $$->kind = AST_CALL;
          $$->items = (ast_expr **)$3.v;
          $$->nitems = $3.n;
          $$->loc = @$;
          for (int i = 0; i < $$->nitems; i++)
              if ($$->items[i]->depth + 1 > $$->depth) $$->depth = $$->items[i]->depth + 1;
          $$ = bounded(ps, $$);
      }
    | '(' expr ')'                  { $$ = $2; $$->loc = @$; }
    ;

path
    : IDENT                         { NEED($$ = path_new(ps, $1, @1)); }
    | path '.' IDENT                { NEED($$ = path_extend(ps, $1, $3, @3)); }
    ;

args
    : %empty                        { memset(&$$, 0, sizeof $$); }
    | arglist                       { $$ = $1; }
    ;

arglist
    : item                          { memset(&$$, 0, sizeof $$); NEED(ast_vec_push(ps->file, &$$, $1)); }
    | arglist ',' item              { $$ = $1; NEED(ast_vec_push(ps->file, &$$, $3)); }
    ;

%%

/* Token names as written above, without the quotes bison keeps. */
static void token_name(yysymbol_kind_t sym, char *buf, size_t size)
{
    const char *n = yysymbol_name(sym);
    size_t len = strlen(n);
    if (len >= 2 && n[0] == '"' && n[len - 1] == '"') {
        n++;
        len -= 2;
    }
    if (sym == YYSYMBOL_YYEOF) {
        n = "end of file";
        len = strlen(n);
    }
    snprintf(buf, size, "%.*s", (int)len, n);
}

/* Is sym the character token c?  (bison numbers them in order of use.) */
static int is_char(yysymbol_kind_t sym, char c)
{
    const char *n = yysymbol_name(sym);
    return n[0] == '\'' && n[1] == c && n[2] == '\'' && n[3] == '\0';
}

static int expects_char(const yysymbol_kind_t *exp, int n, char c)
{
    for (int i = 0; i < n; i++)
        if (is_char(exp[i], c)) return 1;
    return 0;
}

static int yyreport_syntax_error(const yypcontext_t *ctx, void *scanner, parse_state *ps)
{
    (void)scanner;
    enum { MAXEXP = 8 };
    yysymbol_kind_t expected[MAXEXP];
    int n = yypcontext_expected_tokens(ctx, expected, MAXEXP);
    yysymbol_kind_t tok = yypcontext_token(ctx);
    src_loc at = *yypcontext_location(ctx);
    ps->fatal = 1;
    if (ps->file->out_of_memory) return 0; /* the scanner stopped early: reported once */
    if (tok == YYSYMBOL_BADCHAR) return 0; /* the scanner has said what is wrong */
    int want_semi = n > 0 && expects_char(expected, n, ';');
    if (want_semi && (is_char(tok, '}') || at.line > ps->prev_tok.end_line)) {
        /* a statement not closed by ';': point just after its last token */
        src_loc after = ps->prev_tok;
        after.line = after.end_line;
        after.col = after.end_col = after.end_col + 1;
        diag_error(ps->diag, after, "expected ';' at the end of the statement");
        return 0;
    }
    if (is_char(tok, '=')) {
        diag_error(ps->diag, at, "unexpected '=': fields are written 'name value;' (only 'param' "
                                 "takes '=')");
        return 0;
    }
    char msg[512], name[64];
    size_t len = 0;
    token_name(tok, name, sizeof name);
    len += (size_t)snprintf(msg + len, sizeof msg - len, "unexpected %s", name);
    if (n > 0 && n < MAXEXP) {
        for (int i = 0; i < n && len < sizeof msg; i++) {
            token_name(expected[i], name, sizeof name);
            len += (size_t)snprintf(msg + len, sizeof msg - len, "%s%s",
                                    i == 0 ? ", expected " : i == n - 1 ? " or " : ", ", name);
        }
    }
    diag_error(ps->diag, at, "%s", msg);
    if (tok == YYSYMBOL_YYEOF && ps->brace_depth > 0) {
        int k = ps->brace_depth <= PARSE_MAX_BRACES ? ps->brace_depth - 1 : PARSE_MAX_BRACES - 1;
        diag_note(ps->diag, ps->braces[k], "this '{' is not closed");
    }
    return 0;
}
