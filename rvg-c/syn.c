/*
** syn.c -- RVG grammars: the .syn loader and the production table.
**
** The loader reads the format of the public reference assembler
** (glennblank/rvg gramasm.py): ordering_features, optional defaultcond
** and boundaries, productions "p NAME cond VEC change VEC [action ...]",
** and "initfinal NAME" as the last token.  It compiles every vector to
** the two-bit-vector form of vec.c, every action to an opcode, and the
** initial state to initfinal's change applied to an all-? vector.  The
** reference's quirks are kept where files depend on them (a later vector
** item overrides an earlier one; duplicate names bind to the first;
** `save` of an unknown register is dropped, with a warning) and one is
** extended: `open ROLE` is an action that starts a CPSR frame.  Every
** error stops loading with file:line:column; nothing is ever trusted to
** be well formed, which is what the fuzz target checks.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "scan.h"
#include "file.h"
#include "syn.h"

typedef struct loader {
  rvg_scan s;                        /* the token stream */
  rvg_grammar *g;                    /* the grammar being built */
} loader;

FILE *rvg_syn_warnings;              /* NULL: stderr; set to silence */
int rvg_syn_quiet;                   /* nonzero: no warnings at all */

static char *dupstr(const char *t)
{
  size_t n = strlen(t) + 1;
  char *p = malloc(n);
  if (p) memcpy(p, t, n);
  return p;
}

/* Append a string to a growing array; returns its index or -1. */
static int push_name(char ***arr, int *n, const char *t)
{
  char **na = realloc(*arr, sizeof(char *) * (size_t)(*n + 1));
  if (!na) return -1;
  *arr = na;
  if (!(na[*n] = dupstr(t))) return -1;
  return (*n)++;
}

static int find_name(char **arr, int n, const char *t)
{
  for (int i = 0; i < n; i++) if (strcmp(arr[i], t) == 0) return i;
  return -1;
}

rvg_word *rvg_syn_newvec(const rvg_grammar *g)
{
  return calloc(2 * (size_t)g->nw, sizeof(rvg_word));
}

static int is_sign(const rvg_scan *s)
{
  return s->kind == RVG_TOK_PUNCT &&
         (s->text[0] == '+' || s->text[0] == '-' || s->text[0] == '?');
}

/* VECTOR: items +F -F ?F +A..B; stops at the first non-sign token,
** which stays current. */
static int parse_vector(loader *L, rvg_word *v)
{
  rvg_scan *s = &L->s;
  rvg_grammar *g = L->g;
  while (is_sign(s)) {
    char sign = s->text[0];
    rvg_scan_next(s);
    if (s->kind != RVG_TOK_NAME || rvg_syn_feature(g, s->text) < 0)
      return rvg_scan_error(s, "Expected ordering feature but found %s", rvg_scan_what(s));
    int a = rvg_syn_feature(g, s->text), b = a;
    rvg_scan_next(s);
    if (rvg_scan_is(s, ".")) {
      rvg_scan_next(s);
      if (!rvg_scan_is(s, "."))
        return rvg_scan_error(s, "Expected '..' but found %s", rvg_scan_what(s));
      rvg_scan_next(s);
      if (s->kind != RVG_TOK_NAME || rvg_syn_feature(g, s->text) < 0)
        return rvg_scan_error(s, "Expected ordering feature but found %s", rvg_scan_what(s));
      b = rvg_syn_feature(g, s->text);
      if (b < a)
        return rvg_scan_error(s, "range ends at %s, before where it starts", s->text);
      rvg_scan_next(s);
    }
    for (int i = a; i <= b; i++) rvg_vec_set(v, g->nw, i, sign);
  }
  return 1;
}

static int parse_actions(loader *L, rvg_prod *p)
{
  rvg_scan *s = &L->s;
  rvg_grammar *g = L->g;
  for (;;) {
    rvg_action a = { RVG_ACT_LEX, 0 };
    if (s->kind != RVG_TOK_NAME) break;
    if (rvg_scan_is(s, "lex")) a.kind = RVG_ACT_LEX;
    else if (rvg_scan_is(s, "storeRel")) a.kind = RVG_ACT_STOREREL;
    else if (rvg_scan_is(s, "restoreRel")) a.kind = RVG_ACT_RESTOREREL;
    else if (rvg_scan_is(s, "save") || rvg_scan_is(s, "open")) {
      int save = rvg_scan_is(s, "save");
      rvg_scan_next(s);
      if (s->kind != RVG_TOK_NAME)
        return rvg_scan_error(s, "Expected %s name but found %s",
                              save ? "boundary" : "role", rvg_scan_what(s));
      if (save) {
        a.kind = RVG_ACT_SAVE;
        a.arg = find_name(g->bound, g->nbound, s->text);
        if (a.arg < 0) {               /* the reference drops it silently */
          if (!rvg_syn_quiet)
            fprintf(rvg_syn_warnings ? rvg_syn_warnings : stderr,
                    "%s:%d:%d: warning: unknown boundary %s, save dropped\n",
                    s->file, s->tline, s->tcol, s->text);
          rvg_scan_next(s);
          continue;
        }
      } else {
        a.kind = RVG_ACT_OPEN;
        a.arg = find_name(g->role, g->nrole, s->text);
        if (a.arg < 0 && (a.arg = push_name(&g->role, &g->nrole, s->text)) < 0)
          return rvg_scan_error(s, "out of memory");
      }
    } else break;
    rvg_action *na = realloc(p->act, sizeof *na * (size_t)(p->nact + 1));
    if (!na) return rvg_scan_error(s, "out of memory");
    p->act = na;
    p->act[p->nact++] = a;
    rvg_scan_next(s);
  }
  return 1;
}

static int parse_production(loader *L)
{
  rvg_scan *s = &L->s;
  rvg_grammar *g = L->g;
  rvg_prod *np = realloc(g->prod, sizeof *np * (size_t)(g->nprod + 1));
  if (!np) return rvg_scan_error(s, "out of memory");
  g->prod = np;
  rvg_prod *p = &g->prod[g->nprod];
  memset(p, 0, sizeof *p);
  p->line = s->tline;
  char *lead = rvg_scan_lead(s);
  rvg_scan_next(s);                   /* past 'p' */
  if (s->kind != RVG_TOK_NAME) {
    free(lead);
    return rvg_scan_error(s, "Expected production name but found %s", rvg_scan_what(s));
  }
  p->name = dupstr(s->text);
  p->cond = rvg_syn_newvec(g);
  p->change = rvg_syn_newvec(g);
  p->lead = lead;
  g->nprod++;                          /* owned by g from here on */
  if (!p->name || !p->cond || !p->change) return rvg_scan_error(s, "out of memory");
  rvg_vec_copy(p->cond, g->defcond, g->nw);
  rvg_scan_next(s);
  if (!rvg_scan_is(s, "cond"))
    return rvg_scan_error(s, "Expected cond but found %s", rvg_scan_what(s));
  rvg_scan_next(s);
  if (!parse_vector(L, p->cond)) return 0;
  if (!rvg_scan_is(s, "change"))
    return rvg_scan_error(s, "Expected change but found %s", rvg_scan_what(s));
  rvg_scan_next(s);
  if (!parse_vector(L, p->change)) return 0;
  if (rvg_scan_is(s, "action")) {
    rvg_scan_next(s);
    if (!parse_actions(L, p)) return 0;
  }
  return 1;
}

static unsigned name_hash(const char *t)
{
  unsigned h = 2166136261u;          /* FNV-1a */
  for (; *t; t++) h = (h ^ (unsigned char)*t) * 16777619u;
  return h;
}

/* The production-name table: a lexicon names a production in every
** item of every entry, so a linear scan made loading quadratic. */
static void hash_names(rvg_grammar *g)
{
  int size = 16;
  while (size < 2 * g->nprod + 1) size *= 2;
  int *t = calloc((size_t)size, sizeof *t);
  free(g->pslot);
  g->pslot = t;
  g->pslots = t ? size : 0;
  g->pcount = t ? g->nprod : -1;
  for (int i = 0; t && i < g->nprod; i++) {
    unsigned k = name_hash(g->prod[i].name) & (unsigned)(size - 1);
    while (t[k] && strcmp(g->prod[t[k] - 1].name, g->prod[i].name) != 0)
      k = (k + 1) & (unsigned)(size - 1);
    if (!t[k]) t[k] = i + 1;           /* the first of a name wins */
  }
}

void rvg_syn_refresh(rvg_grammar *g)
{
  hash_names(g);
  for (int i = 0; i < g->nprod; i++) {
    rvg_prod *p = &g->prod[i];
    p->lexes = 0;
    for (int k = 0; k < p->nact; k++)
      if (p->act[k].kind == RVG_ACT_LEX) { p->lexes = 1; break; }
  }
  if (g->init && g->initfinal >= 0 && g->initfinal < g->nprod) {
    rvg_vec_clear(g->init, g->nw);
    rvg_vec_change(g->init, g->prod[g->initfinal].change, g->nw);
  }
}

rvg_grammar *rvg_syn_parse(const char *file, const char *src, size_t len,
                           char *err, size_t errsize)
{
  loader L;
  rvg_scan *s = &L.s;
  rvg_scan_init(s, file, src, len, err, errsize);
  rvg_grammar *g = L.g = calloc(1, sizeof *g);
  if (!g) { snprintf(err, errsize, "%s: out of memory", file); return NULL; }
  g->initfinal = -1;
  rvg_scan_next(s);
  g->lead[0] = rvg_scan_lead(s);
  if (!rvg_scan_is(s, "ordering_features")) {
    rvg_scan_error(s, "Expected ordering_features but found %s", rvg_scan_what(s));
    goto fail;
  }
  while (rvg_scan_next(s) == RVG_TOK_NAME) {
    if (rvg_scan_is(s, "defaultcond") || rvg_scan_is(s, "boundaries") ||
        rvg_scan_is(s, "productions")) break;
    if (find_name(g->feat, g->nfeat, s->text) >= 0) {
      rvg_scan_error(s, "feature %s is listed twice", s->text);
      goto fail;
    }
    if (push_name(&g->feat, &g->nfeat, s->text) < 0) { rvg_scan_error(s, "out of memory"); goto fail; }
  }
  if (g->nfeat == 0) { rvg_scan_error(s, "Expected ordering feature but found %s", rvg_scan_what(s)); goto fail; }
  g->nw = rvg_vec_words(g->nfeat);
  if (!(g->defcond = rvg_syn_newvec(g)) || !(g->init = rvg_syn_newvec(g))) {
    rvg_scan_error(s, "out of memory"); goto fail;
  }
  if (rvg_scan_is(s, "defaultcond")) {
    g->lead[1] = rvg_scan_lead(s);
    g->has_defcond = 1;
    rvg_scan_next(s);
    if (!parse_vector(&L, g->defcond)) goto fail;
  }
  if (rvg_scan_is(s, "boundaries")) {
    g->lead[2] = rvg_scan_lead(s);
    while (rvg_scan_next(s) == RVG_TOK_NAME && !rvg_scan_is(s, "productions")) {
      if (find_name(g->bound, g->nbound, s->text) >= 0) {
        rvg_scan_error(s, "boundary %s is listed twice", s->text); goto fail;
      }
      if (push_name(&g->bound, &g->nbound, s->text) < 0) { rvg_scan_error(s, "out of memory"); goto fail; }
    }
  }
  if (!rvg_scan_is(s, "productions")) {
    rvg_scan_error(s, "Expected productions but found %s", rvg_scan_what(s)); goto fail;
  }
  g->lead[3] = rvg_scan_lead(s);
  rvg_scan_next(s);
  for (;;) {
    if (rvg_scan_is(s, "initfinal") || rvg_scan_is(s, "init_final")) break;
    if (!rvg_scan_is(s, "p")) {
      rvg_scan_error(s, "Expected p or initfinal but found %s", rvg_scan_what(s)); goto fail;
    }
    if (!parse_production(&L)) goto fail;
  }
  if (g->nprod == 0) { rvg_scan_error(s, "Expected p but found %s", rvg_scan_what(s)); goto fail; }
  g->lead[4] = rvg_scan_lead(s);
  rvg_scan_next(s);
  if (s->kind != RVG_TOK_NAME || (g->initfinal = rvg_syn_find(g, s->text)) < 0) {
    rvg_scan_error(s, "Expected production name but found %s", rvg_scan_what(s)); goto fail;
  }
  if (rvg_scan_next(s) != RVG_TOK_EOF) {
    rvg_scan_error(s, "Expected end of file after initfinal but found %s", rvg_scan_what(s)); goto fail;
  }
  g->tail = rvg_scan_lead(s);
  rvg_syn_refresh(g);
  return g;
fail:
  if (err && errsize && !err[0]) snprintf(err, errsize, "%s: cannot load grammar", file);
  rvg_syn_free(g);
  return NULL;
}

rvg_grammar *rvg_syn_load(const char *path, char *err, size_t errsize)
{
  size_t len;
  char *src = rvg_scan_slurp(path, &len, err, errsize);
  if (!src) return NULL;
  rvg_grammar *g = rvg_syn_parse(path, src, len, err, errsize);
  free(src);
  return g;
}

static void free_names(char **a, int n)
{
  for (int i = 0; i < n; i++) free(a[i]);
  free(a);
}

void rvg_syn_free(rvg_grammar *g)
{
  if (!g) return;
  for (int i = 0; i < g->nprod; i++) {
    free(g->prod[i].name); free(g->prod[i].cond);
    free(g->prod[i].change); free(g->prod[i].act); free(g->prod[i].lead);
  }
  for (int i = 0; i < 5; i++) free(g->lead[i]);
  free(g->tail);
  free(g->prod);
  free_names(g->feat, g->nfeat);
  free_names(g->bound, g->nbound);
  free_names(g->role, g->nrole);
  free(g->defcond);
  free(g->init);
  free(g->pslot);
  free(g);
}

int rvg_syn_find(const rvg_grammar *g, const char *name)
{
  if (g->pslot && g->pcount == g->nprod) {
    unsigned mask = (unsigned)g->pslots - 1, k = name_hash(name) & mask;
    for (; g->pslot[k]; k = (k + 1) & mask)
      if (strcmp(g->prod[g->pslot[k] - 1].name, name) == 0) return g->pslot[k] - 1;
    return -1;
  }
  for (int i = 0; i < g->nprod; i++)
    if (strcmp(g->prod[i].name, name) == 0) return i;
  return -1;
}

int rvg_syn_feature(const rvg_grammar *g, const char *name)
{
  return find_name(g->feat, g->nfeat, name);
}

/* Write a vector as items; for a cond, only where it differs from base. */
static void write_vec(FILE *f, const rvg_grammar *g, const rvg_word *v,
                      const rvg_word *base)
{
  for (int i = 0; i < g->nfeat; i++) {
    char c = rvg_vec_get(v, g->nw, i);
    char b = base ? rvg_vec_get(base, g->nw, i) : '?';
    if (c != b) fprintf(f, " %c%s", c, g->feat[i]);
  }
}

static void print_rvg_syn_write(FILE *f, const void *ctx)
{
  rvg_syn_print((const rvg_grammar *)ctx, f);
}

int rvg_syn_write(const rvg_grammar *g, const char *path, char *err, size_t errsize)
{
  return rvg_file_replace(path, print_rvg_syn_write, g, err, errsize);
}

void rvg_syn_print(const rvg_grammar *g, FILE *f)
{
  rvg_scan_put_lead(f, g->lead[0]);
  fprintf(f, "ordering_features");
  for (int i = 0; i < g->nfeat; i++) fprintf(f, " %s", g->feat[i]);
  fprintf(f, "\n");
  if (g->has_defcond) { rvg_scan_put_lead(f, g->lead[1]); fprintf(f, "defaultcond"); write_vec(f, g, g->defcond, NULL); fprintf(f, "\n"); }
  if (g->nbound) {
    rvg_scan_put_lead(f, g->lead[2]);
    fprintf(f, "boundaries");
    for (int i = 0; i < g->nbound; i++) fprintf(f, " %s", g->bound[i]);
    fprintf(f, "\n");
  }
  rvg_scan_put_lead(f, g->lead[3]);
  fprintf(f, "productions\n");
  for (int i = 0; i < g->nprod; i++) {
    const rvg_prod *p = &g->prod[i];
    rvg_scan_put_lead(f, p->lead);
    fprintf(f, "p %s cond", p->name);
    write_vec(f, g, p->cond, g->defcond);
    fprintf(f, " change");
    write_vec(f, g, p->change, NULL);
    if (p->nact) {
      fprintf(f, " action");
      for (int k = 0; k < p->nact; k++) {
        const rvg_action *a = &p->act[k];
        switch (a->kind) {
          case RVG_ACT_LEX: fprintf(f, " lex"); break;
          case RVG_ACT_STOREREL: fprintf(f, " storeRel"); break;
          case RVG_ACT_RESTOREREL: fprintf(f, " restoreRel"); break;
          case RVG_ACT_SAVE: fprintf(f, " save %s", g->bound[a->arg]); break;
          case RVG_ACT_OPEN: fprintf(f, " open %s", g->role[a->arg]); break;
        }
      }
    }
    fprintf(f, "\n");
  }
  rvg_scan_put_lead(f, g->lead[4]);
  fprintf(f, "initfinal %s\n", g->prod[g->initfinal].name);
  rvg_scan_put_lead(f, g->tail);
}
