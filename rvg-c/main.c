/*
** main.c -- the rvg command: option parsing and dispatch.
**
** rvg --syntax-only reads sentences and prints the reference's result
** lines; with no arguments rvg is the English shell on the planner;
** -c runs sentences in order; `rvg edit` is the grammar Editor.  This file
** only decides which of those runs and with what; the work is in parse.c,
** plan.c (the seam to Pragma, prolog/pragma.pl), shell.c and edit.c.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "parse.h"
#include "shell.h"

static void usage(FILE *f)
{
  fprintf(f,
    "usage: rvg [options]                 interactive English shell\n"
    "       rvg [options] -c SENTENCE ...  run sentences, exit 1 if one fails\n"
    "       rvg --syntax-only --grammar G.syn --lexicon G.lex [--strategy backtrack|queue]\n"
    "       rvg edit [--grammar G.syn --lexicon G.lex]\n"
    "options:\n"
    "  --grammar FILE     grammar (.syn); default: the robot grammar\n"
    "  --lexicon FILE     lexicon (.lex); default: the robot lexicon\n"
    "  --strategy S       backtrack (reference) or queue (thesis); default queue\n"
    "  --trace            show CSSR and CPSR as the parse proceeds\n"
    "  --port PORT        connect the robot on PORT (planner connected(yes))\n"
    "  --planner FILE     planner.pl to load (default: found near rvg)\n"
    "  --goals            print each planner goal before it runs\n"
    "  --quiet            hide the planner's own trace output\n"
    "  --reset            re-initialize the world before each -c sentence\n"
    "  --world FILE       start from a world file (planner initialize/1)\n"
    "  --echo             print each sentence (\"> ...\") before its output\n"
    "  --prolog           let lines starting \"?-\" run as planner goals (any Prolog)\n"
    "  --yes / --no       answer the system's own questions yes / no\n");
}

int main(int argc, char **argv)
{
  rvg_options o;
  memset(&o, 0, sizeof o);
  o.strategy = RVG_QUEUE;
  o.argv0 = argv[0];
  int i = 1;
  if (argc > 1 && strcmp(argv[1], "edit") == 0) { o.edit = 1; i = 2; }
  for (; i < argc; i++) {
    const char *a = argv[i];
    const char *next = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED() do { if (!next) { fprintf(stderr, "rvg: %s needs an argument\n", a); return 2; } i++; } while (0)
    if (!strcmp(a, "--syntax-only")) o.syntax_only = 1;
    else if (!strcmp(a, "--grammar")) { NEED(); o.grammar = next; }
    else if (!strcmp(a, "--lexicon")) { NEED(); o.lexicon = next; }
    else if (!strcmp(a, "--planner")) { NEED(); o.planner = next; }
    else if (!strcmp(a, "--port")) { NEED(); o.port = next; }
    else if (!strcmp(a, "--strategy")) {
      NEED();
      if (!strcmp(next, "backtrack")) o.strategy = RVG_BACKTRACK;
      else if (!strcmp(next, "queue")) o.strategy = RVG_QUEUE;
      else { fprintf(stderr, "rvg: unknown strategy '%s' (backtrack or queue)\n", next); return 2; }
    }
    else if (!strcmp(a, "--trace")) o.trace = 1;
    else if (!strcmp(a, "--goals")) o.goals = 1;
    else if (!strcmp(a, "--quiet")) o.quiet = 1;
    else if (!strcmp(a, "--reset")) o.reset = 1;
    else if (!strcmp(a, "--echo")) o.echo = 1;
    else if (!strcmp(a, "--prolog")) o.prolog = 1;
    else if (!strcmp(a, "--world")) { NEED(); o.world = next; }
    else if (!strcmp(a, "--yes")) o.answer = 'y';
    else if (!strcmp(a, "--no")) o.answer = 'n';
    else if (!strcmp(a, "-c")) {
      NEED();
      char **nc = realloc(o.cmds, sizeof(char *) * (size_t)(o.ncmds + 1));
      if (!nc) { fprintf(stderr, "rvg: out of memory\n"); return 2; }
      o.cmds = nc;
      o.cmds[o.ncmds++] = argv[i];
    }
    else if (!strcmp(a, "-h") || !strcmp(a, "--help")) { usage(stdout); return 0; }
    else { fprintf(stderr, "rvg: unknown option '%s'\n", a); usage(stderr); return 2; }
  }
  int rc;
  if (o.syntax_only) rc = rvg_shell_syntax(&o);
  else if (o.edit) rc = rvg_shell_edit(&o);
  else rc = rvg_shell_run(&o);
  free(o.cmds);
  return rc;
}
