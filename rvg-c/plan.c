/*
** plan.c -- the seam to Prolog: parses in as terms, Pragma and the planner.
**
** The thesis's Pragma wrote task predicates to a file the planner read
** (4.1.3), and kept a second world model for itself.  Here Pragma is
** Prolog (prolog/pragma.pl) beside the one world model, and this file is
** the whole seam: for every input line it builds one term with the
** foreign interface -- the tokens, and the accepted path's CPSR frames
** with each word's stem, production and lexicon attributes -- and calls
** pragma:pragma_line/2, which interprets, rehearses, performs and prints.
** No goal is ever built as text: a name typed by the user is an atom
** inside a term, whatever characters it holds.  There are no fixed-size
** buffers on the way: frames, words and clauses are as many as the parse
** has.  Questions Prolog asks back are read by the shell's own reader
** (rvg_c:read_line/2, a foreign predicate), so they read the same input
** the sentences come from.  Queries run with PL_Q_NODEBUG |
** PL_Q_CATCH_EXCEPTION: an error is a message, never a debugger prompt.
**
** The web view (prolog/web.pl, rvg --web) runs sentences from a browser
** in Prolog threads of its own.  They reach the same parser through
** rvg_c:parse_line/2, which builds the same input/3 term for the same
** pragma_line/2, and every request, the shell's and the web's, holds the
** one Prolog mutex `rvg_request` while it parses and runs
** (rvg_plan_lock), so the parser and the world are never shared by two;
** the shell takes it after readline returns, never while it waits.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>
#include <SWI-Stream.h>
#include <SWI-Prolog.h>
#include "plan.h"
#include "shell.h"

static int started;                  /* PL_initialise succeeded */
static rvg_plan_reader reader;       /* the shell's line reader */
static void *reader_ctx;             /* its context */
static rvg_parser *shared;           /* the shell's parser, for parse_line/2 */
static char *plan_dir;               /* the directory planner.pl came from */
static int web_on;                   /* web:web_start/1 succeeded */

static foreign_t pl_parse_line(term_t text, term_t input);

/* ------------------------------------------------------------- helpers */

static int put_atom(term_t t, const char *s)
{
  return PL_put_chars(t, PL_ATOM | REP_UTF8, (size_t)-1, s);
}

/* Call Module:Name(Args...) once; 1 success, 0 failure, -1 exception
** (message in err when given). */
static int call_pred(const char *module, const char *name, int arity, term_t args,
                     char *err, int errsize)
{
  predicate_t pr = PL_predicate(name, arity, module);
  Sflush(Suser_output);
  fflush(stdout);
  qid_t q = PL_open_query(NULL, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, pr, args);
  if (!q) return -1;
  int rc = PL_next_solution(q) ? 1 : 0;
  term_t ex = PL_exception(q);
  if (ex) {
    char *s = NULL;
    rc = -1;
    if (err && PL_get_chars(ex, &s, CVT_WRITEQ | BUF_DISCARDABLE | REP_UTF8))
      snprintf(err, (size_t)errsize, "%s", s);
    PL_clear_exception();
  }
  PL_cut_query(q);
  Sflush(Suser_output);
  return rc;
}

/* rvg_c:read_line(+Prompt, -Line): the shell reads an answer. */
static foreign_t pl_read_line(term_t prompt, term_t line)
{
  char *p = NULL, *l = NULL;
  if (!PL_get_chars(prompt, &p, CVT_ATOM | CVT_STRING | REP_UTF8 | BUF_DISCARDABLE)) p = "";
  Sflush(Suser_output);
  if (!reader || !reader(reader_ctx, p, &l)) return PL_unify_atom_chars(line, "end_of_file");
  int ok = PL_unify_chars(line, PL_STRING | REP_UTF8, (size_t)-1, l);
  free(l);
  return ok;
}

/* rvg_c:interrupted: Ctrl-C was pressed (and is now cleared). */
static foreign_t pl_interrupted(void)
{
  return rvg_shell_interrupted() ? TRUE : FALSE;
}

/* planner:last_failure(R) as text, or "". */
static void last_failure(char *why, int whysize)
{
  why[0] = '\0';
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_ref();
  if (call_pred("planner", "last_failure", 1, a, NULL, 0) == 1) {
    char *s = NULL;
    if (PL_get_chars(a, &s, CVT_WRITE | BUF_DISCARDABLE | REP_UTF8))
      snprintf(why, (size_t)whysize, "%s", s);
  }
  PL_discard_foreign_frame(fid);
}

/* -------------------------------------------------------- start, stop */

static int load(const char *dir, const char *file, char *err, int errsize)
{
  size_t n = strlen(dir) + strlen(file) + 2;
  char *path = malloc(n);
  if (!path) { snprintf(err, (size_t)errsize, "out of memory"); return -1; }
  snprintf(path, n, "%s/%s", dir, file);
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_ref();
  int rc = put_atom(a, path) ? call_pred("user", "use_module", 1, a, err, errsize) : -1;
  if (rc != 1 && !err[0]) snprintf(err, (size_t)errsize, "cannot load %s", path);
  PL_discard_foreign_frame(fid);
  free(path);
  return rc == 1 ? 0 : -1;
}

/* Was a modified after b?  To the nanosecond: make builds rvg.qlf within
** the second its sources were saved, and whole seconds called it stale. */
static int later(const struct stat *a, const struct stat *b)
{
  return a->st_mtim.tv_sec != b->st_mtim.tv_sec ? a->st_mtim.tv_sec > b->st_mtim.tv_sec
                                                 : a->st_mtim.tv_nsec > b->st_mtim.tv_nsec;
}

/* Is dir/rvg.qlf (make's compiled planner and Pragma) no older than every
** Prolog source in dir?  Then it is what the sources would give, and it
** loads in a third of the time. */
static int qlf_fresh(const char *dir)
{
  char path[4096];
  struct stat q, st;
  snprintf(path, sizeof path, "%s/rvg.qlf", dir);
  if (stat(path, &q) < 0) return 0;
  DIR *d = opendir(dir);
  if (!d) return 0;
  int fresh = 1;
  struct dirent *e;
  while (fresh && (e = readdir(d)) != NULL) {
    size_t n = strlen(e->d_name);
    if (n < 4 || strcmp(e->d_name + n - 3, ".pl")) continue;
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (stat(path, &st) == 0 && later(&st, &q)) fresh = 0;
  }
  closedir(d);
  return fresh;
}

/* Module:Setter(rvg_c:Pred): hand Prolog one of the shell's foreign
** predicates (registered in rvg_plan_open); 0 or -1 with err. */
static int install(const char *module, const char *setter, const char *pred, char *err, int errsize)
{
  fid_t fid = PL_open_foreign_frame();
  term_t r = PL_new_term_ref(), m = PL_new_term_ref(), p = PL_new_term_ref();
  int ok = put_atom(m, "rvg_c") && put_atom(p, pred) &&
           PL_cons_functor(r, PL_new_functor(PL_new_atom(":"), 2), m, p) &&
           call_pred(module, setter, 1, r, err, errsize) == 1;
  PL_discard_foreign_frame(fid);
  if (!ok && !err[0]) snprintf(err, (size_t)errsize, "cannot install rvg_c:%s with %s:%s", pred, module, setter);
  return ok ? 0 : -1;
}

int rvg_plan_open(const char *argv0, const char *prolog_dir, rvg_plan_reader rd,
                  void *ctx, char *err, int errsize)
{
  static char *av[8];
  static char a0[1024];
  err[0] = '\0';
  if (started) return 0;
  reader = rd;
  reader_ctx = ctx;
  snprintf(a0, sizeof a0, "%s", argv0 ? argv0 : "rvg");
  int n = 0;
  av[n++] = a0;
  av[n++] = "-q";
  av[n++] = "--no-signals";
  av[n++] = "--no-packs";
  av[n] = NULL;
  PL_register_foreign_in_module("rvg_c", "read_line", 2, (pl_function_t)pl_read_line, 0);
  PL_register_foreign_in_module("rvg_c", "interrupted", 0, (pl_function_t)pl_interrupted, 0);
  PL_register_foreign_in_module("rvg_c", "parse_line", 2, (pl_function_t)pl_parse_line, 0);
  free(plan_dir);
  plan_dir = strdup(prolog_dir);
  if (!plan_dir) { snprintf(err, (size_t)errsize, "out of memory"); return -1; }
  if (!PL_initialise(n, av)) { snprintf(err, (size_t)errsize, "cannot start SWI-Prolog"); return -1; }
  started = 1;
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_refs(3);
  int ok = put_atom(a, "rvg_embedded") && PL_put_atom_chars(a + 1, "true") && PL_put_nil(a + 2)
           && call_pred("user", "create_prolog_flag", 3, a, err, errsize) == 1;
  PL_discard_foreign_frame(fid);
  if (!ok) return -1;
  if (!qlf_fresh(prolog_dir) || load(prolog_dir, "rvg.qlf", err, errsize) < 0) {
    err[0] = '\0';
    if (load(prolog_dir, "planner.pl", err, errsize) < 0) return -1;
    if (load(prolog_dir, "pragma.pl", err, errsize) < 0) return -1;
  }
  /* Ctrl-C reaches the planner between motions; both kinds of question
  ** read the shell's input */
  static const char *hook[3][3] = {
    { "motion", "motion_set_stop_check", "interrupted" },
    { "pragma", "pragma_set_line_reader", "read_line" },
    { "ask", "ask_set_reader", "read_line" } };
  for (int i = 0; i < 3; i++)
    if (install(hook[i][0], hook[i][1], hook[i][2], err, errsize) < 0) return -1;
  return 0;
}

void rvg_plan_close(void)
{
  if (started && web_on) call_pred("web", "web_stop", 0, 0, NULL, 0);
  web_on = 0;
  /* The process ends next: halt hooks run and streams are closed, but the
  ** clauses and atoms are not freed one by one (a few ms of every run). */
  if (started) { Sflush(Suser_output); PL_cleanup(PL_CLEANUP_NO_RECLAIM_MEMORY); }
  started = 0;
  free(plan_dir);
  plan_dir = NULL;
}

int rvg_plan_options(const rvg_plan_opts *o)
{
  if (!started) return -1;
  fid_t fid = PL_open_foreign_frame();
  term_t l = PL_new_term_ref(), h = PL_new_term_ref(), v = PL_new_term_ref();
  const char *names[] = { "goals", "quiet", "answers", "trace", "port" };
  int flags[] = { o->goals, o->quiet, o->answers, o->trace };
  int ok = PL_put_nil(l);
  for (int i = 4; i >= 0 && ok; i--) {
    const char *val = i < 4 ? (flags[i] ? "true" : "false") : (o->port ? o->port : "none");
    ok = put_atom(v, val) && PL_cons_functor(h, PL_new_functor(PL_new_atom(names[i]), 1), v)
         && PL_cons_list(l, h, l);
  }
  int rc = ok ? call_pred("pragma", "pragma_options", 1, l, NULL, 0) : -1;
  PL_discard_foreign_frame(fid);
  return rc == 1 ? 0 : -1;
}

/* ----------------------------------------------------- the input term */

/* [K-V, ...] of a lexicon entry (or [] when e is NULL). */
static int put_attrs(term_t t, const rvg_entry *e)
{
  static functor_t minus;
  if (!minus) minus = PL_new_functor(PL_new_atom("-"), 2);
  if (!PL_put_nil(t)) return 0;
  term_t k = PL_new_term_ref(), v = PL_new_term_ref(), kv = PL_new_term_ref();
  for (int i = e ? e->nattr - 1 : -1; i >= 0; i--)
    if (!put_atom(k, e->attr[i].key) || !put_atom(v, e->attr[i].val) ||
        !PL_cons_functor(kv, minus, k, v) || !PL_cons_list(t, kv, t)) return 0;
  return 1;
}

/* [Suggestion, ...]: the lexicon's nearest spellings of word */
static int put_suggestions(term_t l, const rvg_lexicon *x, const char *word)
{
  char sugg[3][64];
  int ns = rvg_lex_suggest(x, word, sugg, 3);
  term_t h = PL_new_term_ref();
  int ok = PL_put_nil(l);
  for (int k = ns - 1; k >= 0 && ok; k--) ok = put_atom(h, sugg[k]) && PL_cons_list(l, h, l);
  return ok;
}

/* [t(Token, Stem, Attrs), ...]; a word only the `new` class took also
** has suggest-[Spelling, ...] in Attrs, so that Pragma can say "I don't
** know the word ..." when it is not a word the user defined. */
static int put_tokens(term_t t, const rvg_lexicon *x, const rvg_sentence *s)
{
  functor_t f = PL_new_functor(PL_new_atom("t"), 3), minus = PL_new_functor(PL_new_atom("-"), 2);
  term_t a = PL_new_term_refs(3), item = PL_new_term_ref();
  term_t k = PL_new_term_ref(), v = PL_new_term_ref(), kv = PL_new_term_ref();
  if (!PL_put_nil(t)) return 0;
  for (int i = s->n - 1; i >= 0; i--) {
    const rvg_lookup *lk = &s->lk[i];
    const rvg_entry *e = lk->n > 0 ? &x->e[lk->idx[0]] : NULL;
    if (!put_atom(a, s->word[i]) || !put_atom(a + 1, lk->n > 0 && lk->stem[0] ? lk->stem : s->word[i]) ||
        !put_attrs(a + 2, e)) return 0;
    if (e && e->cls == RVG_CLASS_NEW &&
        (!put_atom(k, "suggest") || !put_suggestions(v, x, s->word[i]) ||
         !PL_cons_functor(kv, minus, k, v) || !PL_cons_list(a + 2, kv, a + 2))) return 0;
    if (!PL_cons_functor_v(item, f, a) || !PL_cons_list(t, item, t)) return 0;
  }
  return 1;
}

typedef struct frame {
  const char *role;                  /* the grammar's `open` role */
  int first, n;                      /* its words: idx[first .. first+n) */
} frame;

typedef struct framebuf {
  frame *f;                          /* frames in CPSR order */
  int n, cap;                        /* how many, room */
  int *idx;                          /* step indices of their words */
  int ni, icap;                      /* how many, room */
} framebuf;

static int fb_frame(framebuf *b, const char *role)
{
  if (b->n == b->cap) {
    int cap = b->cap ? 2 * b->cap : 16;
    frame *f = realloc(b->f, sizeof *f * (size_t)cap);
    if (!f) return -1;
    b->f = f; b->cap = cap;
  }
  b->f[b->n].role = role;
  b->f[b->n].first = b->ni;
  b->f[b->n].n = 0;
  b->n++;
  return 0;
}

static int fb_word(framebuf *b, int step)
{
  if (b->ni == b->icap) {
    int cap = b->icap ? 2 * b->icap : 32;
    int *idx = realloc(b->idx, sizeof *idx * (size_t)cap);
    if (!idx) return -1;
    b->idx = idx; b->icap = cap;
  }
  b->idx[b->ni++] = step;
  b->f[b->n - 1].n++;
  return 0;
}

/* The accepted path's frames: each `open` starts one; a word lexed goes
** to the frame open at the time; the final punctuation (the initfinal
** production) ends the sentence with an `end` frame of its own. */
static int collect_frames(const rvg_parser *p, const rvg_event **st, int n, framebuf *b)
{
  int open = 0;
  for (int i = 0; i < n; i++) {
    const rvg_event *e = st[i];
    if (e->kind == RVG_EV_OPEN) {
      if (fb_frame(b, p->g->role[e->prod]) < 0) return -1;
      open = 1;
      continue;
    }
    if (e->kind != RVG_EV_FIRE || e->word < 0) continue;
    if (e->prod == p->g->initfinal) {
      if (fb_frame(b, "end") < 0 || fb_word(b, i) < 0) return -1;
      open = 0;
      continue;
    }
    if (!open) { if (fb_frame(b, "none") < 0) return -1; open = 1; }
    if (fb_word(b, i) < 0) return -1;
  }
  return 0;
}

/* [frame(Role, [w(Tok, Stem, Suffix, Prod, Attrs), ...]), ...] */
static int put_frames(term_t t, const rvg_parser *p, const rvg_sentence *s)
{
  const rvg_event **st;
  int n = rvg_parse_steps(p->path, &st);
  if (n < 0) return 0;
  framebuf b = { 0 };
  int ok = collect_frames(p, st, n, &b) == 0 && PL_put_nil(t);
  functor_t fw = PL_new_functor(PL_new_atom("w"), 5), ff = PL_new_functor(PL_new_atom("frame"), 2);
  term_t a = PL_new_term_refs(5), wl = PL_new_term_ref(), w = PL_new_term_ref();
  term_t fa = PL_new_term_refs(2), fr = PL_new_term_ref();
  for (int i = b.n - 1; i >= 0 && ok; i--) {
    ok = PL_put_nil(wl);
    for (int j = b.f[i].n - 1; j >= 0 && ok; j--) {
      const rvg_event *e = st[b.idx[b.f[i].first + j]];
      const rvg_lookup *lk = &s->lk[e->word];
      const char *tok = s->word[e->word];
      const char *prod = p->g->prod[e->prod].name;
      /* a name is its token, as typed (a quoted one with its quotes) */
      const char *stem = !strcmp(prod, "NAME") || !lk->stem[0] ? tok : lk->stem;
      ok = put_atom(a, tok) && put_atom(a + 1, stem) && put_atom(a + 2, lk->suffix) &&
           put_atom(a + 3, prod) && put_attrs(a + 4, e->entry >= 0 ? &p->x->e[e->entry] : NULL) &&
           PL_cons_functor_v(w, fw, a) && PL_cons_list(wl, w, wl);
    }
    ok = ok && put_atom(fa, b.f[i].role) && PL_put_term(fa + 1, wl) &&
         PL_cons_functor_v(fr, ff, fa) && PL_cons_list(t, fr, t);
  }
  free(b.f);
  free(b.idx);
  free(st);
  return ok;
}

/* The first token no path lexed: one past the furthest path's last word. */
static int furthest_word(const rvg_parser *p)
{
  int w = -1;
  for (const rvg_event *e = p->furthest; e; e = e->prev)
    if (e->kind == RVG_EV_FIRE && e->word > w) w = e->word;
  return w + 1;
}

/* unknown(Index, [Suggestion, ...]) */
static int put_unknown(term_t t, const rvg_parser *p, const rvg_sentence *s)
{
  term_t l = PL_new_term_ref(), i = PL_new_term_ref();
  int ok = put_suggestions(l, p->x, s->word[p->unknown]);
  return ok && PL_put_integer(i, p->unknown) &&
         PL_cons_functor(t, PL_new_functor(PL_new_atom("unknown"), 2), i, l);
}

/* input(Text, Tokens, Result) for s, the sentence p last parsed. */
static int put_input(term_t in, const char *text, const rvg_parser *p, const rvg_sentence *s)
{
  term_t a = PL_new_term_refs(3), r = PL_new_term_ref();
  int ok = PL_put_chars(a, PL_STRING | REP_UTF8, (size_t)-1, text) && put_tokens(a + 1, p->x, s);
  if (ok && p->status == RVG_OK) {
    term_t fl = PL_new_term_ref();
    ok = put_frames(fl, p, s) && PL_cons_functor(r, PL_new_functor(PL_new_atom("parse"), 1), fl);
  } else if (ok && p->status == RVG_UNKNOWN) {
    ok = put_unknown(r, p, s);
  } else if (ok) {
    term_t i = PL_new_term_ref(), tr = PL_new_term_ref();
    /* the parser's one real limit: production tests per sentence */
    ok = PL_put_integer(i, furthest_word(p)) &&
         (p->exhausted ? PL_unify_term(tr, PL_FUNCTOR_CHARS, "budget", 1, PL_LONG, p->budget)
                       : PL_put_nil(tr)) &&
         PL_cons_functor(r, PL_new_functor(PL_new_atom("fail"), 2), i, tr);
  }
  return ok && PL_put_term(a + 2, r) &&
         PL_cons_functor_v(in, PL_new_functor(PL_new_atom("input"), 3), a);
}

int rvg_plan_line(const char *text, const rvg_parser *p, const rvg_sentence *s)
{
  if (!started) return RVG_PLAN_ERROR;
  fid_t fid = PL_open_foreign_frame();
  term_t in = PL_new_term_refs(2);
  int ok = put_input(in, text, p, s);
  int st = RVG_PLAN_ERROR;
  if (ok && call_pred("pragma", "pragma_line", 2, in, NULL, 0) == 1) {
    char *s1 = NULL;
    if (PL_get_atom_chars(in + 1, &s1))
      st = !strcmp(s1, "ok") ? RVG_PLAN_OK : !strcmp(s1, "quit") ? RVG_PLAN_QUIT : RVG_PLAN_FAILED;
  }
  if (st == RVG_PLAN_ERROR) printf("Internal error: the sentence could not reach Pragma.\n");
  PL_discard_foreign_frame(fid);
  return st;
}

void rvg_plan_set_parser(rvg_parser *p)
{
  shared = p;
}

/* rvg_c:parse_line(+Text, -Input): the shell's parser on Text, as the
** input/3 term the shell hands pragma_line/2 (a web request's line).
** The caller holds the request mutex. */
static foreign_t pl_parse_line(term_t text, term_t input)
{
  char *t = NULL;
  if (!shared) return PL_existence_error("rvg_parser", text);
  if (!PL_get_chars(text, &t, CVT_ATOM | CVT_STRING | REP_UTF8 | CVT_EXCEPTION | BUF_MALLOC))
    return FALSE;
  rvg_sentence s;
  if (rvg_sentence_split(&s, shared->x, t) < 0) { PL_free(t); return PL_resource_error("memory"); }
  rvg_parse_run(shared, &s);
  term_t in = PL_new_term_ref();
  int ok = put_input(in, t, shared, &s) && PL_unify(input, in);
  rvg_sentence_free(&s);
  PL_free(t);
  return ok;
}

/* ------------------------------------------------ the request mutex */

static int mutex_call(const char *pred)
{
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_ref();
  int rc = put_atom(a, "rvg_request") ? call_pred("user", pred, 1, a, NULL, 0) : -1;
  PL_discard_foreign_frame(fid);
  return rc;
}

int rvg_plan_lock(void)
{
  if (!started) return -1;
  if (mutex_call("mutex_trylock") == 1) return 0;
  printf("(waiting for the request from the web view to finish)\n");
  fflush(stdout);
  return mutex_call("mutex_lock") == 1 ? 0 : -1;
}

void rvg_plan_unlock(void)
{
  if (started) mutex_call("mutex_unlock");
}

int rvg_plan_web(int port, const char *address, int goals, char *err, int errsize)
{
  err[0] = '\0';
  if (!started) { snprintf(err, (size_t)errsize, "the planner is not running"); return -1; }
  if (load(plan_dir, "web.pl", err, errsize) < 0) return -1;
  /* a browser that goes away mid-write is a write error for the thread
  ** that wrote, not the end of rvg */
  signal(SIGPIPE, SIG_IGN);
  fid_t fid = PL_open_foreign_frame();
  term_t l = PL_new_term_ref(), o = PL_new_term_refs(4), h = PL_new_term_ref();
  int ok = PL_unify_term(o, PL_FUNCTOR_CHARS, "port", 1, PL_INT, port) &&
           PL_unify_term(o + 1, PL_FUNCTOR_CHARS, "address", 1,
                         PL_UTF8_CHARS, address ? address : "127.0.0.1") &&
           PL_unify_term(o + 2, PL_FUNCTOR_CHARS, "goal_lines", 1, PL_CHARS, goals ? "true" : "false") &&
           PL_unify_term(o + 3, PL_FUNCTOR_CHARS, "fallback", 1, PL_CHARS, "true") &&
           PL_put_nil(l);
  for (int i = 3; i >= 0 && ok; i--) ok = PL_put_term(h, o + i) && PL_cons_list(l, h, l);
  term_t a = PL_new_term_refs(2);
  char *why = NULL;
  int rc = ok && PL_put_term(a, l) ? call_pred("web", "web_start_text", 2, a, err, errsize) : -1;
  if (rc == 1 && PL_get_chars(a + 1, &why, CVT_ATOM | CVT_STRING | REP_UTF8 | BUF_DISCARDABLE) && why[0]) {
    snprintf(err, (size_t)errsize, "%s", why);
    rc = 0;
  }
  PL_discard_foreign_frame(fid);
  if (rc == 1) web_on = 1;
  else if (!err[0]) snprintf(err, (size_t)errsize, "web_start/1 failed");
  return rc == 1 ? 0 : -1;
}

int rvg_plan_goal_text(const char *text)
{
  if (!started) return RVG_PLAN_ERROR;
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_refs(2);
  int st = RVG_PLAN_ERROR;
  if (PL_put_chars(a, PL_STRING | REP_UTF8, (size_t)-1, text) &&
      call_pred("pragma", "pragma_goal_text", 2, a, NULL, 0) == 1) {
    char *s = NULL;
    if (PL_get_atom_chars(a + 1, &s)) st = !strcmp(s, "ok") ? RVG_PLAN_OK : RVG_PLAN_FAILED;
  }
  PL_discard_foreign_frame(fid);
  return st;
}

int rvg_plan_set(const char *name, const char *value, char *why, int whysize)
{
  why[0] = '\0';
  if (!started) { snprintf(why, (size_t)whysize, "the planner is not running"); return 0; }
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_ref();
  int rc = put_atom(a, value) ? call_pred("planner", name, 1, a, why, whysize) : -1;
  PL_discard_foreign_frame(fid);
  if (rc == 0) last_failure(why, whysize);
  return rc == 1;
}

int rvg_plan_world(const char *file, char *why, int whysize)
{
  why[0] = '\0';
  if (!started) return 0;
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_ref();
  int rc = put_atom(a, file) ? call_pred("pragma", "pragma_world", 1, a, why, whysize) : -1;
  if (rc == 0) last_failure(why, whysize);
  PL_discard_foreign_frame(fid);
  return rc == 1;
}

int rvg_plan_reset(void)
{
  if (!started) return -1;
  return call_pred("pragma", "pragma_reset", 0, 0, NULL, 0) == 1 ? 0 : -1;
}
