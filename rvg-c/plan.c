/*
** plan.c -- the MIC Planner embedded through SWI-Prolog's C interface.
**
** The thesis's Pragma wrote task predicates to a file the planner read
** (4.1.3).  Here the planner runs in the same process: PL_initialise
** starts SWI-Prolog once, planner.pl is loaded with the flag rvg_embedded
** set (no banner), and every goal goes through rvg_bridge:run_text/3 in a
** query opened with PL_Q_NODEBUG|PL_Q_CATCH_EXCEPTION, so a Prolog error
** comes back as a message and never as a crash or a debugger prompt.
** C's stdout is flushed before each call and Prolog's after it, so the
** two sides' output stays in order on a pipe.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <SWI-Prolog.h>
#include "plan.h"

static int started;                  /* PL_initialise succeeded */
static predicate_t p_run, p_snap, p_call1; /* cached predicates */

/* Call module:goal text once; 1, 0 or -1 (exception, message in err). */
static int call_text(const char *text, char *err, int errsize)
{
  fid_t fid = PL_open_foreign_frame();
  term_t g = PL_new_term_ref();
  int rc = -1;
  if (!g) goto out;
  if (!PL_put_term_from_chars(g, REP_UTF8, (size_t)-1, text)) {
    snprintf(err, (size_t)errsize, "cannot read goal %s", text);
    goto out;
  }
  qid_t q = PL_open_query(NULL, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, p_call1, g);
  if (!q) goto out;
  rc = PL_next_solution(q) ? 1 : 0;
  term_t ex = PL_exception(q);
  if (ex) {
    char *s = NULL;
    rc = -1;
    if (PL_get_chars(ex, &s, CVT_WRITE | BUF_DISCARDABLE | REP_UTF8))
      snprintf(err, (size_t)errsize, "%s", s);
    PL_clear_exception();
  }
  PL_cut_query(q);
out:
  PL_discard_foreign_frame(fid);
  return rc;
}

int rvg_plan_open(const char *argv0, const char *prolog_dir, char *err, int errsize)
{
  static char *av[8];
  static char a0[1024];
  char goal[4096];
  if (started) return 0;
  snprintf(a0, sizeof a0, "%s", argv0 ? argv0 : "rvg");
  int n = 0;
  av[n++] = a0;
  av[n++] = "-q";
  av[n++] = "--no-signals";
  av[n++] = "--no-packs";
  av[n] = NULL;
  if (!PL_initialise(n, av)) { snprintf(err, (size_t)errsize, "cannot start SWI-Prolog"); return -1; }
  started = 1;
  p_call1 = PL_predicate("call", 1, "user");
  if (call_text("create_prolog_flag(rvg_embedded, true, [])", err, errsize) != 1) return -1;
  snprintf(goal, sizeof goal, "use_module('%s/planner.pl')", prolog_dir);
  if (call_text(goal, err, errsize) != 1) {
    if (!err[0]) snprintf(err, (size_t)errsize, "cannot load %s/planner.pl", prolog_dir);
    return -1;
  }
  snprintf(goal, sizeof goal, "use_module('%s/rvg_bridge.pl')", prolog_dir);
  if (call_text(goal, err, errsize) != 1) {
    if (!err[0]) snprintf(err, (size_t)errsize, "cannot load %s/rvg_bridge.pl", prolog_dir);
    return -1;
  }
  p_run = PL_predicate("run_text", 3, "rvg_bridge");
  p_snap = PL_predicate("snapshot", 1, "rvg_bridge");
  return 0;
}

void rvg_plan_close(void)
{
  if (started) PL_cleanup(0);
  started = 0;
}

int rvg_plan_call(const char *goal, int quiet, char *why, int whysize)
{
  why[0] = '\0';
  if (!started) { snprintf(why, (size_t)whysize, "the planner is not running"); return -1; }
  fflush(stdout);
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_refs(3);
  int rc = -1;
  if (!a || !PL_put_string_chars(a, goal) || !PL_put_atom_chars(a + 1, quiet ? "true" : "false")) {
    snprintf(why, (size_t)whysize, "out of Prolog memory");
    goto out;
  }
  qid_t q = PL_open_query(NULL, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, p_run, a);
  if (!q) goto out;
  if (PL_next_solution(q)) {
    char *s = NULL;
    if (PL_get_chars(a + 2, &s, CVT_STRING | CVT_ATOM | BUF_DISCARDABLE | REP_UTF8)) {
      if (!strcmp(s, "ok")) rc = 1;
      else if (!strncmp(s, "fail:", 5)) { rc = 0; snprintf(why, (size_t)whysize, "%s", s + 5); }
      else { rc = -1; snprintf(why, (size_t)whysize, "%s", !strncmp(s, "error:", 6) ? s + 6 : s); }
    }
  } else {
    term_t ex = PL_exception(q);
    char *s = NULL;
    if (ex && PL_get_chars(ex, &s, CVT_WRITE | BUF_DISCARDABLE | REP_UTF8))
      snprintf(why, (size_t)whysize, "%s", s);
    else snprintf(why, (size_t)whysize, "the planner's bridge failed");
    if (ex) PL_clear_exception();
  }
  PL_cut_query(q);
out:
  PL_discard_foreign_frame(fid);
  /* keep only the first line of a message */
  char *nl = strchr(why, '\n');
  if (nl) *nl = '\0';
  return rc;
}

int rvg_plan_snapshot(rvg_world *w)
{
  if (!started) return -1;
  fid_t fid = PL_open_foreign_frame();
  term_t a = PL_new_term_ref();
  int rc = -1;
  qid_t q = a ? PL_open_query(NULL, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, p_snap, a) : 0;
  if (q) {
    char *s = NULL;
    if (PL_next_solution(q) && PL_get_chars(a, &s, CVT_STRING | CVT_ATOM | BUF_DISCARDABLE | REP_UTF8))
      rc = rvg_world_read(w, s);
    if (PL_exception(q)) PL_clear_exception();
    PL_cut_query(q);
  }
  PL_discard_foreign_frame(fid);
  return rc;
}
