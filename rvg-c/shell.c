/*
** shell.c -- the rvg front ends: syntax-only filter, -c runner, shell.
**
** Three ways in, one pipeline: a line becomes an rvg_sentence, the parser
** runs it, and either the result line is printed (--syntax-only, the
** reference's output contract) or Pragma turns the CPSR into planner
** goals and answers (pragma.c) which plan.c runs in the embedded
** SWI-Prolog.  The interactive shell uses libedit for line editing and
** history.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <limits.h>
#include "parse.h"
#include "shell.h"

const char *rvg_shell_datafile(const char *argv0, const char *rel, char *buf, int size)
{
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) { snprintf(exe, sizeof exe, "%s", argv0 ? argv0 : "."); n = (ssize_t)strlen(exe); }
  exe[n] = '\0';
  char *slash = strrchr(exe, '/');
  if (slash) *slash = '\0'; else strcpy(exe, ".");
  /* in the source tree (rvg-c/rvg), installed (bin/rvg -> share/rvg) */
  const char *pre[] = { "/..", "/../share/rvg", "/../..", "" };
  for (size_t i = 0; i < sizeof pre / sizeof pre[0]; i++) {
    snprintf(buf, (size_t)size, "%s%s/%s", exe, pre[i], rel);
    if (access(buf, R_OK) == 0) return buf;
  }
  snprintf(buf, (size_t)size, "%s", rel);
  return buf;
}

/* Load grammar and lexicon named by o (or the robot's); 0 or -1. */
static int rvg_shell_load(const rvg_options *o, rvg_grammar **g, rvg_lexicon **x)
{
  char err[1024], gb[PATH_MAX], lb[PATH_MAX];
  const char *gp = o->grammar ? o->grammar : rvg_shell_datafile(o->argv0, "lexicon/robot.syn", gb, sizeof gb);
  const char *lp = o->lexicon ? o->lexicon : rvg_shell_datafile(o->argv0, "lexicon/robot.lex", lb, sizeof lb);
  *g = rvg_syn_load(gp, err, sizeof err);
  if (!*g) { fprintf(stderr, "rvg: %s\n", err); return -1; }
  *x = rvg_lex_load(*g, lp, err, sizeof err);
  if (!*x) { fprintf(stderr, "rvg: %s\n", err); rvg_syn_free(*g); *g = NULL; return -1; }
  return 0;
}

int rvg_shell_syntax(const rvg_options *o)
{
  rvg_grammar *g;
  rvg_lexicon *x;
  if (rvg_shell_load(o, &g, &x) < 0) return 1;
  rvg_parser p;
  if (rvg_parse_init(&p, g, x, o->strategy) < 0) { fprintf(stderr, "rvg: out of memory\n"); return 1; }
  if (o->trace) p.trace = stdout;
  char *line = NULL, *out = NULL;
  size_t cap = 0, outsize = 1 << 16;
  ssize_t n;
  int rc = 0;
  if (!(out = malloc(outsize))) { fprintf(stderr, "rvg: out of memory\n"); return 1; }
  while ((n = getline(&line, &cap, stdin)) >= 0) {
    if (strchr(line, '%')) continue;          /* comment lines, as in sentin.* */
    while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = '\0';
    if (strspn(line, " \t") == (size_t)n) continue;
    rvg_sentence s;
    if (rvg_sentence_split(&s, x, line) < 0) { fprintf(stderr, "rvg: out of memory\n"); rc = 1; break; }
    rvg_parse_run(&p, &s);
    rvg_parse_result(&p, &s, out, outsize);
    printf("%s\n", out);
    fflush(stdout);
    rvg_sentence_free(&s);
  }
  free(line);
  free(out);
  rvg_parse_free(&p);
  rvg_lex_free(x);
  rvg_syn_free(g);
  return rc;
}

/* ------------------------------------------------ the English front end */

#include <editline/readline.h>
#include "pragma.h"
#include "plan.h"

typedef struct session {
  const rvg_options *o;              /* options */
  rvg_grammar *g;                    /* the robot grammar */
  rvg_lexicon *x;                    /* its lexicon */
  rvg_parser p;                      /* the parser */
  rvg_pragma d;                      /* discourse state */
  int interactive;                   /* a person answers questions */
  int quit;                          /* "quit" was said */
} session;

static char *ask_line(session *S, const char *prompt)
{
  if (!S->interactive) return NULL;
  fflush(stdout);
  return readline(prompt);
}

static void print_frames(const rvg_clause *c, int k)
{
  printf("  CPSR clause %d:", k + 1);
  for (int i = 0; i < c->n; i++) {
    printf(" %s[", c->f[i].role);
    for (int j = 0; j < c->f[i].n; j++) printf("%s%s", j ? " " : "", c->f[i].w[j].tok);
    printf("]");
  }
  printf("\n");
}

/* Run one clause to its end; 0 on success, -1 on failure. */
static int run_clause(session *S, const rvg_clause *c)
{
  rvg_interp *r = malloc(sizeof *r);
  if (!r) return -1;
  int rc = -1;
  for (int attempt = 0; attempt < 4; attempt++) {
    rvg_world w;
    if (rvg_plan_snapshot(&w) < 0) { printf("I cannot read the world model.\n"); break; }
    rvg_pragma_interpret(&S->d, c, &w, r);
    if (r->kind == RVG_P_QUIT) { printf("%s\n", r->text); S->quit = 1; rc = 0; break; }
    if (r->kind == RVG_P_ANSWER) {
      printf(S->o->goals ? "answer: %s\n" : "%s\n", r->text);
      rvg_pragma_done(&S->d, r);
      rc = 0;
      break;
    }
    if (r->kind == RVG_P_ERROR) { printf("%s\n", r->text); break; }
    if (r->kind == RVG_P_ASK_WHICH) {
      printf("%s\n", r->text);
      char *ans = ask_line(S, "which? ");
      if (!ans) break;
      int ok = 0;
      for (int i = 0; i < r->nchoice; i++) if (!strcmp(ans, r->choice[i])) ok = 1;
      snprintf(S->d.chosen, sizeof S->d.chosen, "%s", ans);
      free(ans);
      if (!ok) { printf("That is not one of them.\n"); break; }
      continue;
    }
    if (r->kind == RVG_P_ASK_CREATE) {
      char why[512];
      printf("%s\n", r->text);
      char *ans = ask_line(S, "(y or n)? ");
      int yes = ans && (ans[0] == 'y' || ans[0] == 'Y');
      free(ans);
      if (!yes) break;
      char g[128];
      snprintf(g, sizeof g, "insert(%s)", r->choice[0]);
      if (rvg_plan_call(g, 0, why, sizeof why) != 1) { printf("I could not create %s: %s\n", r->choice[0], why); break; }
      continue;
    }
    /* goals */
    rc = 0;
    for (int i = 0; i < r->ngoal; i++) {
      char why[512];
      if (S->o->goals) printf("goal: %s\n", r->goal[i]);
      int quiet = S->o->quiet && strcmp(r->goal[i], "world") && strcmp(r->goal[i], "help");
      int k = rvg_plan_call(r->goal[i], quiet, why, sizeof why);
      if (k != 1) {
        if (k < 0) printf("Planner error in %s: %s\n", r->goal[i], why);
        else if (!quiet) printf("I could not do %s.\n", r->goal[i]);  /* the planner said why */
        else printf("I could not do %s%s%s\n", r->goal[i], why[0] ? ": " : ".", why);
        rc = -1;
        break;
      }
    }
    if (rc == 0) {
      if (r->ngoal > 0 && !S->o->goals && !S->o->quiet) printf("OK.\n");   /* as SHRDLU answers a command */
      rvg_pragma_done(&S->d, r);
    }
    break;
  }
  free(r);
  return rc;
}

/* Parse and carry out one sentence; 0 on success, -1 on failure. */
static int run_sentence(session *S, const char *line)
{
  rvg_sentence s;
  if (strspn(line, " \t\r\n") == strlen(line)) return 0;
  const char *t = line + strspn(line, " \t");
  if (!strncmp(t, "?-", 2)) {          /* a Prolog goal for the planner */
    char goal[4096], why[512];
    snprintf(goal, sizeof goal, "%s", t + 2);
    size_t n = strlen(goal);
    while (n && (goal[n - 1] == ' ' || goal[n - 1] == '.' || goal[n - 1] == '\n')) goal[--n] = '\0';
    int k = rvg_plan_call(goal, 0, why, sizeof why);
    if (k == 1) printf("yes\n");
    else if (k == 0) printf("no%s%s\n", why[0] ? ": " : "", why);
    else printf("Prolog error: %s\n", why);
    return k == 1 ? 0 : -1;
  }
  if (rvg_sentence_split(&s, S->x, line) < 0) { printf("out of memory\n"); return -1; }
  S->p.trace = S->o->trace ? stdout : NULL;
  int st = rvg_parse_run(&S->p, &s);
  int rc = 0;
  if (st != RVG_OK) {
    if (st == RVG_UNKNOWN) printf("I don't know the word \"%s\".\n", s.word[S->p.unknown]);
    else {
      char *buf = malloc(8192);
      if (buf) {
        rvg_parse_result(&S->p, &s, buf, 8192);
        printf("I don't understand that sentence. (%s)\n", buf);
        free(buf);
      }
    }
    rvg_sentence_free(&s);
    return -1;
  }
  rvg_clause *cl = malloc(sizeof *cl * 8);
  if (!cl) { rvg_sentence_free(&s); return -1; }
  int n = rvg_pragma_clauses(&S->p, &s, cl, 8);
  if (S->o->trace) {
    char *buf = malloc(8192);
    if (buf) { rvg_parse_result(&S->p, &s, buf, 8192); printf("  %s\n", buf); free(buf); }
    for (int i = 0; i < n; i++) print_frames(&cl[i], i);
  }
  for (int i = 0; i < n && rc == 0 && !S->quit; i++) rc = run_clause(S, &cl[i]);
  free(cl);
  rvg_sentence_free(&s);
  fflush(stdout);
  return rc;
}

static int open_session(session *S, const rvg_options *o)
{
  memset(S, 0, sizeof *S);
  S->o = o;
  S->d.port = o->port;
  if (rvg_shell_load(o, &S->g, &S->x) < 0) return -1;
  if (rvg_parse_init(&S->p, S->g, S->x, o->strategy) < 0) return -1;
  char buf[PATH_MAX], dir[PATH_MAX], err[1024];
  if (o->planner) snprintf(buf, sizeof buf, "%s", o->planner);
  else rvg_shell_datafile(o->argv0, "prolog/planner.pl", buf, sizeof buf);
  snprintf(dir, sizeof dir, "%s", buf);
  char *slash = strrchr(dir, '/');
  if (slash) *slash = '\0'; else strcpy(dir, ".");
  err[0] = '\0';
  if (rvg_plan_open(o->argv0, dir, err, sizeof err) < 0) {
    fprintf(stderr, "rvg: cannot start the planner (%s): %s\n", buf, err);
    return -1;
  }
  return 0;
}

static void close_session(session *S)
{
  rvg_parse_free(&S->p);
  rvg_lex_free(S->x);
  rvg_syn_free(S->g);
  rvg_plan_close();
}

int rvg_shell_run(const rvg_options *o)
{
  session S;
  int failed = 0;
  char why[512];
  if (open_session(&S, o) < 0) return 2;
  S.interactive = o->ncmds == 0 && isatty(0);
  const char *aa = o->answer == 'y' ? "autoAnswer(yes)" : o->answer == 'n' ? "autoAnswer(no)"
                 : S.interactive ? "autoAnswer(ask)" : "autoAnswer(yes)";
  if (rvg_plan_call(aa, 1, why, sizeof why) != 1) fprintf(stderr, "rvg: %s: %s\n", aa, why);
  if (o->world) {
    char g[PATH_MAX + 32];
    snprintf(g, sizeof g, "initialize('%s')", o->world);
    if (rvg_plan_call(g, 1, why, sizeof why) != 1) {
      fprintf(stderr, "rvg: cannot load world %s: %s\n", o->world, why);
      close_session(&S);
      return 2;
    }
  }
  if (o->port) {
    char g[600];
    snprintf(g, sizeof g, "robotPort('%s')", o->port);
    if (rvg_plan_call(g, 0, why, sizeof why) != 1 || rvg_plan_call("connected(yes)", 0, why, sizeof why) != 1) {
      printf("Cannot connect the robot on %s: %s\n", o->port, why);
      failed = 1;
    }
  }
  if (o->ncmds) {
    for (int i = 0; i < o->ncmds && !S.quit; i++) {
      if (o->echo) printf("> %s\n", o->cmds[i]);
      if (o->reset && rvg_plan_call("initialize", 1, why, sizeof why) != 1)
        printf("cannot re-initialize the world: %s\n", why);
      if (o->reset) S.d.it[0] = '\0';
      if (run_sentence(&S, o->cmds[i]) < 0) failed = 1;
    }
  } else if (S.interactive) {
    char hist[PATH_MAX];
    const char *home = getenv("HOME");
    snprintf(hist, sizeof hist, "%s/.rvg_history", home ? home : ".");
    using_history();
    read_history(hist);
    printf("RVG System: type English commands or questions (\"help\", \"show the world\", \"quit\").\n");
    char *line;
    while (!S.quit && (line = readline("rvg> ")) != NULL) {
      if (*line) add_history(line);
      run_sentence(&S, line);
      free(line);
    }
    write_history(hist);
  } else {                           /* sentences on a pipe */
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    while (!S.quit && (n = getline(&line, &cap, stdin)) >= 0) {
      while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = '\0';
      if (o->echo) printf("> %s\n", line);
      if (run_sentence(&S, line) < 0) failed = 1;
    }
    free(line);
  }
  close_session(&S);
  return failed ? 1 : 0;
}
