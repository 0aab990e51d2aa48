/*
 * lexer.l — tokens of the .rotor language.
 *
 * Numbers may carry a unit written right after them: `65 mm`, `7850 kg/m^3`,
 * `24.5 g*mm`, `1e7 N/m`.  The unit is the longest run of known unit names
 * joined by '*' or '/' (no spaces inside), each with an optional integer
 * power; it is converted to SI here, so the parser sees a number, its SI
 * factor and its dimension.  A word after a number that is not a unit is an
 * ordinary name (`elements 4 material steel`).
 */
%option reentrant bison-bridge bison-locations
%option noyywrap nounput noinput nodefault never-interactive
%option extra-type="parse_state *"
%option prefix="whirl_yy"

%{
#include "parse.h"
#include "parser.h"
#define YYSTYPE WHIRL_YYSTYPE
#define YYLTYPE WHIRL_YYLTYPE
#include "../compiler/units.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define YY_EXIT_FAILURE 2
/* Column bookkeeping: every action calls STEP() once its length is final. */
static void lex_step(parse_state *ps, YYLTYPE *loc, const char *text, int len)
{
    loc->line = ps->line;
    loc->col = ps->col;
    int line = ps->line, col = ps->col, last_line = line, last_col = col;
    for (int i = 0; i < len; i++) {
        last_line = line;
        last_col = col;
        if (text[i] == '\n') {
            line++;
            col = 1;
        } else {
            col++;
        }
    }
    loc->end_line = last_line;
    loc->end_col = last_col;
    ps->line = line;
    ps->col = col;
}
#define STEP() lex_step(yyextra, yylloc, yytext, (int)yyleng)
#define LOC_NOW() (*yylloc)

static void lex_number(parse_state *ps, YYSTYPE *lval, YYLTYPE *loc, const char *text, int len,
                       const char *unit, int unit_len);
%}

DIGITS  [0-9]+
NUM     ({DIGITS}(\.{DIGITS})?|\.{DIGITS})([eE][+-]?{DIGITS})?
UCH     [A-Za-z_]|\xC2\xB5
UNAME   {UCH}({UCH}|[0-9])*
UCOMP   {UNAME}(\^-?[0-9]+)?
UEXPR   {UCOMP}([*/]{UCOMP})*
IDENT   [A-Za-z_][A-Za-z0-9_]*

%%

[ \t\r]+                { STEP(); }
\n                      { STEP(); }
"#"[^\n]*               { STEP(); }
"//"[^\n]*              { STEP(); }

{NUM}[ \t]*{UEXPR}      {
                            /* split: number, blanks, unit candidate */
                            const char *t = yytext;
                            char *end;
                            errno = 0;
                            (void)strtod(t, &end);
                            int numlen = (int)(end - t);
                            int u = numlen;
                            while (t[u] == ' ' || t[u] == '\t') u++;
                            int ulen = (int)yyleng - u;
                            int good = (int)units_valid_prefix(t + u, (size_t)ulen);
                            if (good == 0) {
                                /* first word is not a unit: maybe a miscased one */
                                int w = 0;
                                while (w < ulen && t[u + w] != '*' && t[u + w] != '/' &&
                                       t[u + w] != '^')
                                    w++;
                                const unit_def *near = units_lookup_nocase(t + u, (size_t)w);
                                if (near) {
                                    yyless(u + w);
                                    STEP();
                                    YYLTYPE uloc = *yylloc;
                                    uloc.col += u;
                                    diag_error(yyextra->diag, uloc,
                                               "unknown unit '%.*s'; did you mean '%s'?", w,
                                               t + u, near->name);
                                    lex_number(yyextra, yylval, yylloc, t, numlen, near->name,
                                               (int)strlen(near->name));
                                    return NUMBER;
                                }
                                yyless(numlen);
                                STEP();
                                lex_number(yyextra, yylval, yylloc, t, numlen, NULL, 0);
                                return NUMBER;
                            }
                            yyless(u + good);
                            STEP();
                            lex_number(yyextra, yylval, yylloc, t, numlen, t + u, good);
                            return NUMBER;
                        }
{NUM}                   { STEP(); lex_number(yyextra, yylval, yylloc, yytext, (int)yyleng, NULL, 0);
                          return NUMBER; }

"param"                 { STEP(); return PARAM; }
{IDENT}                 { STEP();
                          yylval->str = ast_strdup(yyextra->file, yytext, yyleng);
                          return IDENT; }

\"([^"\\\n]|\\.)*\"     { STEP();
                          yylval->str = ast_strdup(yyextra->file, yytext + 1, yyleng - 2);
                          return STRING; }
\"([^"\\\n]|\\.)*       { STEP();
                          diag_error(yyextra->diag, LOC_NOW(), "unterminated string");
                          yylval->str = ast_strdup(yyextra->file, yytext + 1, yyleng - 1);
                          return STRING; }

".."                    { STEP(); return DOTDOT; }
[;{}(),.:=+\-*/^]       { STEP(); return yytext[0]; }

.                       { STEP();
                          unsigned char c = (unsigned char)yytext[0];
                          if (c >= 0x20 && c < 0x7f)
                              diag_error(yyextra->diag, LOC_NOW(), "unexpected character '%c'", c);
                          else
                              diag_error(yyextra->diag, LOC_NOW(),
                                         "unexpected byte 0x%02x (only ASCII is allowed outside comments, and 'µ' in units)", c);
                        }

%%

static void lex_number(parse_state *ps, YYSTYPE *lval, YYLTYPE *loc, const char *text, int len,
                       const char *unit, int unit_len)
{
    ast_expr *e = ast_expr_new(ps->file, AST_NUM, *loc);
    char buf[128];
    int n = len < (int)sizeof buf - 1 ? len : (int)sizeof buf - 1;
    memcpy(buf, text, (size_t)n);
    buf[n] = '\0';
    errno = 0;
    e->num = strtod(buf, NULL);
    if (errno == ERANGE && fabs(e->num) > 1.0) {
        YYLTYPE nl = *loc;
        nl.end_line = nl.line;
        nl.end_col = nl.col + len - 1;
        diag_error(ps->diag, nl, "number '%s' is too large", buf);
        e->num = 0.0;
    }
    if (unit) {
        size_t bad_at, bad_len;
        e->unit_text = ast_strdup(ps->file, unit, (size_t)unit_len);
        if (!units_parse(unit, (size_t)unit_len, &e->unit_factor, &e->dim, &bad_at, &bad_len)) {
            e->unit_factor = 1.0;
            e->dim = dim_none();
        }
    }
    lval->expr = e;
}
