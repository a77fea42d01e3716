/*
** main.c -- the rvg command: option parsing and dispatch.
**
** rvg --syntax-only reads sentences and prints the reference's result
** lines; with no arguments rvg is the English shell on the planner;
** -c runs sentences in order; `rvg edit` is the grammar Editor.  This file
** only decides which of those runs and with what; the work is in parse.c,
** plan.c (the seam to Pragma, prolog/pragma.pl), shell.c and edit.c.
** The options are a table for getopt_long: long names may be cut short
** while they stay unambiguous, and take "--name=VALUE" or "--name VALUE".
** Exit status: 0 done, 1 a sentence failed (or a grammar that does not
** load, with --syntax-only and edit), 2 bad usage or the shell could not
** start (shell.c).
*/
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "parse.h"
#include "rvg_cli.h"
#include "shell.h"

#ifndef RVG_VERSION
#error "RVG_VERSION is the release (VERSION in the top-level Makefile): build with make"
#endif

static const char *const progname = "rvg";   /* in every message */

/* Long-only options: values above every char (rvg_cli_bad_option tells
** them from short ones). */
enum {
  OPT_SYNTAX = 256, OPT_GRAMMAR, OPT_LEXICON, OPT_STRATEGY, OPT_TRACE,
  OPT_PORT, OPT_PLANNER, OPT_GOALS, OPT_QUIET, OPT_RESET, OPT_WORLD,
  OPT_ECHO, OPT_PROLOG, OPT_YES, OPT_NO, OPT_WEB, OPT_WEB_ADDRESS
};

static const struct option longopts[] = {
  { "syntax-only", no_argument,       NULL, OPT_SYNTAX },
  { "grammar",     required_argument, NULL, OPT_GRAMMAR },
  { "lexicon",     required_argument, NULL, OPT_LEXICON },
  { "strategy",    required_argument, NULL, OPT_STRATEGY },
  { "trace",       no_argument,       NULL, OPT_TRACE },
  { "port",        required_argument, NULL, OPT_PORT },
  { "planner",     required_argument, NULL, OPT_PLANNER },
  { "goals",       no_argument,       NULL, OPT_GOALS },
  { "quiet",       no_argument,       NULL, OPT_QUIET },
  { "reset",       no_argument,       NULL, OPT_RESET },
  { "world",       required_argument, NULL, OPT_WORLD },
  { "echo",        no_argument,       NULL, OPT_ECHO },
  { "prolog",      no_argument,       NULL, OPT_PROLOG },
  { "yes",         no_argument,       NULL, OPT_YES },
  { "no",          no_argument,       NULL, OPT_NO },
  { "web",         required_argument, NULL, OPT_WEB },
  { "web-address", required_argument, NULL, OPT_WEB_ADDRESS },
  { "help",        no_argument,       NULL, 'h' },
  { "version",     no_argument,       NULL, 'V' },
  { NULL, 0, NULL, 0 }
};

static void usage(FILE *f)
{
  fprintf(f,
    "usage: rvg [options]                 interactive English shell\n"
    "       rvg [options] -c SENTENCE ...  run sentences, exit 1 if one fails\n"
    "       rvg --syntax-only --grammar G.syn --lexicon G.lex [--strategy backtrack|queue]\n"
    "       rvg edit [--grammar G.syn --lexicon G.lex]\n"
    "       rvg --help | --version\n"
    "options:\n"
    "  -c SENTENCE        run SENTENCE (repeat -c for more, run in order)\n"
    "  --grammar FILE     grammar (.syn); default: the robot grammar\n"
    "  --lexicon FILE     lexicon (.lex); default: the robot lexicon\n"
    "  --strategy S       backtrack (reference) or queue (thesis); default queue\n"
    "  --syntax-only      parse standard input's lines, print the result lines\n"
    "  --trace            show CSSR and CPSR as the parse proceeds\n"
    "  --port PORT        connect the robot on PORT (planner connected(yes))\n"
    "  --planner FILE     planner.pl to load (default: found near rvg)\n"
    "  --goals            print each planner goal before it runs\n"
    "  --quiet            hide the planner's own trace output\n"
    "  --reset            re-initialize the world before each -c sentence\n"
    "  --world FILE       start from a world file (planner initialize/1)\n"
    "  --echo             print each sentence (\"> ...\") before its output\n"
    "  --prolog           let lines starting \"?-\" run as planner goals (any Prolog)\n"
    "  --yes / --no       answer the system's own questions yes / no\n"
    "  --web PORT         serve the live web view on PORT (0: a free one; a port\n"
    "                     in use falls back to a free one); prints its URL\n"
    "  --web-address ADDR the address the web view listens on (default 127.0.0.1)\n"
    "  -h, --help         show this help\n"
    "  -V, --version      show the version\n"
    "Exit status: 0 done, 1 a sentence failed, 2 bad usage or the shell could\n"
    "not start.  See rvg(1).\n");
}


/* Parse argv into *o (after "edit", if that came first); -1 to go on,
** else the exit status. */
static int parse_options(int argc, char **argv, rvg_options *o)
{
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:hV", longopts, NULL)) != -1) {
    switch (c) {
    case 'c': {
      char **nc = realloc(o->cmds, sizeof(char *) * (size_t)(o->ncmds + 1));
      if (!nc) { fprintf(stderr, "%s: out of memory\n", progname); return 2; }
      o->cmds = nc;
      o->cmds[o->ncmds++] = optarg;
      break;
    }
    case OPT_SYNTAX: o->syntax_only = 1; break;
    case OPT_GRAMMAR: o->grammar = optarg; break;
    case OPT_LEXICON: o->lexicon = optarg; break;
    case OPT_PLANNER: o->planner = optarg; break;
    case OPT_PORT: o->port = optarg; break;
    case OPT_STRATEGY:
      if (!strcmp(optarg, "backtrack")) o->strategy = RVG_BACKTRACK;
      else if (!strcmp(optarg, "queue")) o->strategy = RVG_QUEUE;
      else {
        fprintf(stderr, "%s: unknown strategy '%s' (backtrack or queue)\n", progname, optarg);
        return 2;
      }
      break;
    case OPT_TRACE: o->trace = 1; break;
    case OPT_GOALS: o->goals = 1; break;
    case OPT_QUIET: o->quiet = 1; break;
    case OPT_RESET: o->reset = 1; break;
    case OPT_ECHO: o->echo = 1; break;
    case OPT_PROLOG: o->prolog = 1; break;
    case OPT_WORLD: o->world = optarg; break;
    case OPT_YES: o->answer = 'y'; break;
    case OPT_NO: o->answer = 'n'; break;
    case OPT_WEB: {
      char *end;
      long port = strtol(optarg, &end, 10);
      if (!*optarg || *end || port < 0 || port > 65535)
        return rvg_cli_usage_error(progname, "--web wants a port number 0..65535, not '%s'", optarg);
      o->web_port = (int)port;
      break;
    }
    case OPT_WEB_ADDRESS: o->web_address = optarg; break;
    case 'h': usage(stdout); return 0;
    case 'V': printf("%s (RVG System) %s\n", progname, RVG_VERSION); return 0;
    default: return rvg_cli_bad_option(progname, c, argv, longopts);
    }
  }
  if (optind < argc)
    return rvg_cli_usage_error(progname, "unexpected argument '%s' (a sentence goes after -c)", argv[optind]);
  if (o->web_port >= 0 && (o->syntax_only || o->edit))
    return rvg_cli_usage_error(progname, "--web goes with the English shell, not with %s",
                               o->edit ? "edit" : "--syntax-only");
  if (o->web_address && o->web_port < 0)
    return rvg_cli_usage_error(progname, "--web-address goes with --web PORT");
  return -1;
}

int main(int argc, char **argv)
{
  rvg_options o;
  int rc, skip = 0;
  memset(&o, 0, sizeof o);
  o.strategy = RVG_QUEUE;
  o.web_port = -1;
  o.argv0 = argv[0];
  /* `rvg edit`: the options after it, parsed as if it were argv[0] */
  if (argc > 1 && strcmp(argv[1], "edit") == 0) { o.edit = 1; skip = 1; }
  if ((rc = parse_options(argc - skip, argv + skip, &o)) >= 0) {
    free(o.cmds);
    return rc;
  }
  if (o.syntax_only) rc = rvg_shell_syntax(&o);
  else if (o.edit) rc = rvg_shell_edit(&o);
  else rc = rvg_shell_run(&o);
  free(o.cmds);
  return rc;
}
