/*
** pragma.c -- Pragma: Denote and Interpret, from CPSR to planner goals.
**
** The thesis's Pragma subsystem (4.1.2) takes the registers of a
** successful parse.  This file first reads the CPSR, the chain of frames
** the grammar opened (act, np, pp, loc, num, q, rel ...), into a small
** semantic form per clause: the task verb, its noun phrases, their
** prepositions and coordinates, or the question asked.  Denote then
** resolves each noun phrase against a snapshot of the planner's world:
** names, descriptions built from the lexicon's attributes ("the big red
** block", "the block on part3", "the green one") and "it", the last object
** mentioned.  No referent: say so, or for a name ask whether to create it
** (as 4.1.2 says); several for a definite phrase: ask which, listing them.
** Interpret finally builds the Table 3-1 goal (putOn(part1,part2)) or the
** answer to a question.  Everything here is a pure function of the parse,
** the world snapshot and the discourse state, which the unit tests use.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "pragma.h"

/* ------------------------------------------------------------- clauses */

int rvg_pragma_clauses(const rvg_parser *p, const rvg_sentence *s,
                       rvg_clause *out, int max)
{
  const rvg_event **st;
  int n = rvg_parse_steps(p->path, &st);
  if (n < 0 || max <= 0) return 0;
  int nc = 0;
  rvg_clause *c = &out[0];
  memset(c, 0, sizeof *c);
  rvg_frame *f = NULL;
  for (int i = 0; i < n; i++) {
    const rvg_event *e = st[i];
    if (e->kind == RVG_EV_OPEN) {
      const char *role = p->g->role[e->prod];
      if (strcmp(role, "and") == 0) {     /* a new clause */
        if (c->n > 0 && nc + 1 < max) { c = &out[++nc]; memset(c, 0, sizeof *c); }
        f = NULL;
        continue;
      }
      if (c->n < RVG_CLAUSE_FRAMES) {
        f = &c->f[c->n++];
        f->role = role;
        f->n = 0;
      }
      continue;
    }
    if (e->kind != RVG_EV_FIRE || e->word < 0) continue;
    if (e->prod == p->g->initfinal) continue;   /* the sentence's end */
    if (!f) {                             /* words before any frame */
      if (c->n >= RVG_CLAUSE_FRAMES) continue;
      f = &c->f[c->n++];
      f->role = "none";
      f->n = 0;
    }
    if (f->n < RVG_FRAME_WORDS) {
      rvg_wref *w = &f->w[f->n++];
      w->tok = s->word[e->word];
      w->stem = s->lk[e->word].stem;
      w->suffix = s->lk[e->word].suffix;
      w->e = &p->x->e[e->entry];
      w->prod = p->g->prod[e->prod].name;
    }
  }
  free(st);
  return c->n > 0 ? nc + 1 : nc;
}

/* ------------------------------------------------------ semantic forms */

#define MAXNP 16
#define MAXPP 8

typedef struct np {
  char det[8];                       /* the, a or "" */
  char colour[16], size[16], shape[16]; /* wanted attributes */
  char kind[16];                     /* part, arm, gripper, table ... */
  char name[32];                     /* a name: part1 */
  char called[32];                   /* "called part4" */
  int pron;                          /* 1 it, 2 me, 3 anything */
  int plural;                        /* parts, cubes */
  int many;                          /* how many */
  char relprep[8];                   /* modifier: on/under + relnp */
  int relnp;                         /* its noun phrase, or -1 */
  int hasrelloc;                     /* modifier: at relloc */
  double relloc[3];                  /* ... */
  char relcolour[16], relsize[16];   /* "that is red" */
  int conj;                          /* next noun phrase of "A and B" */
  char text[128];                    /* the words, for messages */
} np;

typedef struct pp {
  char prep[8];                      /* on, at, to, with ... */
  int np;                            /* its object, or -1 */
  int hasloc;                        /* it has a coordinate */
  double loc[3];                     /* ... */
  int hasnum;                        /* it has a number */
  double num;                        /* ... */
} pp;

typedef struct form {
  int question;                      /* a question, not a command */
  char task[16];                     /* the verb's task attribute */
  char verb[32];                     /* the verb as typed */
  char prt[8];                       /* particle: up, down */
  int neg;                           /* do not / don't */
  np n[MAXNP]; int nn;               /* noun phrases */
  pp p[MAXPP]; int np_;              /* prepositional phrases */
  int obj;                           /* first object of the verb, -1 */
  int hasloc; double loc[3];         /* coordinate right after the verb */
  int hasnum; double num;            /* number right after the verb/object */
  char q[8];                         /* what, where, which, how, is */
  int qnp;                           /* noun phrase of the question word */
  int subj;                          /* the question's subject */
  char ving[16];                     /* "holding" */
  int vobj;                          /* object of the -ing verb */
  char predcolour[16], predsize[16], predshape[16]; /* "is part1 red" */
  int predthere;                     /* "are there" */
  int exist;                         /* "is there a ...", "are there ..." */
  int predpp;                        /* "is part2 on part1", "what is on" */
  char err[160];                     /* a form that makes no sense */
} form;

static const char *attr(const rvg_wref *w, const char *k)
{
  const char *v = rvg_lex_attr(w->e, k);
  return v ? v : "";
}

static void cat_text(char *dst, size_t size, const char *w)
{
  size_t n = strlen(dst);
  if (n + strlen(w) + 2 >= size) return;
  if (n) dst[n++] = ' ';
  strcpy(dst + n, w);
}

static int parse_loc(const char *tok, double v[3])
{
  return sscanf(tok, "[%lf,%lf,%lf]", &v[0], &v[1], &v[2]) == 3;
}

static int new_np(form *F, const rvg_frame *fr)
{
  if (F->nn >= MAXNP) return -1;
  np *x = &F->n[F->nn];
  memset(x, 0, sizeof *x);
  x->relnp = -1;
  x->conj = -1;
  int called = 0;
  for (int i = 0; fr && i < fr->n; i++) {
    const rvg_wref *w = &fr->w[i];
    const char *prod = w->prod;
    if (strcmp(prod, "CALLED") == 0) { called = 1; continue; }
    if (strcmp(prod, "NAME") == 0) {
      snprintf(called ? x->called : x->name, 32, "%s", w->stem);
      if (!called) cat_text(x->text, sizeof x->text, w->stem);
      continue;
    }
    if (!strcmp(prod, "DET") || !strcmp(prod, "ADJ") || !strcmp(prod, "NOUN") || !strcmp(prod, "PRON"))
      cat_text(x->text, sizeof x->text, w->tok);
    if (strcmp(prod, "PRON") == 0) {
      const char *pr = attr(w, "pron");
      x->pron = !strcmp(pr, "me") ? 2 : !strcmp(pr, "any") ? 3 : 1;
    } else if (strcmp(prod, "DET") == 0) {
      snprintf(x->det, sizeof x->det, "%s", attr(w, "det"));
    } else {
      if (*attr(w, "colour")) snprintf(x->colour, sizeof x->colour, "%s", attr(w, "colour"));
      if (*attr(w, "size")) snprintf(x->size, sizeof x->size, "%s", attr(w, "size"));
      if (*attr(w, "shape")) snprintf(x->shape, sizeof x->shape, "%s", attr(w, "shape"));
      if (*attr(w, "kind")) snprintf(x->kind, sizeof x->kind, "%s", attr(w, "kind"));
      if (!strcmp(attr(w, "q"), "many")) x->many = 1;
      if (strcmp(prod, "NOUN") == 0 && !strcmp(w->suffix, "s")) x->plural = 1;
    }
  }
  return F->nn++;
}

/* Read a clause's frames into a form. */
static void read_form(const rvg_clause *c, form *F)
{
  memset(F, 0, sizeof *F);
  F->obj = F->qnp = F->subj = F->vobj = F->predpp = -1;
  int pending = -1, last = -1, conj = 0, inrel = -1, relpending = 0;
  for (int i = 0; i < c->n; i++)          /* particles land in any frame */
    for (int k = 0; k < c->f[i].n; k++)
      if (!strcmp(c->f[i].w[k].prod, "PRT"))
        snprintf(F->prt, sizeof F->prt, "%s", attr(&c->f[i].w[k], "prt"));
  for (int i = 0; i < c->n; i++) {
    const rvg_frame *fr = &c->f[i];
    const char *r = fr->role;
    if (!strcmp(r, "neg")) F->neg = 1;
    else if (!strcmp(r, "there")) F->exist = 1;
    else if (!strcmp(r, "act")) {
      if (F->question) {
        if (fr->n) snprintf(F->ving, sizeof F->ving, "%s", fr->w[0].stem);
        continue;
      }
      for (int k = 0; k < fr->n; k++) {
        const rvg_wref *w = &fr->w[k];
        if (!strcmp(w->prod, "VERB") && !F->task[0]) {
          snprintf(F->task, sizeof F->task, "%s", attr(w, "task"));
          snprintf(F->verb, sizeof F->verb, "%s", w->tok);
        } else if (*attr(w, "prt")) snprintf(F->prt, sizeof F->prt, "%s", attr(w, "prt"));
      }
    } else if (!strcmp(r, "q")) {
      F->question = 1;
      if (fr->n) snprintf(F->q, sizeof F->q, "%s", attr(&fr->w[0], "q"));
      int hasnoun = 0;
      for (int k = 0; k < fr->n; k++) if (!strcmp(fr->w[k].prod, "NOUN")) hasnoun = 1;
      if (hasnoun) {
        rvg_frame sub = *fr;             /* the words after the question word */
        sub.n = 0;
        for (int k = 1; k < fr->n; k++)
          if (strcmp(fr->w[k].prod, "COP") && strcmp(fr->w[k].prod, "ATTACH_Q")) sub.w[sub.n++] = fr->w[k];
        F->qnp = new_np(F, &sub);
        last = F->qnp;
      }
    } else if (!strcmp(r, "np")) {
      int k = new_np(F, fr);
      if (k < 0) continue;
      if (inrel >= 0 && relpending) { F->n[inrel].relnp = k; relpending = 0; }
      else if (pending >= 0) { F->p[pending].np = k; pending = -1; }
      else if (conj && last >= 0) { F->n[last].conj = k; }
      else if (F->question) {
        if (F->ving[0]) F->vobj = k;
        else if (F->subj < 0) F->subj = k;
        else F->vobj = k;
      } else if (F->obj < 0) F->obj = k;
      else { int j = F->obj; while (F->n[j].conj >= 0) j = F->n[j].conj; F->n[j].conj = k; }
      conj = 0;
      last = k;
    } else if (!strcmp(r, "conj")) conj = 1;
    else if (!strcmp(r, "pp")) {
      const char *prep = fr->n ? attr(&fr->w[0], "prep") : "";
      if (inrel >= 0) {
        snprintf(F->n[inrel].relprep, sizeof F->n[inrel].relprep, "%s", prep);
        relpending = 1;
        continue;
      }
      if (F->np_ >= MAXPP) continue;
      pp *x = &F->p[F->np_];
      memset(x, 0, sizeof *x);
      x->np = -1;
      snprintf(x->prep, sizeof x->prep, "%s", prep);
      pending = F->np_++;
      if (F->question && F->predpp < 0) F->predpp = pending;
    } else if (!strcmp(r, "loc") || !strcmp(r, "num")) {
      double v[3] = { 0, 0, 0 }, num = 0;
      int isloc = !strcmp(r, "loc");
      if (!fr->n) continue;
      if (isloc) parse_loc(fr->w[0].tok, v);
      else num = *attr(&fr->w[0], "value") ? atof(attr(&fr->w[0], "value")) : atof(fr->w[0].tok);
      if (inrel >= 0 && relpending) {
        if (isloc) { F->n[inrel].hasrelloc = 1; memcpy(F->n[inrel].relloc, v, sizeof v); }
        relpending = 0;
      } else if (pending >= 0) {
        pp *x = &F->p[pending];
        if (isloc) { x->hasloc = 1; memcpy(x->loc, v, sizeof v); }
        else { x->hasnum = 1; x->num = num; }
        pending = -1;
      } else if (isloc) { F->hasloc = 1; memcpy(F->loc, v, sizeof v); }
      else { F->hasnum = 1; F->num = num; }
    } else if (!strcmp(r, "rel")) { inrel = last; relpending = 0; }
    else if (!strcmp(r, "endrel")) inrel = -1;
    else if (!strcmp(r, "pred")) {
      for (int k = 0; k < fr->n; k++) {
        const rvg_wref *w = &fr->w[k];
        if (inrel >= 0) {
          if (*attr(w, "colour")) snprintf(F->n[inrel].relcolour, 16, "%s", attr(w, "colour"));
          if (*attr(w, "size")) snprintf(F->n[inrel].relsize, 16, "%s", attr(w, "size"));
        } else {
          if (*attr(w, "colour")) snprintf(F->predcolour, 16, "%s", attr(w, "colour"));
          if (*attr(w, "size")) snprintf(F->predsize, 16, "%s", attr(w, "size"));
          if (*attr(w, "shape")) snprintf(F->predshape, 16, "%s", attr(w, "shape"));
          if (!strcmp(attr(w, "kind"), "there")) F->predthere = 1;
        }
      }
    }
  }
}

/* ------------------------------------------------------------- Denote */

enum { D_OBJ, D_NONE, D_MANY, D_SPECIAL, D_SET };

typedef struct ref {
  int kind;                          /* D_* */
  int idx[RVG_WORLD_MAXOBJ];         /* objects (D_OBJ: one; D_SET, D_MANY) */
  int n;                             /* how many */
  char special[16];                  /* arm, gripper, table, world ... */
} ref;

static int is_thing_kind(const char *k)
{
  return !k[0] || !strcmp(k, "part");
}

static int matches(const form *F, const np *x, const rvg_world *w, int oi, int depth);

/* Objects a noun phrase can denote (ignoring determiners). */
static int candidates(const form *F, const np *x, const rvg_world *w, int *out, int depth)
{
  int n = 0;
  for (int i = 0; i < w->n; i++)
    if (matches(F, x, w, i, depth)) out[n++] = i;
  return n;
}

static int matches(const form *F, const np *x, const rvg_world *w, int oi, int depth)
{
  const rvg_object *o = &w->obj[oi];
  if (x->name[0]) return strcmp(o->name, x->name) == 0;
  if (!is_thing_kind(x->kind)) return 0;
  const char *v;
  if (x->colour[0] && (!(v = rvg_world_attr(o, "colour")) || strcmp(v, x->colour))) return 0;
  if (x->size[0] && (!(v = rvg_world_attr(o, "size")) || strcmp(v, x->size))) return 0;
  if (x->shape[0] && (!(v = rvg_world_attr(o, "shape")) || strcmp(v, x->shape))) return 0;
  if (x->relcolour[0] && (!(v = rvg_world_attr(o, "colour")) || strcmp(v, x->relcolour))) return 0;
  if (x->relsize[0] && (!(v = rvg_world_attr(o, "size")) || strcmp(v, x->relsize))) return 0;
  if (x->hasrelloc && !rvg_world_at(o, x->relloc)) return 0;
  if (x->relprep[0] && x->relnp >= 0 && depth < 4) {
    const np *r = &F->n[x->relnp];
    int under = !strcmp(x->relprep, "under");
    if (!strcmp(r->kind, "table")) return under ? 0 : rvg_world_on_table(o);
    int c[RVG_WORLD_MAXOBJ], nc = candidates(F, r, w, c, depth + 1), ok = 0;
    for (int k = 0; k < nc && !ok; k++) {
      const rvg_object *b = &w->obj[c[k]];
      if (!strcmp(x->relprep, "on")) ok = rvg_world_on(o, b);
      else if (under) ok = rvg_world_on(b, o);
      else ok = rvg_world_on(o, b) || rvg_world_at(o, b->pos);
    }
    if (!ok) return 0;
  }
  return 1;
}

static void list_names(const rvg_world *w, const int *idx, int n, const char *last, char *buf, size_t size)
{
  buf[0] = '\0';
  for (int i = 0; i < n; i++) {
    size_t k = strlen(buf);
    snprintf(buf + k, size - k, "%s%s", i == 0 ? "" : i == n - 1 ? last : ", ", w->obj[idx[i]].name);
  }
}

/* Resolve noun phrase k; 0 on success, else out is filled (ask/error). */
static int denote(rvg_pragma *d, const form *F, int k, const rvg_world *w, ref *r, rvg_interp *out)
{
  const np *x = &F->n[k];
  memset(r, 0, sizeof *r);
  if (x->pron == 1) {
    const rvg_object *o = d->it[0] ? rvg_world_find(w, d->it) : NULL;
    if (!o) {
      out->kind = RVG_P_ERROR;
      snprintf(out->text, sizeof out->text, "I don't know what \"it\" refers to.");
      return -1;
    }
    r->kind = D_OBJ; r->idx[0] = (int)(o - w->obj); r->n = 1;
    return 0;
  }
  if (x->pron) { r->kind = D_SPECIAL; snprintf(r->special, sizeof r->special, "%s", x->pron == 2 ? "me" : "any"); return 0; }
  if (!is_thing_kind(x->kind)) {
    r->kind = D_SPECIAL;
    snprintf(r->special, sizeof r->special, "%s", x->kind);
    return 0;
  }
  r->n = candidates(F, x, w, r->idx, 0);
  if (x->name[0] && r->n == 0) {
    out->kind = RVG_P_ASK_CREATE;
    snprintf(out->choice[0], sizeof out->choice[0], "%s", x->name);
    out->nchoice = 1;
    snprintf(out->text, sizeof out->text, "There is no %s in the world. Shall I create it?", x->name);
    return -1;
  }
  if (r->n == 0) {
    out->kind = RVG_P_ERROR;
    const char *t = x->text;
    char mod[200] = "";
    if (!strncmp(t, "the ", 4)) t += 4;
    else if (!strncmp(t, "a ", 2)) t += 2;
    if (x->relprep[0] && x->relnp >= 0)
      snprintf(mod, sizeof mod, " %s %s", x->relprep, F->n[x->relnp].text);
    else if (x->relcolour[0] || x->relsize[0])
      snprintf(mod, sizeof mod, " that is %s", x->relcolour[0] ? x->relcolour : x->relsize);
    snprintf(out->text, sizeof out->text, "I don't see any %s%s.", t, mod);
    return -1;
  }
  if (x->plural || x->many) { r->kind = D_SET; return 0; }
  if (r->n == 1 || !strcmp(x->det, "a")) { r->kind = D_OBJ; r->n = 1; return 0; }
  for (int i = 0; i < r->n; i++)          /* the user already said which */
    if (d->chosen[0] && !strcmp(w->obj[r->idx[i]].name, d->chosen)) {
      r->kind = D_OBJ; r->idx[0] = r->idx[i]; r->n = 1;
      return 0;
    }
  char names[512];
  list_names(w, r->idx, r->n, " or ", names, sizeof names);
  out->kind = RVG_P_ASK_WHICH;
  for (int i = 0; i < r->n && i < 16; i++)
    snprintf(out->choice[out->nchoice++], sizeof out->choice[0], "%s", w->obj[r->idx[i]].name);
  const char *t = x->text;
  if (!strncmp(t, "the ", 4)) t += 4;
  snprintf(out->text, sizeof out->text, "Which %s do you mean: %s?", t, names);
  return -1;
}

/* Denote a phrase that must be one object; name in name. */
static int one_object(rvg_pragma *d, const form *F, int k, const rvg_world *w, char *name, rvg_interp *out)
{
  ref r;
  if (k < 0) { out->kind = RVG_P_ERROR; snprintf(out->text, sizeof out->text, "Which object?"); return -1; }
  if (denote(d, F, k, w, &r, out) < 0) return -1;
  if (r.kind == D_SPECIAL) {
    out->kind = RVG_P_ERROR;
    snprintf(out->text, sizeof out->text, "I can only do that with a part, not the %s.", r.special);
    return -1;
  }
  if (r.kind == D_SET && r.n > 1) {
    out->kind = RVG_P_ERROR;
    snprintf(out->text, sizeof out->text, "I can only do that with one part at a time.");
    return -1;
  }
  snprintf(name, 32, "%s", w->obj[r.idx[0]].name);
  return 0;
}

/* ---------------------------------------------------------- Interpret */

static void fmt_num(double v, char *buf, size_t size)
{
  if (fabs(v - round(v)) < 1e-9) snprintf(buf, size, "%.0f", v == 0 ? 0.0 : v);
  else snprintf(buf, size, "%g", v);
}

static void goal(rvg_interp *out, const char *fmt, const char *a, const char *b, const char *c, const char *e)
{
  if (out->ngoal >= RVG_MAXGOALS) return;
  snprintf(out->goal[out->ngoal++], sizeof out->goal[0], fmt, a, b, c, e);
  out->kind = RVG_P_GOALS;
}

static int error(rvg_interp *out, const char *msg)
{
  out->kind = RVG_P_ERROR;
  snprintf(out->text, sizeof out->text, "%s", msg);
  return -1;
}

/* The location a PP names: a coordinate, or an object's position. */
static int pp_loc(rvg_pragma *d, const form *F, const pp *x, const rvg_world *w, double loc[3], rvg_interp *out)
{
  if (x->hasloc) { memcpy(loc, x->loc, sizeof x->loc); return 0; }
  if (x->np >= 0) {
    char name[32];
    if (one_object(d, F, x->np, w, name, out) < 0) return -1;
    memcpy(loc, rvg_world_find(w, name)->pos, sizeof(double) * 3);
    return 0;
  }
  return error(out, "Where?");
}

static int find_pp(const form *F, const char *preps, int from)
{
  for (int i = from; i < F->np_; i++) {
    char pat[16];
    snprintf(pat, sizeof pat, ",%s,", F->p[i].prep);
    char set[64];
    snprintf(set, sizeof set, ",%s,", preps);
    if (strstr(set, pat)) return i;
  }
  return -1;
}

static int obj_kind(const form *F, int k, const char *kind)
{
  return k >= 0 && !strcmp(F->n[k].kind, kind);
}

/* Treat every PP but the last as a modifier of the noun phrase before it
** ("put the block on part3 on part1"). */
static void attach_modifiers(form *F, int keep)
{
  int owner = F->obj;
  for (int i = 0; i < F->np_ - keep; i++) {
    pp *x = &F->p[i];
    if (owner >= 0 && !F->n[owner].relprep[0] && (x->np >= 0 || x->hasloc)) {
      memcpy(F->n[owner].relprep, x->prep, sizeof x->prep);
      F->n[owner].relnp = x->np;
      if (x->hasloc) { F->n[owner].hasrelloc = 1; memcpy(F->n[owner].relloc, x->loc, sizeof x->loc); }
    }
    owner = x->np;
  }
  if (F->np_ > keep) {
    memmove(F->p, F->p + F->np_ - keep, sizeof(pp) * (size_t)keep);
    F->np_ = keep;
  }
}

static void insert_dims(const char *shape, const char *size, double dim[3])
{
  double s = !strcmp(size, "small") ? 1 : !strcmp(size, "large") ? 2 : 1.5;
  if (!strcmp(shape, "block")) { dim[0] = 2 * s; dim[1] = s; dim[2] = s; }
  else { dim[0] = dim[1] = dim[2] = s; }
}

/* "the top of X" is "on X": fold "to/on the top" + "of X" into "on X". */
static void fold_top_of(form *F)
{
  for (int i = 0; i + 1 < F->np_; i++) {
    pp *x = &F->p[i], *y = &F->p[i + 1];
    if (x->np >= 0 && !strcmp(F->n[x->np].kind, "top") && !strcmp(y->prep, "of") && y->np >= 0) {
      strcpy(x->prep, "on");
      x->np = y->np;
      memmove(F->p + i + 1, F->p + i + 2, sizeof(pp) * (size_t)(F->np_ - i - 2));
      F->np_--;
    }
  }
}

static void interpret_command(rvg_pragma *d, form *F, const rvg_world *w, rvg_interp *out)
{
  char a[32], b[32], c[32], l[64], n[32];
  double loc[3];
  const char *t = F->task;
  int obj = F->obj;
  out->kind = RVG_P_ERROR;
  fold_top_of(F);
  if (!strcmp(t, "quit")) { out->kind = RVG_P_QUIT; snprintf(out->text, sizeof out->text, "Goodbye."); return; }
  if (!strcmp(t, "help")) { goal(out, "help", 0, 0, 0, 0); return; }
  if (!strcmp(t, "initialize")) { goal(out, "initialize", 0, 0, 0, 0); return; }
  if (!strcmp(t, "show")) {
    if (obj < 0 || obj_kind(F, obj, "world") || obj_kind(F, obj, "moves") ||
        (F->n[obj].plural && is_thing_kind(F->n[obj].kind))) { goal(out, "world", 0, 0, 0, 0); return; }
    if (one_object(d, F, obj, w, a, out) < 0) return;
    const rvg_object *o = rvg_world_find(w, a);
    char pos[64];
    rvg_world_fmt_pos(o->pos, pos, sizeof pos);
    out->kind = RVG_P_ANSWER;
    snprintf(out->text, sizeof out->text, "%s is at %s.", a, pos);
    snprintf(out->focus, sizeof out->focus, "%s", a);
    return;
  }
  if (!strcmp(t, "save") || !strcmp(t, "trace")) {
    goal(out, !strcmp(t, "save") ? "saveMoves(%s)" : "traceMoves(%s)", F->neg ? "no" : "yes", 0, 0, 0);
    return;
  }
  if (!strcmp(t, "connect") || !strcmp(t, "disconnect")) {
    int on = !strcmp(t, "connect") && !F->neg;
    if (on && d->port) {
      char q[200];
      snprintf(q, sizeof q, "robotPort('%s')", d->port);
      goal(out, "%s", q, 0, 0, 0);
    }
    goal(out, "connected(%s)", on ? "yes" : "no", 0, 0, 0);
    return;
  }
  if (F->neg) { error(out, "I can only be told not to save or trace the moves."); return; }
  if (!strcmp(t, "depart") || (!strcmp(F->prt, "up") && (obj < 0 || obj_kind(F, obj, "arm") || obj_kind(F, obj, "gripper"))
                               && F->np_ == 0 && !strcmp(t, "move"))) {
    goal(out, "depart", 0, 0, 0, 0);
    return;
  }
  if (!strcmp(t, "set") && obj_kind(F, obj, "speed")) {
    double v = F->hasnum ? F->num : -1;
    int k = find_pp(F, "to,at", 0);
    if (k >= 0 && F->p[k].hasnum) v = F->p[k].num;
    if (v < 0 || v > 15 || v != floor(v)) { error(out, "The speed must be a whole number from 0 to 15."); return; }
    fmt_num(v, n, sizeof n);
    goal(out, "speed(%s)", n, 0, 0, 0);
    return;
  }
  if (!strcmp(t, "rotate")) {
    double v;
    int k = find_pp(F, "by,to", 0);
    if (F->hasnum) v = F->num;
    else if (k >= 0 && F->p[k].hasnum) v = F->p[k].num;
    else { error(out, "Rotate the gripper by how many degrees?"); return; }
    fmt_num(v, n, sizeof n);
    goal(out, "rotateGripper(%s)", n, 0, 0, 0);
    return;
  }
  if (!strcmp(t, "open") || !strcmp(t, "release")) {
    if (!strcmp(t, "open") && obj >= 0 && !obj_kind(F, obj, "gripper")) { error(out, "I can only open the gripper."); return; }
    goal(out, "unGrip", 0, 0, 0, 0);
    return;
  }
  if (!strcmp(t, "close") || (!strcmp(t, "grip") && (obj < 0 || obj_kind(F, obj, "gripper")))) {
    if (obj >= 0 && !obj_kind(F, obj, "gripper")) { error(out, "I can only close the gripper."); return; }
    goal(out, "grip", 0, 0, 0, 0);
    return;
  }
  if (!strcmp(t, "grip")) t = "fetch";
  if (!strcmp(t, "approach") || (!strcmp(t, "move") && (obj < 0 || obj_kind(F, obj, "arm") || obj_kind(F, obj, "gripper")))) {
    int direct = !strcmp(t, "move");
    int k = find_pp(F, "to,at,on,above", 0);
    if (F->hasloc) memcpy(loc, F->loc, sizeof loc);
    else if (k >= 0) { if (pp_loc(d, F, &F->p[k], w, loc, out) < 0) return; }
    else if (!direct && obj >= 0 && is_thing_kind(F->n[obj].kind)) {
      if (one_object(d, F, obj, w, a, out) < 0) return;
      memcpy(loc, rvg_world_find(w, a)->pos, sizeof loc);
    } else { error(out, "Where to?"); return; }
    rvg_world_fmt_pos(loc, l, sizeof l);
    goal(out, direct ? "moveArm(%s)" : "approach(%s)", l, 0, 0, 0);
    return;
  }
  if (!strcmp(t, "remove")) {
    if (one_object(d, F, obj, w, a, out) < 0) return;
    goal(out, "remove(%s)", a, 0, 0, 0);
    snprintf(out->focus, sizeof out->focus, "%s", "");
    return;
  }
  if (!strcmp(t, "insert")) {
    if (obj < 0) { error(out, "Insert what?"); return; }
    np *x = &F->n[obj];
    const char *name = x->called[0] ? x->called : x->name;
    char gen[32];
    if (!name[0]) {
      for (int i = 1; i < 1000; i++) {
        snprintf(gen, sizeof gen, "part%d", i);
        if (!rvg_world_find(w, gen)) break;
      }
      name = gen;
    }
    if (rvg_world_find(w, name)) {
      snprintf(out->text, sizeof out->text, "There is already an object called %s.", name);
      out->kind = RVG_P_ERROR;
      return;
    }
    int k = find_pp(F, "at,to,on", 0);
    if (F->hasloc) memcpy(loc, F->loc, sizeof loc);
    else if (k >= 0 && F->p[k].hasloc) memcpy(loc, F->p[k].loc, sizeof loc);
    else { snprintf(out->text, sizeof out->text, "Where shall I put %s? Say, for example, \"at 3 3 0\".", name); return; }
    double dim[3];
    insert_dims(x->shape, x->size, dim);
    char ds[64], n0[16], n1[16], n2[16];
    fmt_num(dim[0], n0, sizeof n0); fmt_num(dim[1], n1, sizeof n1); fmt_num(dim[2], n2, sizeof n2);
    snprintf(ds, sizeof ds, "[%s,%s,%s]", n0, n1, n2);
    rvg_world_fmt_pos(loc, l, sizeof l);
    goal(out, "insert(%s,%s,%s)", name, l, ds, 0);
    if (x->colour[0]) goal(out, "set_attr(%s,colour,%s)", name, x->colour, 0, 0);
    goal(out, "set_attr(%s,shape,%s)", name, x->shape[0] ? x->shape : "cube", 0, 0);
    goal(out, "set_attr(%s,size,%s)", name, x->size[0] ? x->size : "medium", 0, 0);
    snprintf(out->focus, sizeof out->focus, "%s", name);
    return;
  }
  if (!strcmp(t, "stack")) {
    int list[3], nl = 0;
    for (int k = obj; k >= 0 && nl < 3; k = F->n[k].conj) list[nl++] = k;
    int at = find_pp(F, "at,to", 0);
    for (int i = 0; i < F->np_ && nl < 3; i++)
      if (!strcmp(F->p[i].prep, "on") && F->p[i].np >= 0) list[nl++] = F->p[i].np;
    if (nl != 3) { error(out, "To stack I need three parts: stack A on B on C."); return; }
    if (one_object(d, F, list[0], w, a, out) < 0 || one_object(d, F, list[1], w, b, out) < 0 ||
        one_object(d, F, list[2], w, c, out) < 0) return;
    if (at >= 0) { if (pp_loc(d, F, &F->p[at], w, loc, out) < 0) return; }
    else if (F->hasloc) memcpy(loc, F->loc, sizeof loc);
    else memcpy(loc, rvg_world_find(w, c)->pos, sizeof loc);
    rvg_world_fmt_pos(loc, l, sizeof l);
    goal(out, "stack(%s,%s,%s,%s)", a, b, c, l);
    snprintf(out->focus, sizeof out->focus, "%s", a);
    return;
  }
  if (!strcmp(t, "assemble") || !strcmp(t, "mate") || !strcmp(t, "fasten")) {
    int list[2], nl = 0;
    for (int k = obj; k >= 0 && nl < 2; k = F->n[k].conj) list[nl++] = k;
    int with = find_pp(F, "with,to,on,onto", 0);
    if (nl < 2 && with >= 0 && F->p[with].np >= 0) list[nl++] = F->p[with].np;
    if (nl != 2) { error(out, "I need two parts for that."); return; }
    if (one_object(d, F, list[0], w, a, out) < 0 || one_object(d, F, list[1], w, b, out) < 0) return;
    if (!strcmp(t, "assemble")) {
      int at = find_pp(F, "at,in", 0);
      if (at >= 0) { if (pp_loc(d, F, &F->p[at], w, loc, out) < 0) return; }
      else if (F->hasloc) memcpy(loc, F->loc, sizeof loc);
      else { error(out, "Where shall I assemble them? Say, for example, \"at 8 0 0\"."); return; }
      rvg_world_fmt_pos(loc, l, sizeof l);
      goal(out, "assemble(%s,%s,%s)", a, b, l, 0);
    } else goal(out, !strcmp(t, "mate") ? "mate(%s,%s)" : "fasten(%s,%s)", a, b, 0, 0);
    snprintf(out->focus, sizeof out->focus, "%s", a);
    return;
  }
  if (!strcmp(t, "put") || !strcmp(t, "move") || !strcmp(t, "fetch") || !strcmp(t, "set")) {
    int fetch = !strcmp(t, "fetch");
    /* the destination is the last PP with a place; earlier ones modify */
    int dest = -1;
    for (int i = F->np_ - 1; i >= 0 && dest < 0; i--) {
      const pp *x = &F->p[i];
      if (fetch && !strcmp(x->prep, "on") && !x->hasloc) continue;
      if (!strcmp(x->prep, "from") || !strcmp(x->prep, "of") || !strcmp(x->prep, "under")) continue;
      if (x->hasloc || x->np >= 0) dest = i;
    }
    attach_modifiers(F, dest >= 0 ? F->np_ - dest : 0);
    if (dest >= 0) dest = 0;
    if (obj < 0 && !strcmp(t, "put") && !strcmp(F->prt, "down") && !strcmp(w->holding, "nothing")) {
      error(out, "I am not holding anything."); return;
    }
    if (obj < 0) {
      if (strcmp(w->holding, "nothing") && (dest >= 0 || F->hasloc)) snprintf(a, sizeof a, "%s", w->holding);
      else { error(out, fetch ? "What shall I pick up?" : "What shall I move?"); return; }
    } else if (one_object(d, F, obj, w, a, out) < 0) return;
    snprintf(out->focus, sizeof out->focus, "%s", a);
    int held = strcmp(w->holding, a) == 0;
    if (dest < 0 && !F->hasloc) {
      if (!strcmp(F->prt, "down") && !held) {
        snprintf(out->text, sizeof out->text, "I am not holding %s.", a);
        return;
      }
      if (!strcmp(F->prt, "down")) {
        double p[3] = { w->arm[0], w->arm[1], 0 };
        rvg_world_fmt_pos(p, l, sizeof l);
        goal(out, "placeAt(%s)", l, 0, 0, 0);
        return;
      }
      if (fetch) { goal(out, "fetch(%s)", a, 0, 0, 0); return; }
      snprintf(out->text, sizeof out->text, "Where shall I put %s?", a);
      return;
    }
    const pp *x = dest >= 0 ? &F->p[dest] : NULL;
    if (x && x->np >= 0 && !x->hasloc && (!strcmp(x->prep, "on") || !strcmp(x->prep, "to") ||
                                          !strcmp(x->prep, "at") || !strcmp(x->prep, "in") || !strcmp(x->prep, "with"))) {
      if (obj_kind(F, x->np, "table")) { error(out, "Where on the table? Say, for example, \"at 2 5 0\"."); return; }
      if (one_object(d, F, x->np, w, b, out) < 0) return;
      if (!strcmp(a, b)) { snprintf(out->text, sizeof out->text, "I cannot put %s on itself.", a); return; }
      goal(out, "putOn(%s,%s)", a, b, 0, 0);
      return;
    }
    if (x) { if (pp_loc(d, F, x, w, loc, out) < 0) return; }
    else memcpy(loc, F->loc, sizeof loc);
    rvg_world_fmt_pos(loc, l, sizeof l);
    if (held) goal(out, "placeAt(%s)", l, 0, 0, 0);
    else goal(out, "fetchFromTo(%s,%s)", a, l, 0, 0);
    return;
  }
  snprintf(out->text, sizeof out->text, "I don't know how to %s.", F->verb[0] ? F->verb : "do that");
}

/* ----------------------------------------------------------- questions */

static void answer(rvg_interp *out, const char *fmt, const char *a, const char *b, const char *c)
{
  out->kind = RVG_P_ANSWER;
  snprintf(out->text, sizeof out->text, fmt, a, b, c);
}

static const char *support(const rvg_world *w, const rvg_object *o, char *buf, size_t size)
{
  if (!strcmp(w->holding, o->name)) return "in the gripper";
  if (rvg_world_on_table(o)) return "on the table";
  for (int i = 0; i < w->n; i++)
    if (rvg_world_on(o, &w->obj[i])) { snprintf(buf, size, "on %s", w->obj[i].name); return buf; }
  if (!strcmp(w->holding, o->name)) return "in the gripper";
  return "in the air";
}

static void describe(const rvg_world *w, const rvg_object *o, char *buf, size_t size)
{
  const char *sz = rvg_world_attr(o, "size"), *co = rvg_world_attr(o, "colour"), *sh = rvg_world_attr(o, "shape");
  char pos[64], sup[48];
  rvg_world_fmt_pos(o->pos, pos, sizeof pos);
  char words[96] = "";
  if (sz) cat_text(words, sizeof words, sz);
  if (co) cat_text(words, sizeof words, co);
  cat_text(words, sizeof words, sh ? sh : "part");
  const char *art = strchr("aeiou", words[0]) ? "an" : "a";
  snprintf(buf, size, "%s is %s %s at %s, %s.", o->name, art, words, pos, support(w, o, sup, sizeof sup));
}

/* Objects satisfying a question's predicate (PP, adjective or none). */
static int pred_holds(rvg_pragma *d, form *F, const rvg_world *w, int oi, rvg_interp *out, int *err)
{
  const rvg_object *o = &w->obj[oi];
  const char *v;
  if (F->predcolour[0] && (!(v = rvg_world_attr(o, "colour")) || strcmp(v, F->predcolour))) return 0;
  if (F->predsize[0] && (!(v = rvg_world_attr(o, "size")) || strcmp(v, F->predsize))) return 0;
  if (F->predshape[0] && (!(v = rvg_world_attr(o, "shape")) || strcmp(v, F->predshape))) return 0;
  if (F->predpp >= 0) {
    const pp *x = &F->p[F->predpp];
    if (x->hasloc) return rvg_world_at(o, x->loc);
    if (x->np < 0) return 0;
    if (obj_kind(F, x->np, "table")) return !strcmp(x->prep, "on") && rvg_world_on_table(o);
    if (obj_kind(F, x->np, "gripper") || obj_kind(F, x->np, "arm")) return !strcmp(w->holding, o->name);
    ref r;
    if (denote(d, F, x->np, w, &r, out) < 0) { *err = 1; return 0; }
    if (r.kind == D_SPECIAL) return 0;
    for (int k = 0; k < r.n; k++) {
      const rvg_object *b = &w->obj[r.idx[k]];
      if (!strcmp(x->prep, "on") && rvg_world_on(o, b)) return 1;
      if (!strcmp(x->prep, "under") && rvg_world_on(b, o)) return 1;
      if ((!strcmp(x->prep, "at") || !strcmp(x->prep, "in")) && rvg_world_on(o, b)) return 1;
    }
    return 0;
  }
  return 1;
}

static void interpret_question(rvg_pragma *d, form *F, const rvg_world *w, rvg_interp *out)
{
  char a[32], buf[512], pos[64];
  const char *q = F->q;
  out->kind = RVG_P_ERROR;
  int subj = F->subj;
  /* where is X */
  if (!strcmp(q, "where")) {
    if (subj < 0) { error(out, "Where is what?"); return; }
    if (obj_kind(F, subj, "arm") || obj_kind(F, subj, "gripper")) {
      rvg_world_fmt_pos(w->arm, pos, sizeof pos);
      answer(out, "The %s is at %s.", F->n[subj].kind, pos, 0);
      return;
    }
    if (one_object(d, F, subj, w, a, out) < 0) return;
    const rvg_object *o = rvg_world_find(w, a);
    rvg_world_fmt_pos(o->pos, pos, sizeof pos);
    char sup[48];
    answer(out, "%s is at %s, %s.", a, pos, support(w, o, sup, sizeof sup));
    snprintf(out->focus, sizeof out->focus, "%s", a);
    return;
  }
  /* what colour/shape/size is X */
  if (F->qnp >= 0 && (obj_kind(F, F->qnp, "colour") || obj_kind(F, F->qnp, "shape") || obj_kind(F, F->qnp, "size"))) {
    if (one_object(d, F, subj, w, a, out) < 0) return;
    const char *v = rvg_world_attr(rvg_world_find(w, a), F->n[F->qnp].kind);
    if (v) answer(out, "%s is %s.", a, v, 0);
    else answer(out, "I don't know the %s of %s.", F->n[F->qnp].kind, a, 0);
    snprintf(out->focus, sizeof out->focus, "%s", a);
    return;
  }
  /* what is the gripper holding / is the gripper holding X */
  if (F->ving[0]) {
    if (!strcmp(q, "is")) {
      if (F->vobj < 0 || (F->n[F->vobj].pron == 3)) {
        if (strcmp(w->holding, "nothing")) answer(out, "Yes, the gripper is holding %s.", w->holding, 0, 0);
        else answer(out, "No, the gripper is holding nothing.", 0, 0, 0);
        return;
      }
      if (one_object(d, F, F->vobj, w, a, out) < 0) return;
      if (!strcmp(w->holding, a)) answer(out, "Yes.", 0, 0, 0);
      else answer(out, "No, the gripper is holding %s.", w->holding, 0, 0);
      return;
    }
    answer(out, "The gripper is holding %s.", w->holding, 0, 0);
    return;
  }
  /* which X are P / how many X are P / what is P */
  if (!strcmp(q, "which") || !strcmp(q, "how") || (!strcmp(q, "what") && subj < 0)) {
    int idx[RVG_WORLD_MAXOBJ] = { 0 }, n = 0, err = 0;
    if (F->predpp >= 0 && F->p[F->predpp].np >= 0 &&
        (obj_kind(F, F->p[F->predpp].np, "gripper") || obj_kind(F, F->p[F->predpp].np, "arm"))) {
      answer(out, "The gripper is holding %s.", w->holding, 0, 0);
      return;
    }
    if (!strcmp(q, "what") && F->predpp < 0) { error(out, "What about it?"); return; }
    for (int i = 0; i < w->n; i++) {
      if (F->qnp >= 0 && !matches(F, &F->n[F->qnp], w, i, 0)) continue;
      if (pred_holds(d, F, w, i, out, &err)) idx[n++] = i;
      if (err) return;
    }
    list_names(w, idx, n, " and ", buf, sizeof buf);
    if (!strcmp(q, "how")) {
      char num[16];
      snprintf(num, sizeof num, "%d", n);
      if (n) answer(out, "%s: %s.", num, buf, 0);
      else answer(out, "None.", 0, 0, 0);
      return;
    }
    if (n == 0) { answer(out, "Nothing.", 0, 0, 0); return; }
    if (!strcmp(q, "what") && F->predpp >= 0 && n == 1) {
      const pp *x = &F->p[F->predpp];
      const char *rel = !strcmp(x->prep, "under") ? "under" : !strcmp(x->prep, "at") ? "at" : "on";
      const char *target = x->hasloc ? "" : x->np >= 0 ? F->n[x->np].text : "";
      char tl[64];
      if (x->hasloc) { rvg_world_fmt_pos(x->loc, tl, sizeof tl); target = tl; }
      char full[200];
      snprintf(full, sizeof full, "%%s is %s %s.", rel, target);
      answer(out, full, buf, 0, 0);
      snprintf(out->focus, sizeof out->focus, "%.31s", buf);
      return;
    }
    answer(out, "%s.", buf, 0, 0);
    if (n == 1) snprintf(out->focus, sizeof out->focus, "%.31s", buf);
    return;
  }
  /* what is X */
  if (!strcmp(q, "what")) {
    if (obj_kind(F, subj, "arm") || obj_kind(F, subj, "gripper")) {
      rvg_world_fmt_pos(w->arm, pos, sizeof pos);
      answer(out, "The %s is at %s, holding %s.", F->n[subj].kind, pos, w->holding);
      return;
    }
    if (one_object(d, F, subj, w, a, out) < 0) return;
    describe(w, rvg_world_find(w, a), buf, sizeof buf);
    answer(out, "%s", buf, 0, 0);
    snprintf(out->focus, sizeof out->focus, "%s", a);
    return;
  }
  /* is there a X (P) / are there X (P) */
  if (!strcmp(q, "is") && F->exist) {
    int idx[RVG_WORLD_MAXOBJ] = { 0 }, n = 0, err = 0;
    if (subj < 0) { error(out, "Is there what?"); return; }
    for (int i = 0; i < w->n; i++) {
      if (!matches(F, &F->n[subj], w, i, 0)) continue;
      if (pred_holds(d, F, w, i, out, &err)) idx[n++] = i;
      if (err) return;
    }
    if (!n) { answer(out, "No.", 0, 0, 0); return; }
    list_names(w, idx, n, " and ", buf, sizeof buf);
    answer(out, "Yes: %s.", buf, 0, 0);
    if (n == 1) snprintf(out->focus, sizeof out->focus, "%s", w->obj[idx[0]].name);
    return;
  }
  /* is X P */
  if (!strcmp(q, "is")) {
    if (subj < 0) { error(out, "Is what?"); return; }
    if (F->predthere) {
      ref r;
      if (denote(d, F, subj, w, &r, out) < 0) {
        if (out->kind == RVG_P_ERROR) answer(out, "No.", 0, 0, 0);
        return;
      }
      answer(out, "Yes.", 0, 0, 0);
      return;
    }
    if (one_object(d, F, subj, w, a, out) < 0) return;
    const rvg_object *o = rvg_world_find(w, a);
    int err = 0, yes = pred_holds(d, F, w, (int)(o - w->obj), out, &err);
    if (err) return;
    snprintf(out->focus, sizeof out->focus, "%s", a);
    if (yes) { answer(out, "Yes.", 0, 0, 0); return; }
    if (F->predcolour[0] || F->predsize[0] || F->predshape[0]) {
      const char *k = F->predcolour[0] ? "colour" : F->predsize[0] ? "size" : "shape";
      const char *v = rvg_world_attr(o, k);
      answer(out, "No, %s is %s.", a, v ? v : "something else", 0);
      return;
    }
    char sup[48];
    answer(out, "No, %s is %s.", a, support(w, o, sup, sizeof sup), 0);
    return;
  }
  error(out, "I don't understand the question.");
}

void rvg_pragma_interpret(rvg_pragma *d, const rvg_clause *c,
                          const rvg_world *w, rvg_interp *out)
{
  form *F = malloc(sizeof *F);
  memset(out, 0, sizeof *out);
  if (!F) { error(out, "out of memory"); return; }
  read_form(c, F);
  if (F->question) interpret_question(d, F, w, out);
  else if (F->task[0]) interpret_command(d, F, w, out);
  else error(out, "I don't understand.");
  free(F);
}

void rvg_pragma_done(rvg_pragma *d, const rvg_interp *out)
{
  if (out->focus[0]) snprintf(d->it, sizeof d->it, "%s", out->focus);
  d->chosen[0] = '\0';
}
