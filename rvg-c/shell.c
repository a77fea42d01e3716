/*
** shell.c -- the rvg front ends: syntax-only filter, -c runner, shell.
**
** Three ways in, one pipeline: a line becomes an rvg_sentence, the parser
** runs it, and either the result line is printed (--syntax-only, the
** reference's output contract) or plan.c hands the parse, as a term, to
** Pragma in the embedded SWI-Prolog (prolog/pragma.pl), which interprets,
** checks and carries it out.  The interactive shell uses libedit for line
** editing and history; Prolog's questions back read through the same
** reader (read_answer), so a pipe answers them with its next line.
** With --web the web view (prolog/web.pl) serves the cell beside the
** shell; each line holds the request mutex (rvg_plan_lock) from its parse
** to its last answer, and never while readline waits for the next one.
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

/* Drop the line end (LF or CRLF) of a line of length n; its new length. */
static ssize_t chomp(char *line, ssize_t n)
{
  while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = '\0';
  return n;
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

/* Standard input read a block at a time, so that the filter knows when
** it has no line left in hand: it writes its answers only then, before a
** read that may block, or when 64 KB of them are waiting.  A file or a
** fast pipe gets one write per 64 KB of answers; a program that writes
** one sentence and waits (or a person at a terminal, whose reads end at
** each line) gets its answer at once.  The answers are built in one
** growing buffer (rvg_parse_append), a line of any length whole. */
typedef struct line_reader {
  char *buf;        /* the bytes read and not yet handed out */
  size_t len;       /* bytes in buf */
  size_t start;     /* the first byte not handed out */
  size_t cap;       /* buf's size */
  int eof;          /* read() said end of input (or failed) */
  rvg_buf *out;     /* answers not yet written */
} line_reader;

#define OUT_FLUSH 65536              /* answers waiting that get written */

/* Write the waiting answers to stdout; 0, or -1 if that failed. */
static int out_flush(rvg_buf *out)
{
  int rc = 0;
  if (out->n && fwrite(out->b, 1, out->n, stdout) != out->n) rc = -1;
  out->n = 0;
  if (fflush(stdout) != 0) rc = -1;
  return rc;
}

/* The next line (its newline replaced by NUL), or NULL at the end. */
static char *next_line(line_reader *r, size_t *n)
{
  for (;;) {
    char *nl = r->len > r->start ? memchr(r->buf + r->start, '\n', r->len - r->start) : NULL;
    if (nl || (r->eof && r->len > r->start)) {
      char *line = r->buf + r->start;
      size_t k = nl ? (size_t)(nl - line) : r->len - r->start;
      line[k] = '\0';
      r->start += k + (nl != NULL);
      *n = k;
      return line;
    }
    if (r->eof) return NULL;
    if (r->start > 0) {               /* keep the partial line, drop the rest */
      memmove(r->buf, r->buf + r->start, r->len - r->start);
      r->len -= r->start;
      r->start = 0;
    }
    if (r->len + 1 >= r->cap) {       /* room for a longer line (and its NUL) */
      size_t cap = r->cap ? 2 * r->cap : 1 << 16;
      char *b = realloc(r->buf, cap);
      if (!b) { r->eof = 1; continue; }
      r->buf = b;
      r->cap = cap;
    }
    out_flush(r->out);                /* the read may block: answer first */
    ssize_t got = read(STDIN_FILENO, r->buf + r->len, r->cap - r->len - 1);
    if (got <= 0) r->eof = 1; else r->len += (size_t)got;
  }
}

int rvg_shell_syntax(const rvg_options *o)
{
  rvg_grammar *g;
  rvg_lexicon *x;
  if (rvg_shell_load(o, &g, &x) < 0) return 1;
  rvg_parser p;
  if (rvg_parse_init(&p, g, x, o->strategy) < 0) { fprintf(stderr, "rvg: out of memory\n"); return 1; }
  if (o->trace) p.trace = stdout;
  rvg_buf out = { NULL, 0, 0 };
  line_reader in = { NULL, 0, 0, 0, 0, &out };
  rvg_sentence s;
  memset(&s, 0, sizeof s);
  char *line;
  size_t len;
  int rc = 0;
  while ((line = next_line(&in, &len)) != NULL) {
    if (strchr(line, '%')) continue;          /* comment lines, as in sentin.* */
    ssize_t n = chomp(line, (ssize_t)len);
    if (strspn(line, " \t") == (size_t)n) continue;
    if (rvg_sentence_resplit(&s, x, line) < 0) { fprintf(stderr, "rvg: out of memory\n"); rc = 1; break; }
    rvg_parse_run(&p, &s);
    char *nl;
    if (rvg_parse_append(&p, &s, &out) < 0 || !(nl = rvg_buf_room(&out, 1))) {
      fprintf(stderr, "rvg: out of memory\n");
      rc = 1;
      break;
    }
    *nl = '\n';
    out.n++;
    /* --trace writes to stdout as the parse goes: each answer after it */
    if ((o->trace || out.n >= OUT_FLUSH) && out_flush(&out) < 0) break;
  }
  if (out_flush(&out) < 0 || ferror(stdout)) { fprintf(stderr, "rvg: cannot write the results\n"); rc = 1; }
  free(out.b);
  free(in.buf);
  rvg_sentence_free(&s);
  rvg_parse_free(&p);
  rvg_lex_free(x);
  rvg_syn_free(g);
  return rc;
}

/* ------------------------------------------------ the English front end */

#include <editline/readline.h>
#include <signal.h>
#include "plan.h"

/* Ctrl-C.  At the prompt it clears the line; during a request the planner
** reads it before its next motion (rvg_c:interrupted/0, plan.c), stops
** there with the world model where the arm is, and the prompt returns. */
static volatile sig_atomic_t interrupted;

static void on_sigint(int sig)
{
  (void)sig;
  interrupted = 1;
}

int rvg_shell_interrupted(void)
{
  int was = interrupted;
  interrupted = 0;
  return was;
}

typedef struct session {
  const rvg_options *o;              /* options */
  rvg_grammar *g;                    /* the robot grammar */
  rvg_lexicon *x;                    /* its lexicon */
  rvg_parser p;                      /* the parser */
  int mode;                          /* where input comes from: IN_* */
  int quit;                          /* "quit" was said */
} session;

enum { IN_ARGS, IN_TTY, IN_PIPE };   /* -c sentences, a terminal, a pipe */

/* The line reader Prolog's questions use (plan.h): the same input the
** sentences come from.  On a pipe the answer is echoed after the prompt,
** so a transcript reads as typed; -c sentences are not answers. */
static int read_answer(void *ctx, const char *prompt, char **line)
{
  session *S = ctx;
  fflush(stdout);
  if (S->mode == IN_TTY) {
    char *l = readline(prompt);
    if (!l) { interrupted = 0; printf("\n"); return 0; }   /* Ctrl-D, or Ctrl-C: no answer */
    if (*l) add_history(l);
    *line = l;
    return 1;
  }
  if (S->mode == IN_PIPE) {
    char *l = NULL;
    size_t cap = 0;
    ssize_t n = getline(&l, &cap, stdin);
    if (n < 0) { free(l); printf("%s(no answer)\n", prompt); fflush(stdout); return 0; }
    n = chomp(l, n);
    printf("%s%s\n", prompt, l);
    fflush(stdout);
    *line = l;
    return 1;
  }
  return 0;
}

static void print_trace(session *S, const rvg_sentence *s)
{
  fputs("  ", stdout);
  rvg_parse_write(&S->p, s, stdout);
  putchar('\n');
}

static int run_line(session *S, const char *line);

/* Parse one line and hand it to Pragma, holding the request mutex; 0 on
** success, -1 on failure. */
static int run_sentence(session *S, const char *line)
{
  if (strspn(line, " \t\r\n") == strlen(line)) return 0;
  if (rvg_plan_lock() < 0) { printf("Internal error: cannot take the request lock.\n"); return -1; }
  int rc = run_line(S, line);
  rvg_plan_unlock();
  return rc;
}

static int run_line(session *S, const char *line)
{
  const char *t = line + strspn(line, " \t");
  if (!strncmp(t, "?-", 2)) {          /* a Prolog goal for the planner */
    if (!S->o->prolog) {
      printf("Lines starting \"?-\" are Prolog goals; they run only when rvg is started with --prolog.\n");
      return -1;
    }
    size_t n = strlen(t + 2);
    char *goal = malloc(n + 1);
    if (!goal) return -1;
    memcpy(goal, t + 2, n + 1);
    while (n && (goal[n - 1] == ' ' || goal[n - 1] == '.' || goal[n - 1] == '\n')) goal[--n] = '\0';
    int st = rvg_plan_goal_text(goal);
    free(goal);
    return st == RVG_PLAN_OK ? 0 : -1;
  }
  rvg_sentence s;
  if (rvg_sentence_split(&s, S->x, line) < 0) { printf("out of memory\n"); return -1; }
  S->p.trace = S->o->trace ? stdout : NULL;
  rvg_parse_run(&S->p, &s);
  if (S->o->trace) print_trace(S, &s);
  int st = rvg_plan_line(line, &S->p, &s);
  rvg_sentence_free(&s);
  fflush(stdout);
  if (st == RVG_PLAN_QUIT) { S->quit = 1; return 0; }
  return st == RVG_PLAN_OK ? 0 : -1;
}

static int open_session(session *S, const rvg_options *o)
{
  memset(S, 0, sizeof *S);
  S->o = o;
  S->mode = o->ncmds ? IN_ARGS : isatty(0) ? IN_TTY : IN_PIPE;
  if (rvg_shell_load(o, &S->g, &S->x) < 0) return -1;
  if (rvg_parse_init(&S->p, S->g, S->x, o->strategy) < 0) return -1;
  char buf[PATH_MAX], dir[PATH_MAX], err[1024];
  if (o->planner) snprintf(buf, sizeof buf, "%s", o->planner);
  else rvg_shell_datafile(o->argv0, "prolog/planner.pl", buf, sizeof buf);
  snprintf(dir, sizeof dir, "%s", buf);
  char *slash = strrchr(dir, '/');
  if (slash) *slash = '\0'; else strcpy(dir, ".");
  if (rvg_plan_open(o->argv0, dir, read_answer, S, err, sizeof err) < 0) {
    fprintf(stderr, "rvg: cannot start the planner (%s): %s\n", buf, err);
    return -1;
  }
  rvg_plan_set_parser(&S->p);
  rvg_plan_opts po = { o->goals, o->quiet, S->mode != IN_ARGS, o->trace, o->port };
  if (rvg_plan_options(&po) < 0) { fprintf(stderr, "rvg: cannot set Pragma's options\n"); return -1; }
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
  char why[1024];
  if (open_session(&S, o) < 0) return 2;
  /* The planner's own y/n questions: asked (on a terminal or a pipe, the
  ** next line answers) unless --yes/--no; -c sentences are not answers. */
  const char *aa = o->answer == 'y' ? "yes" : o->answer == 'n' ? "no"
                 : S.mode == IN_ARGS ? "yes" : "ask";
  if (!rvg_plan_set("autoAnswer", aa, why, sizeof why)) fprintf(stderr, "rvg: autoAnswer(%s): %s\n", aa, why);
  if (o->world && !rvg_plan_world(o->world, why, sizeof why)) {
    fprintf(stderr, "rvg: cannot load world %s%s%s\n", o->world, why[0] ? ": " : "", why);
    close_session(&S);
    return 2;
  }
  /* --port asks for the arm: without it nothing runs, since planning
  ** offline would report "OK." for moves the arm never made. */
  if (o->port) {
    if (!rvg_plan_set("robotPort", o->port, why, sizeof why) ||
        !rvg_plan_set("connected", "yes", why, sizeof why)) {
      fprintf(stderr, "rvg: cannot connect the robot on %s: %s; nothing was run\n", o->port, why);
      close_session(&S);
      return 1;
    }
  }
  if (o->web_port >= 0 && rvg_plan_web(o->web_port, o->web_address, o->prolog, why, sizeof why) < 0) {
    fprintf(stderr, "rvg: cannot start the web view: %s\n", why);
    close_session(&S);
    return 2;
  }
  if (S.mode == IN_ARGS) {
    for (int i = 0; i < o->ncmds && !S.quit; i++) {
      if (o->echo) printf("> %s\n", o->cmds[i]);
      if (o->reset) {
        int bad = rvg_plan_lock() < 0 || rvg_plan_reset() < 0;
        rvg_plan_unlock();
        if (bad) printf("cannot re-initialize the world\n");
      }
      if (run_sentence(&S, o->cmds[i]) < 0) failed = 1;
    }
  } else if (S.mode == IN_TTY) {
    char hist[PATH_MAX];
    const char *home = getenv("HOME");
    snprintf(hist, sizeof hist, "%s/.rvg_history", home ? home : ".");
    using_history();
    read_history(hist);
    printf("RVG System: type English commands or questions (\"help\", \"show the world\", \"quit\").\n");
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;          /* no SA_RESTART: readline returns */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    char *line;
    for (;;) {
      interrupted = 0;
      line = readline("rvg> ");
      if (!line && interrupted) { printf("\n"); continue; }   /* Ctrl-C: a fresh line */
      if (!line) break;                                       /* Ctrl-D */
      if (*line) add_history(line);
      interrupted = 0;
      run_sentence(&S, line);
      free(line);
      if (S.quit) break;
      if (interrupted) printf("\n");
    }
    if (!S.quit) printf("\n");
    write_history(hist);
  } else {                           /* sentences on a pipe */
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    while (!S.quit && (n = getline(&line, &cap, stdin)) >= 0) {
      n = chomp(line, n);
      if (o->echo) printf("> %s\n", line);
      if (run_sentence(&S, line) < 0) failed = 1;
    }
    free(line);
  }
  close_session(&S);
  return failed ? 1 : 0;
}
