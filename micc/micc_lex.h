/*
** micc_lex.h: lexical analyser for MIC, the Microbot Instruction Code.
**
** Splits a MIC source (any bytes, not NUL-terminated) into tokens with
** their line and column, skipping blanks and (* ... *) comments, which
** may span lines.  MIC is case-insensitive: keywords are recognised in
** any case and identifiers compare upper-cased.  Bad characters and
** unterminated comments are reported through micc_diag and turned into
** TK_ERROR tokens so the parser can resynchronise.
*/
#ifndef micc_lex_h
#define micc_lex_h

#include <stddef.h>

#include "micc_diag.h"

#define MICC_TOKEN_MAX 32     /* longest number or identifier, bytes */

/* grep "ORDER TOKEN": keep micc_lex.c's names in this order */
typedef enum micc_tok {
  TK_EOF = 0,     /* end of input */
  TK_ERROR,       /* bad character or token, already reported */
  TK_NUMBER,      /* unsigned decimal: 12, 12., 12.5, .5 */
  TK_IDENT,       /* letter { letter | digit | _ } */
  TK_MOVE,        /* keywords, any case */
  TK_OPEN,
  TK_GRIP,
  TK_SPEED,
  TK_POINT,
  TK_LPAREN,      /* ( */
  TK_RPAREN,      /* ) */
  TK_COMMA,       /* , */
  TK_EQUAL,       /* = */
  TK_PLUS,        /* + */
  TK_MINUS        /* - */
} micc_tok;

typedef struct micc_token {
  micc_tok kind;      /* what it is */
  const char *text;   /* its bytes in the source */
  size_t len;         /* their number */
  int line;           /* 1-based line of its first byte */
  int col;            /* 1-based byte column of its first byte */
  double value;       /* TK_NUMBER only */
} micc_token;

typedef struct micc_lex {
  const char *src;    /* the whole source */
  size_t len;         /* its length */
  size_t pos;         /* next byte to read */
  int line;           /* line of src[pos] */
  int col;            /* column of src[pos] */
  micc_diags *diags;  /* where errors go */
} micc_lex;

void micc_lex_init(micc_lex *ls, const char *src, size_t len, micc_diags *diags);
/* The next token; TK_EOF forever at the end. */
void micc_lex_next(micc_lex *ls, micc_token *t);
/* How a token is shown in messages: 'move', '(', end of file, '\x01'. */
void micc_tok_describe(const micc_token *t, char *out, size_t outlen);
/* Name of a token kind as the grammar writes it: "MOVE", "'('", "number". */
const char *micc_tok_name(micc_tok k);

#endif
