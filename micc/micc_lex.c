/*
** micc_lex.c: lexical analyser for MIC, the Microbot Instruction Code.
**
** A hand-written scanner over a byte array with an explicit length, so
** that NUL bytes and binary garbage are just more bad characters.  Each
** error is reported once, at its position, and the scanner always moves
** forward by at least one byte, so any input ends in TK_EOF.
*/
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "micc_lex.h"

/* grep "ORDER TOKEN" */
static const char *const tok_names[] = {
  "end of file", "bad token", "number", "identifier",
  "MOVE", "OPEN", "GRIP", "SPEED", "POINT",
  "'('", "')'", "','", "'='", "'+'", "'-'"
};

static const struct {
  const char *word;   /* the keyword, upper case */
  micc_tok kind;      /* its token */
} keywords[] = {
  { "MOVE", TK_MOVE }, { "OPEN", TK_OPEN }, { "GRIP", TK_GRIP },
  { "SPEED", TK_SPEED }, { "POINT", TK_POINT },
};

void micc_lex_init(micc_lex *ls, const char *src, size_t len, micc_diags *diags)
{
  ls->src = src;
  ls->len = len;
  ls->pos = 0;
  ls->line = 1;
  ls->col = 1;
  ls->diags = diags;
}

static int peek(const micc_lex *ls, size_t ahead)
{
  return ls->pos + ahead < ls->len ? (unsigned char)ls->src[ls->pos + ahead] : -1;
}

static void advance(micc_lex *ls)
{
  if (ls->pos >= ls->len)
    return;
  if (ls->src[ls->pos] == '\n') {
    ls->line++;
    ls->col = 1;
  } else {
    ls->col++;
  }
  ls->pos++;
}

static int is_alpha(int c)
{
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

static int is_digit(int c)
{
  return c >= '0' && c <= '9';
}

/* Skip blanks and comments.  Returns 0, or -1 after reporting an
** unterminated comment (the rest of the input is then consumed). */
static int skip_space(micc_lex *ls)
{
  for (;;) {
    int c = peek(ls, 0);
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      advance(ls);
    } else if (c == '(' && peek(ls, 1) == '*') {
      int line = ls->line, col = ls->col;
      advance(ls);
      advance(ls);
      /* "(*)" does not close itself: the closing "*)" starts after "(*" */
      while (ls->pos < ls->len && !(peek(ls, 0) == '*' && peek(ls, 1) == ')'))
        advance(ls);
      if (ls->pos >= ls->len) {
        micc_diag_add(ls->diags, MICC_SYNTAX, line, col,
                      "unterminated comment: '(*' has no matching '*)'");
        return -1;
      }
      advance(ls);
      advance(ls);
    } else {
      return 0;
    }
  }
}

void micc_lex_next(micc_lex *ls, micc_token *t)
{
  int c;
  size_t i;
  t->value = 0;
  if (skip_space(ls) < 0) {
    t->kind = TK_ERROR;
    t->text = ls->src + ls->pos;
    t->len = 0;
    t->line = ls->line;
    t->col = ls->col;
    return;
  }
  t->text = ls->src + ls->pos;
  t->len = 0;
  t->line = ls->line;
  t->col = ls->col;
  t->value = 0;
  c = peek(ls, 0);
  if (c < 0) {
    t->kind = TK_EOF;
    return;
  }
  if (is_alpha(c)) {
    while (is_alpha(peek(ls, 0)) || is_digit(peek(ls, 0)) || peek(ls, 0) == '_')
      advance(ls);
    t->len = (size_t)(ls->src + ls->pos - t->text);
    t->kind = TK_IDENT;
    for (i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
      if (strlen(keywords[i].word) == t->len &&
          strncasecmp(keywords[i].word, t->text, t->len) == 0)
        t->kind = keywords[i].kind;
    if (t->kind == TK_IDENT && t->len > MICC_TOKEN_MAX) {
      micc_diag_add(ls->diags, MICC_SYNTAX, t->line, t->col,
                    "identifier too long (%zu characters, at most %d)",
                    t->len, MICC_TOKEN_MAX);
      t->kind = TK_ERROR;
    }
    return;
  }
  if (is_digit(c) || (c == '.' && is_digit(peek(ls, 1)))) {
    char buf[MICC_TOKEN_MAX + 1];
    while (is_digit(peek(ls, 0)))
      advance(ls);
    if (peek(ls, 0) == '.') {
      advance(ls);
      while (is_digit(peek(ls, 0)))
        advance(ls);
    }
    t->len = (size_t)(ls->src + ls->pos - t->text);
    if (t->len > MICC_TOKEN_MAX) {
      micc_diag_add(ls->diags, MICC_SYNTAX, t->line, t->col,
                    "number too long (%zu characters, at most %d)",
                    t->len, MICC_TOKEN_MAX);
      t->kind = TK_ERROR;
      return;
    }
    memcpy(buf, t->text, t->len);
    buf[t->len] = '\0';
    t->value = strtod(buf, NULL);
    t->kind = TK_NUMBER;
    return;
  }
  advance(ls);
  t->len = 1;
  switch (c) {
  case '(': t->kind = TK_LPAREN; return;
  case ')': t->kind = TK_RPAREN; return;
  case ',': t->kind = TK_COMMA; return;
  case '=': t->kind = TK_EQUAL; return;
  case '+': t->kind = TK_PLUS; return;
  case '-': t->kind = TK_MINUS; return;
  default: break;
  }
  {
    char d[32];
    micc_token bad = *t;
    bad.kind = TK_ERROR;
    micc_tok_describe(&bad, d, sizeof d);
    micc_diag_add(ls->diags, MICC_SYNTAX, t->line, t->col, "unexpected character %s", d);
  }
  t->kind = TK_ERROR;
}

void micc_tok_describe(const micc_token *t, char *out, size_t outlen)
{
  size_t i, o = 0, n;
  if (t->kind == TK_EOF) {
    snprintf(out, outlen, "end of file");
    return;
  }
  if (outlen < 8) {
    if (outlen)
      out[0] = '\0';
    return;
  }
  n = t->len > 20 ? 20 : t->len;
  out[o++] = '\'';
  for (i = 0; i < n && o + 6 < outlen; i++) {
    unsigned char c = (unsigned char)t->text[i];
    if (c >= 0x20 && c < 0x7f && c != '\'' && c != '\\')
      out[o++] = (char)c;
    else
      o += (size_t)snprintf(out + o, outlen - o, "\\x%02x", c);
  }
  if (n < t->len && o + 4 < outlen) {
    memcpy(out + o, "...", 3);
    o += 3;
  }
  out[o++] = '\'';
  out[o] = '\0';
}

const char *micc_tok_name(micc_tok k)
{
  if ((size_t)k < sizeof tok_names / sizeof tok_names[0])
    return tok_names[k];
  return "?";
}
