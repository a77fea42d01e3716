/*
** scan.c -- token scanner for .syn and .lex files.
**
** The reference assembler used a PLY tokenizer; this one keeps its token
** classes (names, the literals + - ? . #, % comments, white space as a
** separator only) and adds line:column tracking so that every loader
** error points at the offending token.  It never reads past len and
** treats any byte it does not know as a one-character token, so no input
** can make it misbehave; deciding what is legal is the loaders' job.
*/
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "scan.h"
#include "file.h"

void rvg_scan_init(rvg_scan *s, const char *file, const char *src,
                   size_t len, char *err, size_t errsize)
{
  memset(s, 0, sizeof *s);
  s->file = file;
  s->src = src;
  s->len = len;
  s->line = s->col = 1;
  s->err = err;
  s->errsize = errsize;
  if (err && errsize) err[0] = '\0';
}

static int peek(const rvg_scan *s)
{
  return s->pos < s->len ? (unsigned char)s->src[s->pos] : -1;
}

static void advance(rvg_scan *s)
{
  if (s->pos >= s->len) return;
  if (s->src[s->pos] == '\n') { s->line++; s->col = 1; }
  else s->col++;
  s->pos++;
}

static int is_name_start(int c) { return c == '_' || (c >= 0 && c < 128 && isalpha(c)); }
static int is_name_char(int c) { return c == '_' || (c >= 0 && c < 128 && isalnum(c)); }

enum rvg_tok_kind rvg_scan_next(rvg_scan *s)
{
  int c;
  size_t n = 0;
  s->cstart = s->cend = 0;
  for (;;) {                          /* skip blanks and comments */
    c = peek(s);
    if (c == '%') {
      if (s->cend == 0) s->cstart = s->pos;
      while ((c = peek(s)) != -1 && c != '\n') advance(s);
      s->cend = s->pos;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') { advance(s); continue; }
    break;
  }
  s->tline = s->line;
  s->tcol = s->col;
  s->text[0] = '\0';
  if (c == -1) return s->kind = RVG_TOK_EOF;
  if (is_name_start(c)) {
    while (is_name_char(peek(s))) {
      if (n + 1 < sizeof s->text) s->text[n++] = (char)peek(s);
      advance(s);
    }
    s->text[n] = '\0';
    return s->kind = RVG_TOK_NAME;
  }
  if (c >= '0' && c <= '9') {
    while ((c = peek(s)) != -1 && (isdigit(c) || (c == '.' && s->pos + 1 < s->len
             && isdigit((unsigned char)s->src[s->pos + 1])))) {
      if (n + 1 < sizeof s->text) s->text[n++] = (char)c;
      advance(s);
    }
    while (is_name_char(peek(s))) {   /* "2nd": keep it one token */
      if (n + 1 < sizeof s->text) s->text[n++] = (char)peek(s);
      advance(s);
    }
    s->text[n] = '\0';
    return s->kind = RVG_TOK_NUMBER;
  }
  s->text[0] = (char)c;
  s->text[1] = '\0';
  advance(s);
  return s->kind = RVG_TOK_PUNCT;
}

char *rvg_scan_lead(const rvg_scan *s)
{
  if (s->cend <= s->cstart) return NULL;
  return strndup(s->src + s->cstart, s->cend - s->cstart);
}

void rvg_scan_put_lead(FILE *f, const char *lead)
{
  if (lead) fprintf(f, "%s\n", lead);
}

int rvg_scan_is(const rvg_scan *s, const char *t)
{
  return s->kind != RVG_TOK_EOF && strcmp(s->text, t) == 0;
}

const char *rvg_scan_what(const rvg_scan *s)
{
  static char buf[160];
  if (s->kind == RVG_TOK_EOF) return "end of file";
  if (s->kind == RVG_TOK_PUNCT) {
    unsigned char c = (unsigned char)s->text[0];
    if (c < 32 || c >= 127) { snprintf(buf, sizeof buf, "byte 0x%02x", c); return buf; }
  }
  snprintf(buf, sizeof buf, "'%s'", s->text);
  return buf;
}

int rvg_scan_error(rvg_scan *s, const char *fmt, ...)
{
  if (s->failed) return 0;
  s->failed = 1;
  if (!s->err || !s->errsize) return 0;
  int n = snprintf(s->err, s->errsize, "%s:%d:%d: ", s->file, s->tline, s->tcol);
  if (n < 0 || (size_t)n >= s->errsize) return 0;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(s->err + n, s->errsize - (size_t)n, fmt, ap);
  va_end(ap);
  return 0;
}

char *rvg_scan_slurp(const char *path, size_t *len, char *err, size_t errsize)
{
  return rvg_file_read(path, len, err, errsize);
}
