/*
** micc_parse.c: parser for MIC, from tokens to a list of statements.
**
** Grammar (docs/mic.md has the full EBNF and the meaning):
**   program   = { statement } EOF
**   statement = "MOVE" ( values6 | name ) | "OPEN" | "GRIP" values1
**             | "SPEED" values1 | "POINT" name "=" values6
**   valuesN   = "(" number { "," number } ")"     exactly N numbers
**   number    = [ "+" | "-" ] NUMBER
** Each parse function reports its own error and returns 0; the statement
** loop then resynchronises on the next statement keyword.
*/
#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "micc_parse.h"

#define MAXVALUES 6

typedef struct parser {
  micc_lex ls;          /* the token source */
  micc_token t;         /* current token (one lookahead) */
  micc_prog *prog;      /* what is being built */
  micc_diags *diags;    /* where errors go */
  int errors;           /* errors reported by this parse */
} parser;

void micc_prog_init(micc_prog *p)
{
  memset(p, 0, sizeof *p);
}

void micc_prog_free(micc_prog *p)
{
  free(p->s);
  free(p->pt);
  free(p->idx);
  micc_prog_init(p);
}

static void next(parser *ps)
{
  int before = ps->diags->total;
  micc_lex_next(&ps->ls, &ps->t);
  ps->errors += ps->diags->total - before;
}

/* The one error path of the parser: "expected X but found Y".  Tokens
** that are already errors were reported by the lexer; say nothing more. */
static int expected(parser *ps, const char *what)
{
  char found[64];
  if (ps->t.kind == TK_ERROR)
    return 0;
  micc_tok_describe(&ps->t, found, sizeof found);
  micc_diag_add(ps->diags, MICC_SYNTAX, ps->t.line, ps->t.col,
                "expected %s but found %s", what, found);
  ps->errors++;
  return 0;
}

static int is_statement_start(micc_tok k)
{
  return k == TK_MOVE || k == TK_OPEN || k == TK_GRIP || k == TK_SPEED ||
         k == TK_POINT || k == TK_EOF;
}

/* Skip to the next statement keyword (or EOF). */
static void sync(parser *ps)
{
  while (!is_statement_start(ps->t.kind))
    next(ps);
}

static uint32_t hash_name(const char *s, size_t n)
{
  uint32_t h = 2166136261u;
  size_t i;
  for (i = 0; i < n; i++)
    h = (h ^ (uint32_t)toupper((unsigned char)s[i])) * 16777619u;
  return h;
}

/* The index slot for name: the one holding it, or the free one where it
** would go.  The points themselves are a dense array (96 bytes each, no
** empty slots); the table holds only 4-byte indices, so a program of many
** points costs little more than the points. */
static uint32_t *slot(const micc_prog *prog, const uint32_t *idx, size_t cap,
                      const char *name, size_t len)
{
  size_t i = hash_name(name, len) & (cap - 1);
  while (idx[i] != 0) {
    const micc_point *p = &prog->pt[idx[i] - 1];
    if (strlen(p->name) == len && strncasecmp(p->name, name, len) == 0)
      break;
    i = (i + 1) & (cap - 1);
  }
  return (uint32_t *)&idx[i];
}

const micc_point *micc_prog_point(const micc_prog *prog, const char *name, size_t len)
{
  uint32_t *s;
  if (prog->capidx == 0 || len == 0 || len > MICC_TOKEN_MAX)
    return NULL;
  s = slot(prog, prog->idx, prog->capidx, name, len);
  return *s ? &prog->pt[*s - 1] : NULL;
}

/* Insert a new point (the caller checked it is not there); 0 on no memory. */
static int add_point(micc_prog *prog, const char *name, size_t len, const tm_pose *pose,
                     int line)
{
  micc_point *p;
  size_t i;
  if (prog->npt >= UINT32_MAX - 1)
    return 0;
  if (prog->npt == prog->cappt) {
    size_t cap = prog->cappt ? prog->cappt * 2 : 64;
    micc_point *pt = realloc(prog->pt, cap * sizeof *pt);
    if (pt == NULL)
      return 0;
    prog->pt = pt;
    prog->cappt = cap;
  }
  if ((prog->npt + 1) * 2 > prog->capidx) {
    size_t cap = prog->capidx ? prog->capidx * 2 : 128;
    uint32_t *idx = calloc(cap, sizeof *idx);
    if (idx == NULL)
      return 0;
    for (i = 0; i < prog->npt; i++)
      *slot(prog, idx, cap, prog->pt[i].name, strlen(prog->pt[i].name)) = (uint32_t)(i + 1);
    free(prog->idx);
    prog->idx = idx;
    prog->capidx = cap;
  }
  p = &prog->pt[prog->npt];
  memset(p, 0, sizeof *p);
  for (i = 0; i < len; i++)
    p->name[i] = (char)toupper((unsigned char)name[i]);
  p->name[len] = '\0';
  p->pose = *pose;
  p->line = line;
  *slot(prog, prog->idx, prog->capidx, p->name, len) = (uint32_t)(prog->npt + 1);
  prog->npt++;
  return 1;
}

static micc_stmt *add_stmt(parser *ps, micc_skind kind, int line, int col)
{
  micc_prog *prog = ps->prog;
  micc_stmt *s;
  if (kind != MICC_S_SPEED && prog->nsteps >= MICC_STEPS_MAX) {
    micc_diag_add(ps->diags, MICC_PROGRAM, line, col,
                  "program far too long: stopped reading after %d steps "
                  "(the TeachMover holds %d)", MICC_STEPS_MAX, TM_MEM_STEPS);
    ps->errors++;
    prog->stopped = 1;
    return NULL;
  }
  if (prog->n == prog->cap) {
    size_t cap = prog->cap ? prog->cap * 2 : 64;
    micc_stmt *p = realloc(prog->s, cap * sizeof *p);
    if (p == NULL) {
      prog->nomem = 1;
      return NULL;
    }
    prog->s = p;
    prog->cap = cap;
  }
  s = &prog->s[prog->n++];
  memset(s, 0, sizeof *s);
  if (kind != MICC_S_SPEED)
    prog->nsteps++;
  s->kind = kind;
  s->line = s->end_line = line;
  s->col = col;
  return s;
}

/* number = [ "+" | "-" ] NUMBER */
static int number(parser *ps, double *v)
{
  double sign = 1;
  if (ps->t.kind == TK_PLUS || ps->t.kind == TK_MINUS) {
    sign = ps->t.kind == TK_MINUS ? -1 : 1;
    next(ps);
  }
  if (ps->t.kind != TK_NUMBER)
    return expected(ps, "a number");
  *v = sign * ps->t.value;
  next(ps);
  return 1;
}

/* "(" number { "," number } ")" with exactly n numbers; `what` names the
** statement and its values for the count error.  Sets *end_line. */
static int values(parser *ps, double *v, int n, const char *what, int *end_line)
{
  int line = ps->t.line, col = ps->t.col, count = 0;
  if (ps->t.kind != TK_LPAREN)
    return expected(ps, "'('");
  next(ps);
  if (ps->t.kind != TK_RPAREN) {
    for (;;) {
      double x;
      if (!number(ps, &x))
        return 0;
      if (count < n)
        v[count] = x;
      count++;
      if (ps->t.kind == TK_RPAREN)
        break;
      if (ps->t.kind != TK_COMMA)
        return expected(ps, "',' or ')'");
      next(ps);
    }
  }
  *end_line = ps->t.line;
  next(ps);
  if (count != n) {
    micc_diag_add(ps->diags, MICC_SYNTAX, line, col, "%s needs %d value%s, found %d",
                  what, n, n == 1 ? "" : "s", count);
    ps->errors++;
    return 0;
  }
  return 1;
}

static void set_pose(tm_pose *p, const double *v)
{
  p->x = v[0];
  p->y = v[1];
  p->z = v[2];
  p->pitch = v[3];
  p->roll = v[4];
  p->grip = v[5];
}

static const char six[] = "a point (x, y, z, pitch, roll, grip)";

static int st_move(parser *ps)
{
  micc_token kw = ps->t;
  double v[MAXVALUES];
  micc_stmt *s;
  next(ps);
  if (ps->t.kind == TK_IDENT) {
    const micc_point *p = micc_prog_point(ps->prog, ps->t.text, ps->t.len);
    char d[64];
    if (p == NULL) {
      micc_tok_describe(&ps->t, d, sizeof d);
      micc_diag_add(ps->diags, MICC_PROGRAM, ps->t.line, ps->t.col, "undefined point %s", d);
      ps->errors++;
      next(ps);
      return 0;
    }
    if ((s = add_stmt(ps, MICC_S_MOVE, kw.line, kw.col)) == NULL)
      return 0;
    s->pose = p->pose;
    s->end_line = ps->t.line;
    memcpy(s->name, p->name, sizeof s->name);
    next(ps);
    return 1;
  }
  if (ps->t.kind != TK_LPAREN)
    return expected(ps, "'(' or a point name after MOVE");
  {
    int end_line;
    if (!values(ps, v, 6, six, &end_line))
      return 0;
    if ((s = add_stmt(ps, MICC_S_MOVE, kw.line, kw.col)) == NULL)
      return 0;
    set_pose(&s->pose, v);
    s->end_line = end_line;
  }
  return 1;
}

static int st_one(parser *ps, micc_skind kind, const char *what)
{
  micc_token kw = ps->t;
  double v;
  int end_line;
  micc_stmt *s;
  next(ps);
  if (!values(ps, &v, 1, what, &end_line))
    return 0;
  if (kind == MICC_S_SPEED && !(v >= 0 && v <= TM_SPEED_MAX && v == (double)(int)v)) {
    micc_diag_add(ps->diags, MICC_PROGRAM, kw.line, kw.col,
                  "SPEED must be a whole number 0..%d, found %g", TM_SPEED_MAX, v);
    ps->errors++;
    return 0;
  }
  if ((s = add_stmt(ps, kind, kw.line, kw.col)) == NULL)
    return 0;
  s->value = v;
  s->end_line = end_line;
  return 1;
}

static int st_point(parser *ps)
{
  micc_token name;
  double v[MAXVALUES];
  tm_pose pose;
  int end_line;
  const micc_point *old;
  next(ps);
  if (ps->t.kind >= TK_MOVE && ps->t.kind <= TK_POINT) {
    /* a keyword: say so, and step over it so it starts no statement */
    char d[64];
    micc_tok_describe(&ps->t, d, sizeof d);
    micc_diag_add(ps->diags, MICC_SYNTAX, ps->t.line, ps->t.col,
                  "%s is a keyword and cannot name a point", d);
    ps->errors++;
    next(ps);
    return 0;
  }
  if (ps->t.kind != TK_IDENT)
    return expected(ps, "a point name after POINT");
  name = ps->t;
  next(ps);
  if (ps->t.kind != TK_EQUAL)
    return expected(ps, "'=' after the point name");
  next(ps);
  if (!values(ps, v, 6, six, &end_line))
    return 0;
  old = micc_prog_point(ps->prog, name.text, name.len);
  if (old != NULL) {
    micc_diag_add(ps->diags, MICC_PROGRAM, name.line, name.col,
                  "point '%s' already defined on line %d", old->name, old->line);
    ps->errors++;
    return 0;
  }
  set_pose(&pose, v);
  if (!add_point(ps->prog, name.text, name.len, &pose, name.line)) {
    ps->prog->nomem = 1;
    return 0;
  }
  return 1;
}

int micc_parse(const char *src, size_t len, micc_prog *prog, micc_diags *diags)
{
  parser ps;
  ps.prog = prog;
  ps.diags = diags;
  ps.errors = 0;
  micc_lex_init(&ps.ls, src, len, diags);
  next(&ps);
  while (ps.t.kind != TK_EOF && !micc_diag_full(diags) && !prog->nomem &&
         !prog->stopped) {
    int ok;
    switch (ps.t.kind) {
    case TK_MOVE:  ok = st_move(&ps); break;
    case TK_OPEN: {
      micc_stmt *s = add_stmt(&ps, MICC_S_OPEN, ps.t.line, ps.t.col);
      next(&ps);
      ok = s != NULL;
      break;
    }
    case TK_GRIP:  ok = st_one(&ps, MICC_S_GRIP, "GRIP (width)"); break;
    case TK_SPEED: ok = st_one(&ps, MICC_S_SPEED, "SPEED (speed)"); break;
    case TK_POINT: ok = st_point(&ps); break;
    default:
      ok = expected(&ps, "a statement (MOVE, OPEN, GRIP, SPEED or POINT)");
      next(&ps);
      break;
    }
    if (!ok)
      sync(&ps);
  }
  if (prog->nomem) {
    micc_diag_add(diags, MICC_PROGRAM, 0, 0, "out of memory");
    ps.errors++;
  }
  return ps.errors;
}
