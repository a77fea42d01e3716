/*
** plan.h -- the seam to Prolog: parses in as terms, Pragma and the planner.
*/
#ifndef rvg_plan_h
#define rvg_plan_h

#include "parse.h"

enum rvg_plan_status {
  RVG_PLAN_OK,                       /* the request was done */
  RVG_PLAN_FAILED,                   /* refused, or failed; it said why */
  RVG_PLAN_QUIT,                     /* "quit" */
  RVG_PLAN_ERROR                     /* the seam itself failed */
};

/* Reads one answer line for a question Prolog asks: prints prompt, stores
** a malloc'd line (no newline) in *line and returns 1, or 0 at the end of
** input.  ctx is the shell's. */
typedef int (*rvg_plan_reader)(void *ctx, const char *prompt, char **line);

typedef struct rvg_plan_opts {
  int goals;                         /* print "goal: G" before each goal */
  int quiet;                         /* hide the planner's own report */
  int answers;                       /* a person or a pipe can answer */
  int trace;                         /* print the term each line crosses as */
  const char *port;                  /* robot port for "connect", or NULL */
} rvg_plan_opts;

/* Start Prolog, load planner.pl and pragma.pl from prolog_dir, install the
** line reader; 0, or -1 with a message in err. */
int rvg_plan_open(const char *argv0, const char *prolog_dir, rvg_plan_reader rd,
                  void *ctx, char *err, int errsize);
void rvg_plan_close(void);
/* Pragma's options; 0 or -1. */
int rvg_plan_options(const rvg_plan_opts *o);
/* One input line: the parse result of s (p's last run) as a term, to
** pragma:pragma_line/2.  Returns enum rvg_plan_status. */
int rvg_plan_line(const char *text, const rvg_parser *p, const rvg_sentence *s);
/* The parser rvg_c:parse_line/2 uses for web requests (the shell's). */
void rvg_plan_set_parser(rvg_parser *p);
/* Take the request mutex every request holds while it parses and runs
** (a web request may hold it: then say so and wait); 0 or -1. */
int rvg_plan_lock(void);
void rvg_plan_unlock(void);
/* Start the web view (prolog/web.pl's web_start/1) on port (0: a free one;
** a port in use falls back to a free one) and address (NULL: 127.0.0.1);
** goals: "?- Goal" lines are accepted.  0, or -1 with a message in err. */
int rvg_plan_web(int port, const char *address, int goals, char *err, int errsize);
/* A "?- Goal" line: Goal's text to pragma:pragma_goal_text/2. */
int rvg_plan_goal_text(const char *text);
/* planner:Name(Value) with Value an atom (autoAnswer(yes) ...); 1 if it
** succeeded, 0 if not, with the planner's reason in why. */
int rvg_plan_set(const char *name, const char *value, char *why, int whysize);
/* Load a world file (planner initialize/1) and make it the world "reset
** the world" returns to; 1 or 0 with why. */
int rvg_plan_world(const char *file, char *why, int whysize);
/* Re-initialize to the start world and forget "it" (--reset). */
int rvg_plan_reset(void);

#endif
